#!/usr/bin/env bash
# `tactus view` end to end under a virtual X server (Xvfb): a --screenshot is the frame the
# headless renderer draws; the window follows the mouse and the keys; a run to the end in the
# window (and after a restart) gives the digest and expectations of `tactus run`; without a
# display it says what to do instead. Usage: view_test.sh TACTUS_BINARY SOURCE_DIR
set -u
bin="$1"
src="$2"

# Everything below runs under one virtual X server: the script starts itself again inside it.
if [ -z "${TACTUS_VIEW_TEST_XVFB:-}" ]; then
  for tool in xvfb-run:xvfb Xvfb:xvfb xauth:xauth xdotool:xdotool python3:python3; do
    if ! command -v "${tool%%:*}" >/dev/null; then
      echo "FAIL: ${tool%%:*} is missing: install Debian's ${tool#*:} to run this test"
      exit 1
    fi
  done
  TACTUS_VIEW_TEST_XVFB=1 exec xvfb-run -a -s '-screen 0 1280x1024x24' bash "$0" "$@"
fi

# shellcheck source=tests/cli/lib.sh
source "$src/tests/cli/lib.sh"

# Under `./tactus test --sanitize`: Mesa's GLX driver is unloaded when the window closes
# (glfwTerminate), and its process-lifetime allocations are then reported from an unknown
# module that no suppression can name. Leak checking is off for these runs; ASan's and UBSan's
# other checks stay on.
[ -n "${ASAN_OPTIONS:-}" ] && export ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=0"

