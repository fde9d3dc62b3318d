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
# trace_throw: runs schedules/paper/throw.yaml into $tmp/t.trace and its summary $tmp/t.json.
trace_throw() {
  run_tactus "$tmp/run" run "$src/schedules/paper/throw.yaml" --trace "$tmp/t.trace" \
    --summary "$tmp/t.json" --quiet --no-progress
  check "throw runs" test "$(rc "$tmp/run")" = 0
}
# wait_for COND...: polls until COND holds (at most 60 s); false if it never does.
wait_for() {
  local i
  for i in $(seq 600); do "$@" && return 0; sleep 0.1; done
  return 1
}
# without_wall CSV: a sweep's results table without its wall-clock columns (no field of these
# holds a comma).
without_wall() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) drop[i] = ($i == "wall_time_s" || $i == "realtime_factor") }
           { s = ""; for (i = 1; i <= NF; i++) if (!drop[i]) s = s (s == "" ? "" : ",") $i; print s }' "$1"
}
# Ends the script: a summary line, and failure if any check failed.
finish() {
  echo "$passed passed, $failed failed"
  [ "$failed" = 0 ]
}
