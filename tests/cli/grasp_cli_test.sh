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
bad negative_mu "1:135: contacts\[0\]\.mu: got -0\.1; expected a friction coefficient from 0 (frictionless) to 100" \
  "{$obj, \"friction_edges\": 8, \"contacts\": [{\"position\": [1, 0, 0], \"normal\": [-1, 0, 0], \"mu\": -0.1}]}"
bad few_edges "1:67: friction_edges: got 2; expected 3 to 16 edges of the friction pyramid (8 is usual)" \
  "{$obj, \"friction_edges\": 2, \"contacts\": [$c0]}"
bad missing_mu "1:83: contacts\[0\]: missing key 'mu' (the friction coefficient, >= 0)" \
  "{$obj, \"friction_edges\": 8, \"contacts\": [{\"position\": [1, 0, 0], \"normal\": [-1, 0, 0]}]}"
bad unknown_key "1:140: unknown key 'radius' in contacts\[0\]; expected one of: position, normal, mu, tangent" \
  "{$obj, \"friction_edges\": 8, \"contacts\": [{\"position\": [1, 0, 0], \"normal\": [-1, 0, 0], \"mu\": 0.5, \"radius\": 1}]}"
bad nan "1:135: not valid JSON: '\.nan'; JSON has no NaN or infinity, give a finite number" \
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

bad huge_mu "1:135: contacts\[0\]\.mu: got 100\.5; expected a friction coefficient from 0 (frictionless) to 100" \
  "{$obj, \"friction_edges\": 8, \"contacts\": [{\"position\": [1, 0, 0], \"normal\": [-1, 0, 0], \"mu\": 100.5}]}"
bad many_edges "1:67: friction_edges: got 17; expected 3 to 16 edges of the friction pyramid (8 is usual)" \
  "{$obj, \"friction_edges\": 17, \"contacts\": [$c0]}"
# 17 contacts × 16 edges: too many wrenches for the volume's hull (docs/grasp.md).
many="$c0"
for _ in $(seq 16); do many="$many, $c0"; done
bad many_wrenches "1:83: contacts: 17 contacts × 16 friction edges make 272 wrenches; the volume (a full 6-D hull) takes at most 256: give fewer contacts or edges" \
  "{$obj, \"friction_edges\": 16, \"contacts\": [$many]}"

# Strict JSON only: what YAML (and lenient JSON readers) would take.
bad trailing_comma "1:139: not valid JSON: a trailing comma before '\]'; remove it" \
  "{$obj, \"friction_edges\": 8, \"contacts\": [$c0,]}"
bad trailing_comma_object "1:46: not valid JSON: a trailing comma before '}'; remove it" \
  "{\"object\": {\"com\": [0, 0, 0], \"max_radius\": 1,}, \"friction_edges\": 8, \"contacts\": [$c0]}"
bad comment "1:2: not valid JSON: a comment; JSON has no comments, remove it" \
  "{// the grasp
$obj, \"friction_edges\": 8, \"contacts\": [$c0]}"
bad hash_comment "1:1: not valid JSON: unexpected '#'; expected a value: an object, a list, a string, a number, true, false or null" \
  "# the grasp"
bad single_quotes "1:2: not valid JSON: a single-quoted key; JSON keys are strings in double quotes" \
  "{'object': {}}"
bad single_quoted_value "1:21: not valid JSON: a single-quoted string; JSON strings are in double quotes" \
  "{\"object\": {\"mesh\": 'box.obj'}}"
bad nan_word "1:135: not valid JSON: 'NaN'; JSON has no NaN or infinity, give a finite number" \
  "{$obj, \"friction_edges\": 8, \"contacts\": [{\"position\": [1, 0, 0], \"normal\": [-1, 0, 0], \"mu\": NaN}]}"
bad infinity "1:135: not valid JSON: '-Infinity'; JSON has no NaN or infinity, give a finite number" \
  "{$obj, \"friction_edges\": 8, \"contacts\": [{\"position\": [1, 0, 0], \"normal\": [-1, 0, 0], \"mu\": -Infinity}]}"
bad leading_zero "1:67: not valid JSON: the number '08' is not in JSON's form; write e.g\. 0\.5, -2 or 1e-3" \
  "{$obj, \"friction_edges\": 08, \"contacts\": [$c0]}"
