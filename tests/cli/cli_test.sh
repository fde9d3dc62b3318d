#!/usr/bin/env bash
# The command line end to end: exit codes, output files and documented messages.
# Usage: cli_test.sh TACTUS_BINARY SOURCE_DIR
set -u
bin="$1"
src="$2"
# shellcheck source=tests/cli/lib.sh
source "$(dirname "$0")/lib.sh"

demo="$src/schedules/demo.yaml"

# A run: exit 0, a digest, the summary's keys, and the trace.
run_tactus "$tmp/a" run "$demo" --summary "$tmp/a.json" --trace "$tmp/a.trace" --no-progress
check "demo run exits 0" test "$(rc "$tmp/a")" = 0
check "demo prints a digest" test -n "$(digest_of "$tmp/a")"
for key in digest sim_time_s instants wall_time_s realtime_factor events expectations; do
  check "summary has $key" has "$tmp/a.json" "\"$key\": "
done
check "summary digest equals printed digest" has "$tmp/a.json" "\"digest\": \"$(digest_of "$tmp/a")\""
check "summary records a crossing event" has "$tmp/a.json" '"type": "crossing"'
check "all demo expectations pass" test "$(grep -o '"passed": true' "$tmp/a.json" | wc -l)" = 4

# Twice: same digest and the same trace bytes.
run_tactus "$tmp/b" run "$demo" --trace "$tmp/b.trace" --quiet
check "second run has the same digest" test "$(digest_of "$tmp/a")" = "$(digest_of "$tmp/b")"
check "second run writes the same trace bytes" cmp -s "$tmp/a.trace" "$tmp/b.trace"
run_tactus "$tmp/d0" trace diff "$tmp/a.trace" "$tmp/b.trace"
check "identical traces diff as identical" test "$(rc "$tmp/d0")" = 0
check "diff says identical" has "$tmp/d0.out" "^identical: 11400 instants$"

# Another seed: another digest; trace diff names the first divergent time, component, port.
run_tactus "$tmp/c" run "$demo" --seed 8 --trace "$tmp/c.trace" --quiet
check "seed 8 changes the digest" test "$(digest_of "$tmp/a")" != "$(digest_of "$tmp/c")"
run_tactus "$tmp/d1" trace diff "$tmp/a.trace" "$tmp/c.trace"
check "different traces diff with exit 1" test "$(rc "$tmp/d1")" = 1
check "diff names time, component and port" has "$tmp/d1.out" \
  "^first divergence at t = 0 s: component noise, port y$"
check "diff shows both values" test "$(grep -c ' V$' "$tmp/d1.out")" = 2

# CSV export.
run_tactus "$tmp/e" trace export "$tmp/a.trace" --csv --ports smooth.y,stats.count
check "export exits 0" test "$(rc "$tmp/e")" = 0
check "export header" test "$(head -1 "$tmp/e.out")" = "t_s,smooth.y,stats.count"
check "export has a row per traced instant" test "$(wc -l <"$tmp/e.out")" = 11401
check "export holds values between activations" has "$tmp/e.out" "^0.001,"
run_tactus "$tmp/e2" trace export "$tmp/a.trace" --csv --ports nope.y
check "export of an unknown port exits 2" test "$(rc "$tmp/e2")" = 2

# Checkpoint at half time, then resume: the uninterrupted run's digest.
run_tactus "$tmp/h1" run "$demo" --until "5 s" --checkpoint "$tmp/half.ckpt" --quiet
check "half run exits 0" test "$(rc "$tmp/h1")" = 0
run_tactus "$tmp/h2" run "$demo" --resume "$tmp/half.ckpt" --quiet
check "resumed run ends with the uninterrupted digest" \
  test "$(digest_of "$tmp/h2")" = "$(digest_of "$tmp/a")"

# Record a journal, replay it in place of the recorded instance: the same digest.
cat >"$tmp/rec.yaml" <<'YAML'
run: {duration: 2 s, seed: 3}
instances:
  - {name: n, impl: signal.noise, rate: 250 Hz}
  - {name: f, impl: filter.lowpass, rate: 1 kHz}
connections: [n.y -> f.u]
YAML
sed 's|{name: n, impl: signal.noise, rate: 250 Hz}|{name: n, impl: replay, params: {file: n.journal}}|' \
  "$tmp/rec.yaml" >"$tmp/rep.yaml"
run_tactus "$tmp/r1" run "$tmp/rec.yaml" --journal "n=$tmp/n.journal" --quiet
run_tactus "$tmp/r2" run "$tmp/rep.yaml" --quiet
check "replay exits 0" test "$(rc "$tmp/r2")" = 0
check "replay reproduces the recorded digest" test "$(digest_of "$tmp/r1")" = "$(digest_of "$tmp/r2")"
sed 's|params: {file: n.journal}|rate: 100 Hz, params: {file: n.journal}|' "$tmp/rep.yaml" >"$tmp/bad_rep.yaml"
run_tactus "$tmp/r3" run "$tmp/bad_rep.yaml" --trace "$tmp/r3.trace" --quiet
check "a replay fault exits 3" test "$(rc "$tmp/r3")" = 3
check "a replay fault says what happened" has "$tmp/r3.err" "run-time fault: replay 'n': journal"
run_tactus "$tmp/r4" trace export "$tmp/r3.trace" --csv
check "the trace of a faulted run is readable" test "$(rc "$tmp/r4")" = 0

# Real-time pacing only sleeps: the same digest, and at least the simulated time on the wall.
cat >"$tmp/rt.yaml" <<'YAML'
run: {duration: 300 ms, seed: 1}
instances:
  - {name: n, impl: signal.noise, rate: 100 Hz}
  - {name: f, impl: filter.lowpass, rate: 1 kHz}
