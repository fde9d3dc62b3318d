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
check "--fps without --frames or --video exits 2" test "$(rc "$tmp/fps")" = 2
check "and says what it needs" has "$tmp/fps.err" \
  "^tactus: error: --fps needs --frames DIR or --video FILE$"

# --video: ffmpeg encodes the same frames; without ffmpeg the run is refused before it starts.
run_tactus "$tmp/v" run "$physics" --until "0.5 s" --video "$tmp/v.mp4" --fps 10 --size 160x90 \
  --quiet
check "a run with --video exits 0" test "$(rc "$tmp/v")" = 0
frames=$(ffprobe -v error -count_frames -select_streams v:0 \
  -show_entries stream=nb_read_frames,width,height -of csv=p=0 "$tmp/v.mp4")
check "the video has ceil(0.5 s x 10) = 5 frames of 160x90" test "$frames" = "160,90,5"
# Ctrl-C at a terminal signals the whole process group: the run stops at an instant (130) and
# ffmpeg, in a session of its own, still finishes a playable video of the frames before it.
setsid "$bin" run "$physics" --realtime --video "$tmp/int.mp4" --fps 10 --size 160x90 \
  --no-progress >"$tmp/int.out" 2>"$tmp/int.err" &
pid=$!
for _ in $(seq 600); do [ -s "$tmp/int.mp4" ] && break; sleep 0.1; done  # ffmpeg has started
sleep 1  # some frames encoded (any number will do)
kill -INT -- -"$pid"
wait "$pid"
echo $? >"$tmp/int.rc"
check "SIGINT to the run's process group with --video exits 130" test "$(rc "$tmp/int")" = 130
int_frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries \
  stream=nb_read_frames -of csv=p=0 "$tmp/int.mp4")
check "and the video plays: $int_frames frames" test "${int_frames:-0}" -gt 0
mkdir -p "$tmp/nobin"
ln -s "$(command -v bash)" "$tmp/nobin/bash"
PATH="$tmp/nobin" run_tactus "$tmp/noff" run "$physics" --video "$tmp/no.mp4" --no-progress
check "--video without ffmpeg exits 2" test "$(rc "$tmp/noff")" = 2
check "and says what to install" has "$tmp/noff.err" \
  "^tactus: error: --video needs ffmpeg, which is not on PATH: install it (Debian: apt-get install ffmpeg), or write PNG frames with --frames DIR$"
check "before running" test ! -e "$tmp/no.mp4"
run_tactus "$tmp/vdir" run "$physics" --video /proc/nope/v.mp4 --no-progress
check "a video in a missing directory exits 2" test "$(rc "$tmp/vdir")" = 2
check "and names it" has "$tmp/vdir.err" \
  "^tactus: error: --video /proc/nope/v.mp4: cannot write the video /proc/nope/v.mp4: /proc/nope is not a directory$"

# The EGL back-end writes the same frames as OSMesa (llvmpipe behind both).
run_tactus "$tmp/e" run "$physics" --until "0.3 s" --frames "$tmp/fe" --fps 10 --size 160x90 \
  --backend egl --quiet
run_tactus "$tmp/o" run "$physics" --until "0.3 s" --frames "$tmp/fo" --fps 10 --size 160x90 \
  --quiet
check "runs with --backend egl and osmesa exit 0" test "$(rc "$tmp/e")$(rc "$tmp/o")" = 00
check "and write byte-identical frames" diff -r "$tmp/fe" "$tmp/fo"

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
