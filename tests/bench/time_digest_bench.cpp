// (c) Rate::activation(k), and the cost of the hash the digests are chained with
// (BM_Xxh3Seeded, at the sizes Executor::record() hashes). The whole digest step is part of
// every BM_Scheduler_* number.
#include <benchmark/benchmark.h>

#include <cstring>
#include <vector>

#include <xxhash.h>

#include "components/kernel/bytes.h"
#include "components/kernel/time.h"

namespace tactus {
namespace {

using C = benchmark::Counter;

void per_op(benchmark::State& state, double ops_per_iter, const char* name = "time_per_op") {
  const double ops = static_cast<double>(state.iterations()) * ops_per_iter;
  state.SetItemsProcessed(static_cast<int64_t>(ops));
  state.counters[name] = C(ops, C::kIsRate | C::kInvert);
}

// Args: rate numerator, denominator, offset in ns, first k.
void BM_RateActivation(benchmark::State& state) {
  const Rate r(state.range(0), state.range(1), Duration{state.range(2)});
  int64_t k = state.range(3);
  for (auto _ : state) {
    benchmark::DoNotOptimize(k);
    Time t = r.activation(k++);
    benchmark::DoNotOptimize(t);
  }
  per_op(state, 1);
}
BENCHMARK(BM_RateActivation)
    ->ArgNames({"num", "den", "offset_ns", "k0"})
    ->Args({1000, 1, 0, 0})                // 1000 Hz
    ->Args({90, 1, 0, 0})                  // 90 Hz: a period that is not whole nanoseconds
    ->Args({1000, 3, 2'000'000, 0})        // 1000/3 Hz + 2 ms
    ->Args({1000, 1, 0, 10'000'000'000});  // past fast_k_: the __int128 path

// The hash itself: one chained, seeded XXH3_64bits_withSeed call on `len` bytes, as
// record() makes once per due instance (16 bytes for one f64 output: time and value) and once
// per instant (the whole record: 8 bytes, then 20 per single-f64 instance).
void BM_Xxh3Seeded(benchmark::State& state) {
  std::vector<uint8_t> b(static_cast<size_t>(state.range(0)), 0x5a);
  uint64_t h = 1;
  for (auto _ : state) {
    h = XXH3_64bits_withSeed(b.data(), b.size(), h);
    benchmark::DoNotOptimize(h);
  }
  per_op(state, 1, "time_per_hash");
}
BENCHMARK(BM_Xxh3Seeded)->ArgName("len")->Arg(16)->Arg(128)->Arg(240)->Arg(241)->Arg(1024);

}  // namespace
}  // namespace tactus