connections: [n.y -> f.u]
YAML
run_tactus "$tmp/fast" run "$tmp/rt.yaml" --quiet
start_ns=$(date +%s%N)
run_tactus "$tmp/slow" run "$tmp/rt.yaml" --realtime --quiet
wall_ms=$(( ($(date +%s%N) - start_ns) / 1000000 ))
check "real time gives the same digest" test "$(digest_of "$tmp/fast")" = "$(digest_of "$tmp/slow")"
check "real time takes at least the simulated 300 ms (took $wall_ms ms)" test "$wall_ms" -ge 300

# A failing expectation exits 1.
sed 's/value: 900$/value: 901/' "$demo" >"$tmp/fail.yaml"
run_tactus "$tmp/f" run "$tmp/fail.yaml" --quiet
check "a failed expectation exits 1" test "$(rc "$tmp/f")" = 1

# Bad input stops before anything runs, names the place, exits 2.
run_tactus "$tmp/u" run "$demo" --until "20 s"
check "--until past the end exits 2" test "$(rc "$tmp/u")" = 2
check "--until message" has "$tmp/u.err" "is past the end of the run (10 s)"
run_tactus "$tmp/w" run "$demo" --trace "$tmp/a.json/x.trace"
check "unwritable trace exits 2" test "$(rc "$tmp/w")" = 2
check "unwritable trace: nothing ran" test ! -s "$tmp/w.out"
check "unwritable trace message" has "$tmp/w.err" "cannot create trace file: Not a directory"
run_tactus "$tmp/w2" run "$demo" --trace "$tmp/new/folder/x.trace" --quiet
check "a trace's missing folders are created" test -s "$tmp/new/folder/x.trace"
run_tactus "$tmp/m" validate "$tmp/missing.yaml"
check "missing schedule exits 2" test "$(rc "$tmp/m")" = 2
for f in "$src"/tests/data/bad/*.yaml; do
  [ -e "$f" ] || continue
  run_tactus "$tmp/v" validate "$f"
  check "validate $(basename "$f") exits 2" test "$(rc "$tmp/v")" = 2
  check "validate $(basename "$f") names file:line:column" \
    grep -qE "^tactus: error: $f(:[0-9]+:[0-9]+)?: " "$tmp/v.err"
done
run_tactus "$tmp/v0" validate "$demo"
check "validate demo exits 0" test "$(rc "$tmp/v0")" = 0

# graph and list describe the demo completely.
run_tactus "$tmp/g" graph "$demo"
check "graph exits 0" test "$(rc "$tmp/g")" = 0
for name in source noise mix smooth damp stats area show; do
  check "graph has $name" has "$tmp/g.out" "\"$name\" \[label="
done
check "graph marks the delayed edge" has "$tmp/g.out" "style=dashed"
check "graph shows rates and units" has "$tmp/g.out" "1000 Hz"
check "graph has 8 edges" test "$(grep -c -- ' -> ' "$tmp/g.out")" = 8
run_tactus "$tmp/l" list
for impl in signal.sine signal.noise math.sum math.gain filter.lowpass filter.integrator \
  sink.stats observe.print replay; do
  check "list has $impl" has "$tmp/l.out" "^$impl — "
done
check "list shows parameters with defaults and help" \
  has "$tmp/l.out" "param cutoff_Hz: number > 0 = 5 Hz — cut-off frequency (-3 dB)"
check "list shows the words of a choice" \
  has "$tmp/l.out" "param on_timeout: hold | zero | stop = \"hold\" — past the timeout"
check "list shows an integer's range" \
  has "$tmp/l.out" "param iterations: integer >= 1 = 20 — QuickStep iterations per step"
check "list shows ports with units" has "$tmp/l.out" "out  y  f64  unit 'V' — smoothed signal"
run_tactus "$tmp/l1" list filter.lowpass
check "list IMPL names the header with its spec" test "$(sed -n 2p "$tmp/l1.out")" = \
  "  spec: components/signal/filters.h"

for sub in run validate graph list "trace diff" "trace export"; do
  # shellcheck disable=SC2086
  "$bin" $sub --help >/dev/null 2>&1
  check "$sub --help exits 0" test $? = 0
done

# --profile: a line per instance (eight in demo.yaml), busiest first, then the kernel's share.
run_tactus "$tmp/prof" run "$src/schedules/demo.yaml" --profile --quiet
check "--profile exits 0" test "$(rc "$tmp/prof")" = 0
check "and prints the table's head" has "$tmp/prof.out" "^profile: wall time per instance over "
check "a line per instance with its activations" \
  test "$(grep -cE '^  [a-z]+ +[a-z.]+ +[0-9]+ +[0-9.]+ +[0-9.]+ +[0-9.]+%$' "$tmp/prof.out")" = 8
check "source ran 10000 times (1 kHz for 10 s)" has "$tmp/prof.out" "^  source  *signal.sine  *10000 "
check "and the rest" has "$tmp/prof.out" "^  kernel, trace, digests, pacing "
check "the shares add up to 100 % (within rounding)" test "$(grep -oE '[0-9.]+%$' "$tmp/prof.out" |
  awk '{ s += $1 } END { print (s >= 99.5 && s <= 100.5) ? "yes" : s }')" = yes
check "the digest is that of a run without --profile" \
  test "$(digest_of "$tmp/prof")" = "$("$bin" run "$src/schedules/demo.yaml" --quiet | tail -1 | cut -d' ' -f2)"

finish
