#!/usr/bin/env bash
# schedules/users/roll_sim.yaml (issue 18 item 3, the thumb-index roll in the physical mode) for
# user 103 of the default population, the best of users 1-200 (docs/experiments.md, "Dextrous
# roll"): the user pinches the foam cube, lifts it, rolls it by more than 90 deg about the roll
# axis (its `roll` event's angle_rad, success) and holds it 1 s (`done`) with no release by the
# classifier before that; about 2 s later the cube slides out of the still fingers, so the run
# exits 1 on exactly the two end-of-run checks. The test fails if the roll turns less, the cube
# is dropped during the tasks, or another expectation fails.
# Usage: roll_sim_test.sh TACTUS_BINARY SOURCE_DIR
set -u
bin="$1"
src="$2"
# shellcheck source=tests/cli/lib.sh
source "$(dirname "$0")/lib.sh"

run_tactus "$tmp/r" run "$src/schedules/users/roll_sim.yaml" --seed 103 --summary "$tmp/r.json" \
  --no-progress
check "user 103 exits 1 (the end-of-run checks)" test "$(rc "$tmp/r")" = 1
check "the classifier lets go only after the hold" has "$tmp/r.out" \
  "expect FAIL the classifier never let go: event 'release' from grasp happened 1 time(s), expected 0"
check "the cube is on the table at the end" has "$tmp/r.out" \
  "expect FAIL the cube is still up in the hand at the end"
check "no other expectation fails" test "$(grep -c 'expect FAIL' "$tmp/r.out")" = 2
facts="$(python3 - "$tmp/r.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
ev = d["events"]
roll = [e for e in ev if e["type"] == "roll"]
done = [e for e in ev if e["type"] == "done"]
release = [e for e in ev if e["type"] == "release" and e["source"] == "grasp"]
print("roll", len(roll), roll[0]["outcome"] if roll else -1,
      int(roll[0]["angle_rad"] >= 1.5708) if roll else 0)
print("done", len(done))
print("released_after_done", int(bool(done) and all(e["t_s"] > done[0]["t_s"] for e in release)))
PY
)"
check "one roll, success, at least 90 deg about the roll axis" has <(echo "$facts") "^roll 1 0 1$"
check "the user did every task" has <(echo "$facts") "^done 1$"
check "no release before the user's hold ended" has <(echo "$facts") "^released_after_done 1$"
finish