# wait_until SECONDS COMMAND...: polls every 0.1 s; false if COMMAND never succeeded. The waits
# below give 60 s, which only a failure reaches, so a loaded machine only makes the test slower.
wait_until() {
  local tries=$(($1 * 10)); shift
  while ! "$@" 2>/dev/null; do
    tries=$((tries - 1))
    [ "$tries" -gt 0 ] || return 1
    sleep 0.1
  done
}
title_has() { xdotool getwindowname "$win" | grep -q -- "$1"; }
# A tiny PNG reader (8-bit RGB or RGBA, zlib from the standard library). `png.py FILE...`
# prints a line per file: WIDTHxHEIGHT, the number of distinct colours, and the fraction of
# pixels that differ from the previous file's (1 for the first, or if the sizes differ).
cat >"$tmp/png.py" <<'EOF'
import struct, sys, zlib
def read(path):
    data = open(path, 'rb').read()
    assert data[:8] == b'\x89PNG\r\n\x1a\n', 'not a PNG'
    pos, idat = 8, b''
    while pos < len(data):
        n, kind = struct.unpack('>I4s', data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        pos += 12 + n
        if kind == b'IHDR':
            w, h, depth, colour = struct.unpack('>IIBB', body[:10])
            assert depth == 8 and colour in (2, 6), 'not 8-bit RGB(A)'
        elif kind == b'IDAT':
            idat += body
    bpp = 3 if colour == 2 else 4
    raw, stride, rows, prev = zlib.decompress(idat), w * bpp, [], bytearray(w * bpp)
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for x in range(stride):
            a = line[x - bpp] if x >= bpp else 0
            b, c = prev[x], prev[x - bpp] if x >= bpp else 0
            if f == 1: line[x] = (line[x] + a) & 255
            elif f == 2: line[x] = (line[x] + b) & 255
            elif f == 3: line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return w, h, [r[x * bpp:x * bpp + 3] for r in rows for x in range(w)]
prev = None
for path in sys.argv[1:]:
    w, h, px = read(path)
    same = prev is not None and prev[:2] == (w, h)
    differ = sum(p != q for p, q in zip(px, prev[2])) / len(px) if same else 1.0
    print('%dx%d %d %.6f' % (w, h, len(set(px)), differ))
    prev = (w, h, px)
EOF
# png FILE...: the lines of png.py, or "missing" for each file if one of them is missing.
png() {
  local f
  for f in "$@"; do [ -s "$f" ] || { printf 'missing\n%.0s' "$@"; return; }; done
  python3 "$tmp/png.py" "$@"
}
field() { sed -n "$1p" | cut -d' ' -f"$2"; }  # field LINE COLUMN
# at_least X Y / at_most X Y / near X Y TOL: numeric comparisons of decimals.
at_least() { awk -v x="$1" -v y="$2" 'BEGIN { exit !(x != "" && x + 0 >= y + 0) }'; }
at_most() { awk -v x="$1" -v y="$2" 'BEGIN { exit !(x != "" && x + 0 <= y + 0) }'; }
near() { awk -v x="$1" -v y="$2" -v t="$3" 'BEGIN { d = x - y; exit !(x != "" && d <= t && -d <= t) }'; }
shot_time() { sed -n "s/^tactus: screenshot at t = \([0-9.]*\) s: .*$1\$/\1/p" "$2"; }

physics="$src/schedules/physics.yaml"

# (c) No display: a clear message, before anything runs.
env -u DISPLAY "$bin" view "$physics" >"$tmp/nodisp.out" 2>"$tmp/nodisp.err"
echo $? >"$tmp/nodisp.rc"
check "without a display view exits 3" test "$(rc "$tmp/nodisp")" = 3
check "and says it needs one and what to run instead" has "$tmp/nodisp.err" \
  "^tactus: run-time fault: tactus view needs a display (.*DISPLAY.*); without one, render the frames headless: tactus run SCHEDULE --frames DIR$"
check "before running" test ! -s "$tmp/nodisp.out"

# (a) --screenshot: the window's frame is the headless renderer's frame of the same run.
shot_schedule="$src/schedules/grasp.yaml"
run_tactus "$tmp/shot" view "$shot_schedule" --screenshot "$tmp/shot.png" --until '1.5 s' \
  --size 320x180
check "a screenshot exits 0" test "$(rc "$tmp/shot")" = 0
check "and says which frame it saved" has "$tmp/shot.out" \
  "^tactus: screenshot at t = 1.466666666 s: $tmp/shot.png$"
run_tactus "$tmp/head" run "$shot_schedule" --until '1.5 s' --frames "$tmp/head" \
  --size 320x180 --quiet
check "the headless run exits 0" test "$(rc "$tmp/head")" = 0
check "the window ran the same run (digest)" test "$(digest_of "$tmp/shot")" = "$(digest_of "$tmp/head")"
# The same rasteriser draws both; 0.5 % of the pixels leave room for another Mesa path.
png "$tmp/shot.png" "$tmp/head/frame_000044.png" >"$tmp/shot.png.txt"
check "the PNG has the window's size" test "$(field 1 1 <"$tmp/shot.png.txt")" = 320x180
check "and is not blank (at least 8 colours)" at_least "$(field 1 2 <"$tmp/shot.png.txt")" 8
check "it is the headless frame 44 (at most 0.5 % of the pixels differ)" \
  at_most "$(field 2 3 <"$tmp/shot.png.txt")" 0.005

# (b) The window: pause, screenshots before and after an orbit drag and wheel steps, a single
# step, overlays switched off, quit.
mkdir -p "$tmp/cwd"
(cd "$tmp/cwd" && exec "$bin" view "$physics" --size 320x240 >"$tmp/win.out" 2>"$tmp/win.err") &
pid=$!
win=$(timeout 60 xdotool search --sync --name '^tactus view — ')
check "the window opens, named after the command" test -n "$win"
xdotool mousemove --window "$win" 160 120
check "it runs in real time" wait_until 60 title_has 'x real time$'
xdotool key space
check "Space pauses (the title says so)" wait_until 60 title_has ' — paused$'
shots="$tmp/cwd/tactus-view"
xdotool key s
check "S saves tactus-view-000.png in the current directory" wait_until 60 test -s "$shots-000.png"
xdotool mousedown 1
for x in 180 200 220 240; do
  sleep 0.05
  xdotool mousemove --window "$win" "$x" 135
done
xdotool mouseup 1
xdotool key s
check "S again saves tactus-view-001.png" wait_until 60 test -s "$shots-001.png"
xdotool click --repeat 3 --delay 50 4
xdotool key s
check "and tactus-view-002.png" wait_until 60 test -s "$shots-002.png"
xdotool key n
xdotool key s
check "and tactus-view-003.png" wait_until 60 test -s "$shots-003.png"
xdotool key t v s
check "and tactus-view-004.png" wait_until 60 test -s "$shots-004.png"
xdotool key q
wait "$pid"
echo $? >"$tmp/win.rc"
check "Q quits with exit code 0" test "$(rc "$tmp/win")" = 0
png "$shots-000.png" "$shots-001.png" "$shots-002.png" "$shots-003.png" "$shots-004.png" \
  >"$tmp/shots.txt"
check "the drag turned the view (over 5 % of the pixels changed)" \
  at_least "$(field 2 3 <"$tmp/shots.txt")" 0.05
check "three wheel steps zoomed (over 1 % of the pixels changed)" \
  at_least "$(field 3 3 <"$tmp/shots.txt")" 0.01
check "T and V hid the time and the vibration bars (over 1 % of the pixels changed)" \
  at_least "$(field 5 3 <"$tmp/shots.txt")" 0.01
t0=$(shot_time tactus-view-000.png "$tmp/win.out")
check "the screenshots are announced with their time" test -n "$t0"
check "paused, the time stands still" \
  test "$(shot_time tactus-view-002.png "$tmp/win.out")" = "$t0"
t3=$(shot_time tactus-view-003.png "$tmp/win.out")
check "N steps one frame (1/30 s, to the nanosecond)" \
  near "$t3" "$(awk -v t="$t0" 'BEGIN { printf "%.10f", t + 1 / 30 }')" 2e-9
check "closed before the end, it says so" has "$tmp/win.out" " — interrupted$"
check "and prints the digest" has "$tmp/win.out" "^digest [0-9a-f]\{16\}$"

# A run to the end in the window, then R: both are the run `tactus run` makes.
cat >"$tmp/short.yaml" <<EOF
tactus: 1
run: {duration: 1 s, seed: 1}
instances:
  - {name: world, impl: physics.ode, params: {scene: $src/schedules/scenes/drop_wall.yaml}}
expect:
  - {name: the wall stands, port: world.b9_2, field: "p_m[2]", during: [0 s, 0.99 s],
     min: 0.94, max: 0.97}
EOF
run_tactus "$tmp/ref" run "$tmp/short.yaml" --no-progress
(cd "$tmp/cwd" && exec "$bin" view "$tmp/short.yaml" --size 320x240 >"$tmp/end.out" 2>"$tmp/end.err") &
pid=$!
win=$(timeout 60 xdotool search --sync --name "^tactus view — $tmp/short.yaml")
xdotool mousemove --window "$win" 160 120
check "the window says when the run is finished" wait_until 60 title_has ' — finished$'
xdotool key r
check "R restarts the run" wait_until 60 title_has ' — running$\|x real time$'
check "which finishes again" wait_until 60 title_has ' — finished$'
xdotool key Escape
wait "$pid"
echo $? >"$tmp/end.rc"
check "Esc quits with exit code 0" test "$(rc "$tmp/end")" = 0
check "the reference run exits 0" test "$(rc "$tmp/ref")" = 0
check "the paced, restarted run has the digest of tactus run" \
  test "$(digest_of "$tmp/end")" = "$(digest_of "$tmp/ref")"
check "and checks the expectations" has "$tmp/end.out" "^  expect ok   the wall stands: "
wall=$(sed -n 's/^tactus: .*: 1 s simulated in \([0-9.]*\) s wall.*/\1/p' "$tmp/end.out")
check "paced: 1 s simulated takes at least 0.9 s of wall time" at_least "$wall" 0.9
finish
