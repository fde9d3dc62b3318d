#!/usr/bin/env bash
# What `tactus run` reports after a run (each component's report()): grasps, releases with
# their speeds, bodies moved and turned, vibration; and that a resumed run reports the same.
# Usage: report_test.sh TACTUS_BINARY SOURCE_DIR
set -u
bin="$1"
src="$2"
# shellcheck source=tests/cli/lib.sh
source "$(dirname "$0")/lib.sh"

grasp="$src/schedules/grasp.yaml"
run_tactus "$tmp/full" run "$grasp" --no-progress
check "grasp.yaml passes" test "$(rc "$tmp/full")" = 0
check "the classifier reports each object's one grasp and release" \
  test "$(grep -cE '^  grasp: (cube|ball) grasped 1 time \(best epsilon 0\.[0-9]{4}\), released 1$' "$tmp/full.out")" = 2
check "each coupling reports its release and speed" \
  test "$(grep -cE '^  couple_(cube|ball): released (cube|ball) at [0-9.]+ s, leaving at [0-9]\.[0-9]{3} m/s$' "$tmp/full.out")" = 2
check "the world reports its two objects moved" has "$tmp/full.out" \
  "^  world: 2 dynamic bodies: 2 moved more than 2 cm from where they started, [0-2] turned more than 45 deg$"
check "the haptics report every actuator's share and peak" has "$tmp/full.out" \
  "^  haptics: vibration (share of the activations, peak amplitude): thumb [0-9]* % [01]\.[0-9][0-9], index "
reports() { grep -E '^  (grasp|couple_[a-z]*|world|haptics): ' "$1"; }

# A run resumed from a checkpoint taken while the cube is held reports the same.
run_tactus "$tmp/first" run "$grasp" --until '2 s' --checkpoint "$tmp/held.ckpt" --no-progress
run_tactus "$tmp/rest" run "$grasp" --resume "$tmp/held.ckpt" --no-progress
check "the resumed run passes" test "$(rc "$tmp/first")$(rc "$tmp/rest")" = 00
check "and reports what the whole run reports" test "$(reports "$tmp/rest.out")" = "$(reports "$tmp/full.out")"

# A schedule without grasps and touches says so.
run_tactus "$tmp/physics" run "$src/schedules/physics.yaml" --no-progress
check "physics.yaml reports its bodies" has "$tmp/physics.out" \
  "^  world: 58 dynamic bodies: [0-9]* moved more than 2 cm"
check "and no grasp, no vibration, as nothing grasps or touches there" \
  test -z "$(grep -E '^  (grasp|haptics):' "$tmp/physics.out")"
finish
