#!/usr/bin/env bash
# The devices from the command line: one schedule run with simulated devices, with the real
# adapters against emulators, and replayed from the adapters' journals; `tactus emulate`,
# `tactus devices probe` and `tactus devices calibrate`; device faults and their exit codes.
# Usage: devices_cli_test.sh TACTUS_BINARY SOURCE_DIR
set -u
bin="$1"
src="$2"
# shellcheck source=tests/cli/lib.sh
source "$(dirname "$0")/lib.sh"

# Nothing here depends on how fast the machine is: a run steps the emulators it starts with its
# own time, and a standalone emulator is waited for (its pty path, each polled record) with
# deadlines that only a failure reaches.
# wait_for_output FILE: until FILE has content, for at most 60 s.
wait_for_output() {
  local i
  for i in $(seq 600); do [ -s "$1" ] && return; sleep 0.1; done
}

# A copy of the schedule, so its relative recordings/ folder is in the scratch directory.
cp "$src/schedules/devices.yaml" "$tmp/devices.yaml"
hw=(--impl glove=glove.hw.cyberglove --impl tracker=tracker.hw.fastrak
    --impl touch=haptic.hw.cybertouch)
replay=(--impl glove=glove.replay --impl tracker=tracker.replay --impl touch=haptic.replay)
journals=(--journal glove="$tmp/recordings/glove.journal"
          --journal tracker="$tmp/recordings/tracker.journal"
          --journal touch="$tmp/recordings/touch.journal")

run_tactus "$tmp/sim" run "$tmp/devices.yaml" --no-progress
check "simulated devices: expectations pass" test "$(rc "$tmp/sim")" = 0
check "simulated devices: 8 expectations" test "$(grep -c "expect ok" "$tmp/sim.out")" = 8
run_tactus "$tmp/hw" run "$tmp/devices.yaml" "${hw[@]}" "${journals[@]}" --no-progress
check "adapters against emulators: expectations pass" test "$(rc "$tmp/hw")" = 0
check "adapters against emulators: 8 expectations" test "$(grep -c "expect ok" "$tmp/hw.out")" = 8
check "adapters write their journals" test -s "$tmp/recordings/glove.journal"
run_tactus "$tmp/re" run "$tmp/devices.yaml" "${replay[@]}" --no-progress
check "replay: expectations pass" test "$(rc "$tmp/re")" = 0
check "replay reproduces the adapter run's digest" \
  test "$(digest_of "$tmp/re")" = "$(digest_of "$tmp/hw")"
run_tactus "$tmp/badimpl" run "$tmp/devices.yaml" --impl hand=glove.sim
check "--impl on an unknown instance exits 2" test "$(rc "$tmp/badimpl")" = 2
check "--impl message" has "$tmp/badimpl.err" "--impl: no instance named 'hand' in"

# A device that disconnects mid-run ends it (exit 3) with the trace and journal on disk.
sed 's/glove.hw.cyberglove: {port: emulator}/glove.hw.cyberglove: {port: emulator, emulator: "disconnect_at=1s"}/' \
  "$tmp/devices.yaml" >"$tmp/unplugged.yaml"
run_tactus "$tmp/dc" run "$tmp/unplugged.yaml" "${hw[@]}" --trace "$tmp/dc.trace" \
  --journal glove="$tmp/dc.journal" --no-progress
check "a disconnect exits 3" test "$(rc "$tmp/dc")" = 3
# The glove and the CyberTouch share the line: whichever notices first reports it.
check "a disconnect names the device and the fix" \
  has "$tmp/dc.err" "'\(glove\|touch\)': the line /dev/pts/[0-9]* hung up .*or set on_disconnect: hold"
run_tactus "$tmp/dcx" trace export "$tmp/dc.trace" --csv --ports glove.sample_time_ns
check "the trace up to the disconnect is readable" test "$(wc -l <"$tmp/dcx.out")" -ge 90
run_tactus "$tmp/dcj" trace export "$tmp/dc.journal" --csv
check "the journal up to the disconnect is readable" test "$(wc -l <"$tmp/dcj.out")" -ge 90

# A port that does not exist: exit 2 before anything runs, with the parameter's place.
sed 's|glove.hw.cyberglove: {port: emulator}|glove.hw.cyberglove: {port: /dev/ttyNOPE3}|' \
  "$tmp/devices.yaml" >"$tmp/noport.yaml"
