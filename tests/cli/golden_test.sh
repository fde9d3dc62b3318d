#!/usr/bin/env bash
# tools/golden.sh on a copy of two schedules: a recorded digest passes, a changed one fails
# naming the schedule, recording needs a reason, and the reason goes into the file's history.
# Usage: golden_test.sh TACTUS_BINARY SOURCE_DIR
set -u
bin="$1"
src="$2"
# shellcheck source=tests/cli/lib.sh
source "$src/tests/cli/lib.sh"

mkdir -p "$tmp/src/schedules/scenes" "$tmp/src/models"
cp "$src/schedules/demo.yaml" "$src/schedules/physics.yaml" "$tmp/src/schedules/"
cp "$src/schedules/scenes/drop_wall.yaml" "$tmp/src/schedules/scenes/"
cp -r "$src/models/assets" "$tmp/src/models/"
golden() { bash "$src/tools/golden.sh" "$bin" "$tmp/src" Test "$@"; }
file="$tmp/src/schedules/golden/Test.txt"
mkdir -p "$(dirname "$file")"

golden >"$tmp/none.out" 2>&1
check "without golden digests the check fails" test $? = 1
check "and says how to record them" has "$tmp/none.out" \
  "^no golden digests for build profile Test: record them with ./tactus golden --update"

golden --update >"$tmp/noreason.out" 2>&1
check "recording without a reason exits 2" test $? = 2
check "and asks for one" has "$tmp/noreason.out" "^golden: --update needs a reason"
check "and writes nothing" test ! -e "$file"

golden --update "first digests" >"$tmp/first.out" 2>&1
check "recording with a reason exits 0" test $? = 0
demo=$("$bin" run "$tmp/src/schedules/demo.yaml" --quiet | sed -n 's/^digest //p')
check "the file holds tactus run's digest" has "$file" "^schedules/demo.yaml $demo$"
check "and the reason with the schedules it changed" has "$file" \
  "^# [0-9-]* schedules/demo.yaml schedules/physics.yaml: first digests$"
golden >"$tmp/ok.out" 2>&1
check "then the check passes" test $? = 0

# A digest that differs: the check fails and names the schedule and what to do.
sed -i "s/^schedules\/physics.yaml [0-9a-f]*$/schedules\/physics.yaml 0123456789abcdef/" "$file"
golden >"$tmp/diff.out" 2>&1
check "a changed digest fails the check" test $? = 1
check "naming the schedule and both digests" has "$tmp/diff.out" \
  "^FAIL: schedules/physics.yaml: digest [0-9a-f]\{16\}, golden 0123456789abcdef$"
check "and saying how to record an intended change" has "$tmp/diff.out" \
  "^  ./tactus golden --update 'what changed and why'"
golden --update "physics: a test of the history" >/dev/null 2>&1
check "the second reason names only the changed schedule" has "$file" \
  "^# [0-9-]* schedules/physics.yaml: physics: a test of the history$"
check "and the first one stays" has "$file" "first digests$"
golden >/dev/null 2>&1
check "and the check passes again" test $? = 0
finish
