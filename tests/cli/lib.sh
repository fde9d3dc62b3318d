# Shared by the command-line test scripts: sourced after setting `bin` and `src`.
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
passed=0
failed=0

check() {  # check NAME CONDITION...
  local name="$1"; shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $name"; fi
}
# run_tactus OUT_PREFIX ARGS...: runs the binary, keeps stdout, stderr and the exit code.
run_tactus() {
  local out="$1"; shift
  "$bin" "$@" >"$out.out" 2>"$out.err"
  echo $? >"$out.rc"
}
rc() { cat "$1.rc"; }
has() { grep -q -- "$2" "$1"; }
digest_of() { sed -n 's/^digest \([0-9a-f]\{16\}\)$/\1/p' "$1.out"; }
# Ends the script: a summary line, and failure if any check failed.
finish() {
  echo "$passed passed, $failed failed"
  [ "$failed" = 0 ]
}
