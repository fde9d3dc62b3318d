#!/usr/bin/env bash
# Builds the parser fuzz targets with clang and runs each for a few seconds from its seed
# corpus. Usage: run_fuzz.sh SOURCE_DIR BUILD_DIR SECONDS
set -euo pipefail
src=$1 build=$2 seconds=$3
if ! command -v clang++ >/dev/null; then
  echo "run_fuzz.sh: clang++ is missing; ./tactus installs it (tools/debian-packages.txt)" >&2
  exit 1
fi
cmake -G Ninja -S "$src/tests/fuzz" -B "$build" -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" >/dev/null
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for device in cyberglove fastrak; do
  mkdir -p "$work/$device"
  # New inputs go to the scratch corpus; the seeds in the source tree are only read.
  "$build/${device}_fuzz" -max_total_time="$seconds" -print_final_stats=1 \
    -artifact_prefix="$work/$device-" "$work/$device" "$src/tests/fuzz/corpus/$device" \
    2>"$work/$device.log" || { tail -40 "$work/$device.log" >&2; exit 1; }
  echo "$device: $(grep -o 'stat::number_of_executed_units: *[0-9]*' "$work/$device.log")"
done
