#!/usr/bin/env bash
# Builds the fuzz targets (tests/fuzz/CMakeLists.txt) with clang and runs each for a few seconds
# from its seed corpus; an input slower than 10 s counts as a hang. The targets' own output
# (tactus grasp prints its result) is silenced; libFuzzer's and the sanitizers' reports are
# kept. Usage: run_fuzz.sh SOURCE_DIR BUILD_DIR SECONDS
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
for target in cyberglove fastrak schedule scene grasp; do
  mkdir -p "$work/$target"
  # New inputs go to the scratch corpus; the seeds in the source tree are only read. The
  # loaders run in the scratch directory, so a path an input names resolves there.
  (cd "$work" && "$build/${target}_fuzz" -max_total_time="$seconds" -timeout=10 \
    -close_fd_mask=3 -print_final_stats=1 -artifact_prefix="$work/$target-" "$work/$target" \
    "$src/tests/fuzz/corpus/$target" </dev/null 2>"$work/$target.log") ||
    { tail -40 "$work/$target.log" >&2; exit 1; }
  echo "$target: $(grep -o 'stat::number_of_executed_units: *[0-9]*' "$work/$target.log")"
done
