#!/usr/bin/env bash
# `tactus plot` (docs/traces.md, "Plots"): a PNG with its .gp and .dat beside it, the script
# naming the ports and units, and the errors.
# Usage: plot_test.sh TACTUS_BINARY SOURCE_DIR
set -u
bin="$1"
src="$2"
# shellcheck source=tests/cli/lib.sh
source "$(dirname "$0")/lib.sh"

trace_throw

run_tactus "$tmp/p" plot "$tmp/t.trace" --ports haptics.amplitude,hand.wrist[p_m[2]] \
  --events "$tmp/t.json" --from 1 --to 5 -o "$tmp/fig.png"
check "plot exits 0" test "$(rc "$tmp/p")" = 0
check "plot says what it wrote" has "$tmp/p.out" "^wrote $tmp/fig.png (and its .gp and .dat beside it)$"
check "a PNG" test "$(head -c 8 "$tmp/fig.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a
check "of some size" test "$(stat -c %s "$tmp/fig.png")" -gt 20000
check "the .gp names a port" has "$tmp/fig.gp" "title 'haptics.amplitude\[5\]'"
check "and the field" has "$tmp/fig.gp" "title 'hand.wrist.p_m\[2\]'"
check "the x axis is simulated time in s" has "$tmp/fig.gp" "^set xlabel 'simulated time (s)'$"
check "the y axis names the ports and units" has "$tmp/fig.gp" "^set ylabel 'haptics.amplitude, hand.wrist (1)'$"
check "the range" has "$tmp/fig.gp" "^set xrange \[1:5\]$"
check "grasp events are marks" test "$(grep -c "^set label 'grasp'" "$tmp/fig.gp")" = 2
check "the .dat is beside it" test -s "$tmp/fig.dat"
# Not blank: many distinct byte values in the image data (a blank PNG compresses to little).
check "not blank" test "$(od -An -tu1 -v "$tmp/fig.png" | tr -s ' ' '\n' | sort -u | wc -l)" -gt 200

run_tactus "$tmp/e1" plot "$tmp/t.trace" --ports nope.y -o "$tmp/e1.png"
check "unknown port exits 2" test "$(rc "$tmp/e1")" = 2
check "and lists the ports" has "$tmp/e1.err" "^tactus: error: --ports: 'nope.y' is not in .*; it holds: .*haptics.amplitude"
run_tactus "$tmp/e2" plot "$tmp/t.trace" --ports haptics.amplitude[7] -o "$tmp/e2.png"
check "unknown field exits 2" test "$(rc "$tmp/e2")" = 2
check "and lists the fields" has "$tmp/e2.err" \
  "^tactus: error: --ports: port haptics.amplitude has no field '7'; its fields: \[0\], \[1\], \[2\], \[3\], \[4\], \[5\]$"
run_tactus "$tmp/e3" plot "$tmp/t.trace" --ports haptics.amplitude --from 3 --to 2 -o "$tmp/e3.png"
check "an empty range exits 2" test "$(rc "$tmp/e3")" = 2
check "and says so" has "$tmp/e3.err" "is not before --to .*: the range is empty$"
run_tactus "$tmp/e4" plot "$tmp/t.trace" --ports haptics.amplitude --from 100 -o "$tmp/e4.png"
check "a range past the trace exits 2" test "$(rc "$tmp/e4")" = 2
check "and says the plot would be empty" has "$tmp/e4.err" "the plot would be empty$"
PATH=/nonexistent run_tactus "$tmp/e5" plot "$tmp/t.trace" --ports haptics.amplitude -o "$tmp/e5.png"
check "no gnuplot exits 2" test "$(rc "$tmp/e5")" = 2
check "and names the package" has "$tmp/e5.err" \
  "^tactus: error: gnuplot not found on PATH: tactus plot draws with it; install Debian's gnuplot-nox (apt-get install gnuplot-nox)$"
check "nothing written" test ! -e "$tmp/e5.png"
finish
