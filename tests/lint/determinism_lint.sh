#!/usr/bin/env bash
# Determinism rule: nothing in components/ or models/ reads the wall clock or a global random
# source, or uses <random>'s engines and distributions (they differ between standard
# libraries). Pacing lives in tools/tactus/pacer.cpp; real devices' clocks in hw/.
# Usage: determinism_lint.sh SOURCE_DIR
set -u
src="$1"
pattern='std::chrono|system_clock|steady_clock|high_resolution_clock|gettimeofday|clock_gettime|std::time\(|[^_a-zA-Z]time\((NULL|nullptr|0)\)|(^|[^_a-zA-Z.])s?rand\(|random_device|std::mt19937|default_random_engine|_distribution<|#include <random>|#include <ctime>'
hits=$(grep -rnE "$pattern" "$src/components" "$src/models" --include='*.h' --include='*.cpp' || true)
if [ -n "$hits" ]; then
  echo "determinism rule broken (wall clock or global randomness in components/ or models/):"
  echo "$hits"
  echo "0 passed, 1 failed"
  exit 1
fi
files=$(find "$src/components" "$src/models" -name '*.cpp' -o -name '*.h' | wc -l)
echo "checked $files files: no clock or global randomness"
echo "1 passed, 0 failed"