bad bare_word "1:67: not valid JSON: the bare word 'eight'; expected a value: an object, a list, a string (in double quotes), a number, true, false or null" \
  "{$obj, \"friction_edges\": eight, \"contacts\": [$c0]}"
bad garbage "1:142: not valid JSON: unexpected 'x' after the value; a JSON file holds one value" \
  "{$obj, \"friction_edges\": 8, \"contacts\": [$c0]} x"
bad two_documents "2:1: not valid JSON: unexpected '-' after the value; a JSON file holds one value" \
  "{$obj, \"friction_edges\": 8, \"contacts\": [$c0]}
--- {}"
bad bom "1:1: not valid JSON: a byte-order mark (U+FEFF) before the value; save the file as UTF-8 without one" \
  "$(printf '\357\273\277'){$obj, \"friction_edges\": 8, \"contacts\": [$c0]}"
bad duplicate_key "1:70: not valid JSON: the key 'friction_edges' appears twice in this object (first at 1:49); keep one" \
  "{$obj, \"friction_edges\": 8, \"friction_edges\": 9, \"contacts\": [$c0]}"
bad escaped_duplicate "1:140: not valid JSON: the key 'mu' appears twice in this object (first at 1:129); keep one" \
  "{$obj, \"friction_edges\": 8, \"contacts\": [{\"position\": [1, 0, 0], \"normal\": [-1, 0, 0], \"mu\": 0.5, \"m\\u0075\": 1}]}"
bad missing_colon "1:11: not valid JSON: expected ':' after the key 'object', got '{'" '{"object" {}}'
bad missing_comma "1:31: not valid JSON: expected ',' or '}' after the member of an object, got '\"'" \
  '{"object": {}, "contacts": [] "friction_edges": 8}'
bad deep "1:65: not valid JSON: nested deeper than 64 objects and lists" "$(printf '[%.0s' $(seq 70))"
bad control_char "1:23: not valid JSON: byte 0x09 (a control character) in a string; write it as an escape, e\.g\. \\\\n" \
  "{\"object\": {\"mesh\": \"a$(printf '\t')b.obj\"}}"
bad bad_escape "1:22: not valid JSON: the escape '\\\\x' in a string; JSON has \\\\\" \\\\\\\\ \\\\/ \\\\b \\\\f \\\\n \\\\r \\\\t and \\\\uXXXX" \
  '{"object": {"mesh": "\x41.obj"}}'
bad surrogate "1:22: not valid JSON: an unpaired UTF-16 surrogate \\\\u escape" \
  '{"object": {"mesh": "\ud800.obj"}}'
bad bad_utf8 "1:22: not valid JSON: invalid UTF-8 at byte 0xff in a string; save the file as UTF-8" \
  "{\"object\": {\"mesh\": \"$(printf '\377').obj\"}}"
bad empty "2:1: not valid JSON: the file ends where a value was expected" ""

mkdir "$tmp/dir.json"
run_tactus "$tmp/dir" grasp "$tmp/dir.json"
check "a directory exits 2" test "$(rc "$tmp/dir")" = 2
check "a directory message" has "$tmp/dir.err" "^tactus grasp: $tmp/dir.json: cannot open the grasp file: Is a directory$"
head -c 17000000 /dev/zero >"$tmp/big.json"
run_tactus "$tmp/big" grasp "$tmp/big.json"
check "a file over 16 MiB exits 2" test "$(rc "$tmp/big")" = 2
check "a file over 16 MiB message" has "$tmp/big.err" \
  "^tactus grasp: $tmp/big.json: cannot open the grasp file: it is too large (17000000 bytes; at most 16 MiB)$"

run_tactus "$tmp/unreadable" grasp "$tmp/does_not_exist.json"
check "unreadable file exits 2" test "$(rc "$tmp/unreadable")" = 2
check "unreadable file message" has "$tmp/unreadable.err" \
  "^tactus grasp: $tmp/does_not_exist.json: cannot open the grasp file: No such file or directory$"
mkfifo "$tmp/fifo.json"
run_tactus "$tmp/fifo" grasp "$tmp/fifo.json"
check "a FIFO without a writer exits 2 at once" test "$(rc "$tmp/fifo")" = 2
check "a FIFO message" has "$tmp/fifo.err" \
  "^tactus grasp: $tmp/fifo.json: cannot open the grasp file: it is a FIFO, not a regular file$"
finish
