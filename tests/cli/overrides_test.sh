#!/usr/bin/env bash
# `tactus run --set PATH=VALUE` (docs/schedules.md, Overrides): an override gives the digest of
# the same edit made in a copy of the file (the schedule's, and a scene's it names); an unknown
# path or a value of the wrong type is exit 2 naming the override; the summary and the trace
# header carry the overrides.
# Usage: overrides_test.sh TACTUS_BINARY SOURCE_DIR
set -u
bin="$1"
src="$2"
# shellcheck source=tests/cli/lib.sh
source "$(dirname "$0")/lib.sh"

mkdir -p "$tmp/models"
cp -r "$src/schedules" "$tmp/schedules"
cp -r "$src/models/assets" "$tmp/models/assets"
demo="$src/schedules/demo.yaml"

# A parameter, and a list item by index: the digest equals that of the edited copy's run.
sed 's/cutoff_Hz: 2,/cutoff_Hz: 3,/' "$demo" >"$tmp/schedules/cutoff.yaml"
sed 's/gains: \[1, 1, -1\]/gains: [1, 1, -0.5]/' "$demo" >"$tmp/schedules/gains.yaml"
run_tactus "$tmp/base" run "$demo" --quiet --trace "$tmp/base.trace"
run_tactus "$tmp/cutoff_edit" run "$tmp/schedules/cutoff.yaml" --quiet
run_tactus "$tmp/cutoff_set" run "$demo" --quiet --set smooth.cutoff_Hz=3 \
  --summary "$tmp/cutoff.json" --trace "$tmp/cutoff.trace"
check "the edit changes the digest" [ "$(digest_of "$tmp/cutoff_edit")" != "$(digest_of "$tmp/base")" ]
check "an override gives the edited file's digest" \
  [ "$(rc "$tmp/cutoff_set")" = 0 -a "$(digest_of "$tmp/cutoff_set")" = "$(digest_of "$tmp/cutoff_edit")" ]
run_tactus "$tmp/gains_edit" run "$tmp/schedules/gains.yaml" --quiet
run_tactus "$tmp/gains_set" run "$demo" --quiet --set 'mix.gains[2]=-0.5'
check "a list item by index" [ "$(digest_of "$tmp/gains_set")" = "$(digest_of "$tmp/gains_edit")" ]
check "with the edit's digest changed too" [ "$(digest_of "$tmp/gains_edit")" != "$(digest_of "$tmp/base")" ]

# The scene a solver loads, its material by name.
scene="$tmp/schedules/scenes/drop_wall.yaml"
sed -i 's/{name: rubber, mu: 0.8, restitution: 0.5,/{name: rubber, mu: 0.8, restitution: 0.1,/' "$scene"
run_tactus "$tmp/scene_base" run "$src/schedules/physics.yaml" --quiet --until "1 s"
run_tactus "$tmp/scene_edit" run "$tmp/schedules/physics.yaml" --quiet --until "1 s"
run_tactus "$tmp/scene_set" run "$src/schedules/physics.yaml" --quiet --until "1 s" \
  --set 'world.scene.materials[rubber].restitution=0.1'
check "the scene edit changes the digest" \
  [ "$(digest_of "$tmp/scene_edit")" != "$(digest_of "$tmp/scene_base")" ]
check "a scene override gives the edited scene's digest" \
  [ "$(digest_of "$tmp/scene_set")" = "$(digest_of "$tmp/scene_edit")" ]

# The summary and the trace header name the overrides.
check "the summary lists the override" has "$tmp/cutoff.json" '"overrides": \["smooth.cutoff_Hz=3"\]'
check "the trace header holds the override" grep -q -a 'smooth.cutoff_Hz=3' "$tmp/cutoff.trace"
run_tactus "$tmp/diff" trace diff "$tmp/base.trace" "$tmp/cutoff.trace"
check "trace diff names the overrides" has "$tmp/diff.out" \
  "^note: the runs had different overrides: $tmp/base.trace: no --set; $tmp/cutoff.trace: --set smooth.cutoff_Hz=3\$"
check "no override, an empty list" bash -c "'$bin' run '$demo' --quiet --summary '$tmp/b.json' >/dev/null && grep -q '\"overrides\": \[\]' '$tmp/b.json'"

# A checkpoint remembers the overrides: resuming it with others is refused.
run_tactus "$tmp/ck" run "$demo" --quiet --until "1 s" --set smooth.cutoff_Hz=3 --checkpoint "$tmp/ck.bin"
run_tactus "$tmp/resume_same" run "$demo" --quiet --set smooth.cutoff_Hz=3 --resume "$tmp/ck.bin"
check "resuming with the same overrides gives the digest" \
  [ "$(digest_of "$tmp/resume_same")" = "$(digest_of "$tmp/cutoff_set")" ]
run_tactus "$tmp/resume_other" run "$demo" --quiet --resume "$tmp/ck.bin"
check "resuming without them: exit 2" [ "$(rc "$tmp/resume_other")" = 2 ]
check "resuming without them: message" has "$tmp/resume_other.err" "(or with other --set overrides)"

# Errors: exit 2, naming the override.
expect_error() {  # expect_error NAME MESSAGE ARGS...
  local name="$1" message="$2"; shift 2
  run_tactus "$tmp/err" "$@"
  check "$name: exit 2" [ "$(rc "$tmp/err")" = 2 ]
  check "$name: message" [ "$(cat "$tmp/err.err")" = "tactus: error: $message" ]
}
expect_error "unknown instance" \
  "--set smoth.cutoff_Hz: no instance or schedule key 'smoth'; did you mean 'smooth'?" \
  run "$demo" --set smoth.cutoff_Hz=3
expect_error "unknown parameter" \
  "--set smooth.cutof_Hz=3: instance 'smooth': unknown parameter 'cutof_Hz' for 'filter.lowpass'; expected one of: cutoff_Hz, unit" \
  run "$demo" --set smooth.cutof_Hz=3
expect_error "wrong type" \
  "--set smooth.cutoff_Hz=fast: instance 'smooth', parameter 'cutoff_Hz': expected a number, got 'fast'" \
  run "$demo" --set smooth.cutoff_Hz=fast
expect_error "unknown scene material" \
  "--set world.scene.materials[rubbr].mu: no item named 'rubbr' in 'materials'; did you mean 'rubber'?" \
  validate "$src/schedules/physics.yaml" --set 'world.scene.materials[rubbr].mu=1'
expect_error "wrong type in the scene" \
  "--set world.scene.materials[rubber].mu=[1]: material 'rubber': mu: expected a number, got a list" \
  run "$src/schedules/physics.yaml" --set 'world.scene.materials[rubber].mu=[1]'
expect_error "malformed" "--set: expected PATH=VALUE, e.g. filter.cutoff_Hz=5; got 'smooth'" \
  run "$demo" --set smooth
finish
