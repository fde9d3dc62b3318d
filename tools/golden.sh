#!/usr/bin/env bash
# Golden run digests: the simulated run of every schedule in schedules/ and schedules/paper/
# must give the digest recorded for this build profile in schedules/golden/PROFILE.txt.
#
#   golden.sh TACTUS_BINARY SOURCE_DIR PROFILE                   check (exit 1 on a difference)
#   golden.sh TACTUS_BINARY SOURCE_DIR PROFILE --update REASON   record the digests and why
#
# A changed digest fails the check until someone records it with a reason; the reason and the
# schedules it changed are appended to the file's history, so every change is explained.
# `./tactus golden [--sanitize] [--update REASON]` calls this with the right binary and profile.
set -u
bin="$1"
src="$2"
profile="$3"
shift 3
update=""
if [ "${1:-}" = "--update" ]; then
  update="${2:-}"
  if [ -z "$update" ]; then
    echo "golden: --update needs a reason, e.g. --update 'contact solver: mu now per pair'" >&2
    exit 2
  fi
fi
file="$src/schedules/golden/$profile.txt"
cd "$src" || exit 2

digest_of() {
  "$bin" run "$1" --quiet 2>/dev/null | sed -n 's/^digest \([0-9a-f]\{16\}\)$/\1/p'
}
golden_of() {
  [ -f "$file" ] && awk -v s="$1" '$1 == s { print $2 }' "$file"
}

schedules=$(ls schedules/*.yaml schedules/paper/*.yaml 2>/dev/null | sort)
failed=0
changed=()
lines=()
for s in $schedules; do
  now=$(digest_of "$s")
  if [ -z "$now" ]; then
    echo "FAIL: $s did not run (tactus run $s)"
    failed=1
    continue
  fi
  was=$(golden_of "$s")
  lines+=("$s $now")
  if [ "$now" != "$was" ]; then
    changed+=("$s")
    [ -z "$update" ] && echo "FAIL: $s: digest $now, golden ${was:-(none)}"
  elif [ -z "$update" ]; then
    echo "ok: $s $now"
  fi
done

if [ -n "$update" ]; then
  [ "$failed" = 0 ] || exit 1
  history=""
  [ -f "$file" ] && history=$(sed -n '/^# history$/,$p' "$file" | tail -n +2)
  {
    echo "# Golden run digests for build profile $profile: the simulated run of every schedule."
    echo "# Checked by ./tactus test (ctest golden_digests). After an intended change:"
    echo "#   ./tactus golden --update 'what changed and why'"
    printf '%s\n' "${lines[@]}"
    echo "# history"
    [ -n "$history" ] && echo "$history"
    if [ ${#changed[@]} -gt 0 ]; then
      echo "# $(date -u +%F) ${changed[*]}: $update"
    fi
  } >"$file.new" && mv "$file.new" "$file"
  echo "golden: ${#changed[@]} digests changed, recorded in $file"
  exit 0
fi

if [ ${#changed[@]} -gt 0 ] || [ "$failed" != 0 ]; then
  if [ ! -f "$file" ]; then
    echo "no golden digests for build profile $profile: record them with ./tactus golden --update 'first digests'"
  else
    echo "${#changed[@]} digests differ from $file. If the change is intended, record it with a reason:"
    echo "  ./tactus golden --update 'what changed and why'   (then commit the file)"
  fi
  exit 1
fi
echo "golden: all ${#lines[@]} digests match $file"
