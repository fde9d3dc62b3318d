#!/usr/bin/env bash
# The command line's own checks: parse errors, numeric options, `devices` arguments and
# `tactus list NAME` all exit 2 with the pinned message, before anything runs.
# Usage: args_test.sh TACTUS_BINARY SOURCE_DIR
set -u
bin="$1"
src="$2"
# shellcheck source=tests/cli/lib.sh
source "$(dirname "$0")/lib.sh"

demo="$src/schedules/demo.yaml"
n=0
# refused MESSAGE_REGEX ARGS...: exit 2, nothing on stdout, the message on stderr's first line.
refused() {
  local message="$1"; shift
  n=$((n + 1))
  run_tactus "$tmp/r$n" "$@"
  check "$* exits 2" test "$(rc "$tmp/r$n")" = 2
  check "$* prints nothing on stdout" test ! -s "$tmp/r$n.out"
  check "$* message" test "$(head -1 "$tmp/r$n.err")" = "tactus: error: $message"
}
# The parser's errors add which --help to run.
hint() { check "$1 names its --help" test "$(sed -n 2p "$tmp/r$n.err")" = "Run '$1 --help' for the options."; }

refused "A subcommand is required"
hint tactus
refused "schedule is required" run
hint "tactus run"
refused "The following argument was not expected: --bogus" run "$demo" --bogus
hint "tactus run"
refused "A subcommand is required" trace
hint "tactus trace"
refused "--type is required" devices probe /dev/null
hint "tactus devices probe"
refused "--type: fastrack not in {cyberglove,fastrak}" devices probe /dev/null --type fastrack
"$bin" --help >/dev/null 2>&1
check "--help exits 0" test $? = 0
"$bin" devices probe --help >/dev/null 2>&1
check "devices probe --help exits 0" test $? = 0

# Integers: in range, decimal, whole; never saturated or wrapped.
seed_range="expected an integer from 0 to 9223372036854775807"
for bad in -1 9223372036854775808 18446744073709551616 1.5 1e3 0x10 seven ""; do
  refused "--seed: $seed_range, got '$bad'" run "$demo" --seed "$bad"
  refused "--seed: $seed_range, got '$bad'" view "$demo" --seed "$bad"
done
run_tactus "$tmp/top" run "$demo" --seed 9223372036854775807 --quiet
check "the largest seed runs" test "$(rc "$tmp/top")" = 0
for bad in 0 -5 1001 1.5 99999999999999999999; do
  refused "--fps: expected an integer from 1 to 1000, got '$bad'" run "$demo" --frames "$tmp/f" --fps "$bad"
done
refused "--size: expected WIDTHxHEIGHT in pixels, e.g. 1280x720, got '99999999999999999999x9'" \
  run "$demo" --frames "$tmp/f" --size 99999999999999999999x9
refused "--size: expected WIDTHxHEIGHT in pixels, e.g. 1280x720, got '0x720'" \
  run "$demo" --frames "$tmp/f" --size 0x720
for bad in 0 -9600 96.5 99999999999; do
  refused "--baud: expected an integer from 1 to 2147483647, got '$bad'" \
    devices probe /dev/null --type fastrak --baud "$bad"
  refused "--baud: expected an integer from 1 to 2147483647, got '$bad'" \
    devices calibrate /dev/null -o "$tmp/c.yaml" --baud "$bad"
done

# Seconds: finite, > 0, at most 1e6.
for bad in -1 0 nan inf -inf 1e7 1e999 ten; do
  refused "--for: expected a number of seconds, > 0 and at most 1e+06, got '$bad'" \
    emulate fastrak --for "$bad"
  refused "--seconds: expected a number of seconds, > 0 and at most 1e+06, got '$bad'" \
    devices calibrate /dev/null -o "$tmp/c.yaml" --seconds "$bad"
done

# devices probe and calibrate: the port and the rate before any byte is sent.
refused "--baud 12345: not a rate a serial port supports; use 1200, 2400, 4800, 9600, 19200, 38400, 57600, 115200 or 230400" \
  devices probe /dev/null --type cyberglove --baud 12345
refused "$tmp/none: No such file or directory; expected a serial port such as /dev/ttyUSB0 (ls /dev/tty*)" \
  devices probe "$tmp/none" --type fastrak
refused "/dev/null: not a terminal device; expected a serial port such as /dev/ttyUSB0" \
  devices probe /dev/null --type fastrak
refused "$tmp: not a terminal device; expected a serial port such as /dev/ttyUSB0" \
  devices probe "$tmp" --type cyberglove
refused "/dev/null: not a terminal device; expected a serial port such as /dev/ttyUSB0" \
  devices calibrate /dev/null -o "$tmp/c.yaml"
check "calibrate wrote nothing" test ! -e "$tmp/c.yaml"

# tactus list NAME: an unknown name is an error, with the nearest known one.
refused "no implementation 'filter.lowpas'; did you mean 'filter.lowpass'? (\`tactus list\` shows all)" \
  list filter.lowpas
refused "no implementation 'no.such.impl'; \`tactus list\` shows the known implementations" \
  list signal.sine no.such.impl
finish
