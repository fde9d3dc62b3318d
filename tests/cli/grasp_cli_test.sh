#!/usr/bin/env bash
# `tactus grasp` end to end: the examples' JSON output, standard input, and the pinned message
# and exit code 2 of every kind of bad input (docs/grasp.md).
# Usage: grasp_cli_test.sh TACTUS_BINARY SOURCE_DIR
set -u
bin="$(realpath "$1")"
src="$2"
# shellcheck source=tests/cli/lib.sh
source "$(dirname "$0")/lib.sh"

example="$src/examples/grasp/three_fingers.json"
run_tactus "$tmp/ok" grasp "$example"
check "example exits 0" test "$(rc "$tmp/ok")" = 0
check "example prints one line" test "$(wc -l <"$tmp/ok.out")" = 1
check "example output" has "$tmp/ok.out" \
  '^{"force_closure": true, "epsilon": 0\.2759251556860[0-9]*, "volume": 0\.0788798351572[0-9]*, "rank": 6, "wrenches": 24}$'
check "example prints nothing on stderr" test ! -s "$tmp/ok.err"
"$bin" grasp - <"$example" >"$tmp/stdin.out" 2>"$tmp/stdin.err"
check "stdin exits 0" test $? = 0
check "stdin gives the same line" cmp -s "$tmp/ok.out" "$tmp/stdin.out"
# The mesh example, run from elsewhere: the mesh path is relative to the JSON file.
(cd "$tmp" && "$bin" grasp "$src/examples/grasp/box_form_closure.json" >"$tmp/box.out" 2>&1)
check "mesh example: seven frictionless contacts close" \
  has "$tmp/box.out" '^{"force_closure": true, "epsilon": 0\.0644156[0-9]*, .*"rank": 6, "wrenches": 21}$'

# Not closed: two antipodal fingers (rank 5).
cat >"$tmp/two.json" <<'JSON'
{"object": {"com": [0, 0, 0], "max_radius": 1}, "friction_edges": 8,
 "contacts": [{"position": [1, 0, 0], "normal": [-1, 0, 0], "mu": 0.8},
              {"position": [-1, 0, 0], "normal": [1, 0, 0], "mu": 0.8}]}
JSON
run_tactus "$tmp/two" grasp "$tmp/two.json"
check "two fingers exit 0" test "$(rc "$tmp/two")" = 0
check "two fingers are not closed" has "$tmp/two.out" \
  '^{"force_closure": false, "epsilon": 0, "volume": 0, "rank": 5, "wrenches": 16}$'

# bad NAME EXPECTED_STDERR_REGEX JSON: exit 2, nothing on stdout, the pinned message.
bad() {
  local name="$1" message="$2"
  printf '%s\n' "$3" >"$tmp/$name.json"
  run_tactus "$tmp/$name" grasp "$tmp/$name.json"
  check "$name exits 2" test "$(rc "$tmp/$name")" = 2
  check "$name prints nothing on stdout" test ! -s "$tmp/$name.out"
  check "$name message" has "$tmp/$name.err" "^tactus grasp: $tmp/$name.json:$message\$"
}
obj='"object": {"com": [0, 0, 0], "max_radius": 1}'
c0='{"position": [1, 0, 0], "normal": [-1, 0, 0], "mu": 0.5}'
bad non_unit "1:117: contacts\[0\]\.normal: not a unit vector (length 0\.5); expected a unit vector pointing into the object" \
  "{$obj, \"friction_edges\": 8, \"contacts\": [{\"position\": [1, 0, 0], \"normal\": [-0.5, 0, 0], \"mu\": 0.5}]}"
bad zero_normal "1:117: contacts\[0\]\.normal: is zero; expected a unit vector pointing into the object" \
  "{$obj, \"friction_edges\": 8, \"contacts\": [{\"position\": [1, 0, 0], \"normal\": [0, 0, 0], \"mu\": 0.5}]}"
bad negative_mu "1:135: contacts\[0\]\.mu: got -0\.1; expected a friction coefficient, finite and >= 0 (0: frictionless)" \
  "{$obj, \"friction_edges\": 8, \"contacts\": [{\"position\": [1, 0, 0], \"normal\": [-1, 0, 0], \"mu\": -0.1}]}"
bad few_edges "1:67: friction_edges: got 2; expected 3 to 1024 edges of the friction pyramid (8 is usual)" \
  "{$obj, \"friction_edges\": 2, \"contacts\": [$c0]}"
bad missing_mu "1:83: contacts\[0\]: missing key 'mu' (the friction coefficient, >= 0)" \
  "{$obj, \"friction_edges\": 8, \"contacts\": [{\"position\": [1, 0, 0], \"normal\": [-1, 0, 0]}]}"
bad unknown_key "1:140: unknown key 'radius' in contacts\[0\]; expected one of: position, normal, mu, tangent" \
  "{$obj, \"friction_edges\": 8, \"contacts\": [{\"position\": [1, 0, 0], \"normal\": [-1, 0, 0], \"mu\": 0.5, \"radius\": 1}]}"
bad nan "1:135: contacts\[0\]\.mu: not a finite number ('\.nan'); JSON has no NaN or infinity, give a finite number" \
  "{$obj, \"friction_edges\": 8, \"contacts\": [{\"position\": [1, 0, 0], \"normal\": [-1, 0, 0], \"mu\": .nan}]}"
bad huge "1:118: contacts\[0\]\.normal: not a finite number ('1e999'); JSON has no NaN or infinity, give a finite number" \
  "{$obj, \"friction_edges\": 8, \"contacts\": [{\"position\": [1, 0, 0], \"normal\": [1e999, 0, 0], \"mu\": 0.5}]}"
bad string_mu "1:135: contacts\[0\]\.mu: expected a number, got the string \"0\.5\"" \
  "{$obj, \"friction_edges\": 8, \"contacts\": [{\"position\": [1, 0, 0], \"normal\": [-1, 0, 0], \"mu\": \"0.5\"}]}"
bad short_vector "1:96: contacts\[0\]\.position: expected a list of 3 numbers, got a list" \
  "{$obj, \"friction_edges\": 8, \"contacts\": [{\"position\": [1, 0], \"normal\": [-1, 0, 0], \"mu\": 0.5}]}"
bad no_contacts_list "1:82: contacts: expected a list, got a map" \
  "{$obj, \"friction_edges\": 8, \"contacts\": {}}"
bad syntax "2:1: not valid JSON: .*" "{$obj, \"friction_edges\": 8, \"contacts\": ["
bad no_mesh "1:21: object\.mesh: .*nope\.obj.*" \
  "{\"object\": {\"mesh\": \"nope.obj\"}, \"friction_edges\": 8, \"contacts\": [$c0]}"

run_tactus "$tmp/unreadable" grasp "$tmp/does_not_exist.json"
check "unreadable file exits 2" test "$(rc "$tmp/unreadable")" = 2
check "unreadable file message" has "$tmp/unreadable.err" \
  "^tactus grasp: $tmp/does_not_exist.json: cannot read the file$"
finish