run_tactus "$tmp/np" run "$tmp/noport.yaml" --impl glove=glove.hw.cyberglove
check "a missing port exits 2" test "$(rc "$tmp/np")" = 2
check "a missing port names the file, line and fix" \
  has "$tmp/np.err" "noport.yaml:[0-9]*:[0-9]*: instance 'glove', parameter 'port': no serial port /dev/ttyNOPE3: is the device plugged in"

# `tactus emulate` prints its pty; `devices probe` reads what the device reports.
cat >"$tmp/wave.yaml" <<'EOF'
keyframes:
  - {at: 0 s, posture: open}
  - {at: 0.4 s, posture: fist}
  - {at: 0.8 s, posture: open}
  - {at: 1.2 s, posture: fist}
  - {at: 1.6 s, posture: open}
EOF
# --for: a bound in case the script dies; the emulators are stopped with kill.
"$bin" emulate cyberglove --script "$tmp/wave.yaml" --for 300 >"$tmp/emu.out" 2>"$tmp/emu.err" &
emu=$!
wait_for_output "$tmp/emu.out"
pty=$(head -1 "$tmp/emu.out")
check "emulate prints a pty path" test -c "$pty"
run_tactus "$tmp/probe" devices probe "$pty" --type cyberglove
check "probe exits 0" test "$(rc "$tmp/probe")" = 0
check "probe: sensor count" has "$tmp/probe.out" "^sensors: 18$"
check "probe: CyberTouch present" has "$tmp/probe.out" "^cybertouch: yes$"
check "probe: firmware text" has "$tmp/probe.out" "^information: CyberGlove"
check "probe: a measured rate" has "$tmp/probe.out" "^record rate: [1-9][0-9]* records/s"
run_tactus "$tmp/cal" devices calibrate "$pty" --seconds 1.5 -o "$tmp/cal.yaml"
check "calibrate exits 0" test "$(rc "$tmp/cal")" = 0
check "calibrate writes an 18-sensor file" has "$tmp/cal.yaml" "^sensors: 18"
check "calibrate maps index_mcp" has "$tmp/cal.yaml" "index_mcp: {gain_rad_per_count:"
# tactus itself, pointed at the standalone emulator's pty as at a real glove: each activation
# waits for its polled record, up to a timeout no healthy line reaches.
cat >"$tmp/on_pty.yaml" <<EOF
run: {duration: 0.5 s}
instances:
  - {name: glove, impl: glove.hw.cyberglove, rate: 100 Hz, params: {port: $pty, timeout: 60 s}}
expect:
  - {port: glove.health, field: state, during: [0 s, 0.49 s], max: 0}
  - {port: glove.health, field: samples, at: 0.49 s, value: 50}
EOF
run_tactus "$tmp/onpty" run "$tmp/on_pty.yaml" --no-progress
check "a schedule runs against the standalone emulator" test "$(rc "$tmp/onpty")" = 0
kill "$emu" 2>/dev/null; wait "$emu" 2>/dev/null
check "emulate reports the bytes it sent" has "$tmp/emu.err" "stopped; [1-9][0-9]* bytes sent"

"$bin" emulate fastrak --emulator stations=2 --for 300 >"$tmp/ft.out" 2>/dev/null &
emu=$!
wait_for_output "$tmp/ft.out"
run_tactus "$tmp/ftp" devices probe "$(head -1 "$tmp/ft.out")" --type fastrak
check "fastrak probe exits 0" test "$(rc "$tmp/ftp")" = 0
check "fastrak probe: two stations" has "$tmp/ftp.out" "^stations: 1 2$"
# The probe counts the newest records it takes on the wall clock: 60 a second when the machine
# keeps up with the free-running emulator, fewer when it does not (the reader takes only the
# newest), never more. So only the bound holds on any machine: station 1 gets at most half of
# the 120 Hz (the emulator's own test checks the exact sharing, tests/models/devices/).
rate=$(sed -n 's|^record rate: \([0-9]*\) records/s for station 1 .*|\1|p' "$tmp/ftp.out")
check "fastrak probe: 120 Hz shared by two stations" test "${rate:-0}" -ge 1 -a "${rate:-0}" -le 65
kill "$emu" 2>/dev/null; wait "$emu" 2>/dev/null
run_tactus "$tmp/nop" devices probe /dev/ttyNOPE4 --type fastrak
check "probing a missing port exits 2" test "$(rc "$tmp/nop")" = 2
check "probing a missing port says so" has "$tmp/nop.err" "^tactus: error: /dev/ttyNOPE4: No such file or directory; expected a serial port"
run_tactus "$tmp/badset" emulate cyberglove --emulator "sensors=20"
check "a bad emulator setting exits 2" test "$(rc "$tmp/badset")" = 2

finish
