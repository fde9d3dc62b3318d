# Shared by the package tests (tests/install/): tests/cli/lib.sh and logged(); sourced after
# setting `bin` and `src`.
source "$src/tests/cli/lib.sh"

# logged NAME LOG COMMAND...: a check that COMMAND succeeds, its output kept in LOG and shown
# if it fails.
logged() {
  local name="$1" log="$2" status=0; shift 2
  "$@" >"$log" 2>&1 || status=$?
  [ "$status" = 0 ] || cat "$log"
  check "$name" test "$status" = 0
}
