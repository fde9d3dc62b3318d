#!/usr/bin/env bash
# `tactus run --frames` end to end: frames written, the simulation unchanged, bad directories
# refused before the run. Usage: frames_cli_test.sh TACTUS_BINARY SOURCE_DIR
set -u
bin="$1"
src="$2"
# shellcheck source=tests/cli/lib.sh
source "$src/tests/cli/lib.sh"

physics="$src/schedules/physics.yaml"

run_tactus "$tmp/nope" run "$physics" --frames /proc/nope --no-progress
check "an uncreatable frame directory exits 2" test "$(rc "$tmp/nope")" = 2
check "and says why" has "$tmp/nope.err" \
  "^tactus: error: --frames /proc/nope: cannot create the frame directory /proc/nope: No such file or directory$"
check "before running" test ! -s "$tmp/nope.out"

mkdir -p "$tmp/ro"
chmod 555 "$tmp/ro"
if [ "$(id -u)" != 0 ]; then
  run_tactus "$tmp/ro" run "$physics" --frames "$tmp/ro" --no-progress
  check "an unwritable frame directory exits 2" test "$(rc "$tmp/ro")" = 2
  check "and says so" has "$tmp/ro.err" "cannot write frames into $tmp/ro: permission denied"
fi

run_tactus "$tmp/size" run "$physics" --frames "$tmp/f" --size 12 --no-progress
check "a bad --size exits 2" test "$(rc "$tmp/size")" = 2
check "and names the option" has "$tmp/size.err" "^tactus: error: --size: expected WIDTHxHEIGHT"

run_tactus "$tmp/fps" run "$physics" --fps 10 --no-progress
check "--fps needs --frames" test "$(rc "$tmp/fps")" != 0

run_tactus "$tmp/a" run "$physics" --until "0.5 s" --frames "$tmp/f" --fps 10 --size 160x90 --quiet
check "a run with frames exits 0" test "$(rc "$tmp/a")" = 0
check "writes ceil(0.5 s x 10) = 5 frames" test "$(ls "$tmp/f" | wc -l)" = 5
check "named from frame_000000.png" test -s "$tmp/f/frame_000000.png"
check "the last is frame_000004.png" test -s "$tmp/f/frame_000004.png"

# The renderer observes only: the simulated instances' digests are those of a run without it.
hand="$src/schedules/hand.yaml"
instance_digests() { grep -o '"name": "[a-z]*", "impl": "[a-z.]*", "rate": "[^"]*", "activations": [0-9]*, "digest": "[0-9a-f]*"' "$1" | grep -v '"impl": "viz.frames"'; }
run_tactus "$tmp/h0" run "$hand" --until "1 s" --summary "$tmp/h0.json" --quiet
run_tactus "$tmp/h1" run "$hand" --until "1 s" --summary "$tmp/h1.json" --quiet \
  --frames "$tmp/hf" --fps 15 --size 160x90
check "the hand runs with and without frames" test "$(rc "$tmp/h0")$(rc "$tmp/h1")" = 00
check "every simulated instance has the same digest with frames" \
  test "$(instance_digests "$tmp/h0.json")" = "$(instance_digests "$tmp/h1.json")"
check "the summary lists the seven simulated instances" \
  test "$(instance_digests "$tmp/h0.json" | wc -l)" = 7
check "and the renderer with its activations" has "$tmp/h1.json" \
  '"name": "viz", "impl": "viz.frames", "rate": "15 Hz", "activations": 15'

run_tactus "$tmp/list" list viz.frames
check "tactus list shows viz.frames" has "$tmp/list.out" "^viz.frames — "
finish
