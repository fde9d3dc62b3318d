// Scheduler cost per component activation: ten components at three rates, built from YAML text
// with the real signal components, run by the Executor with the digest always on.
//
// Each benchmark iteration advances the same executor by `kChunk` of simulated time, so
// elaboration, construction and initialisation are outside the timed loop. Activations are
// counted exactly from Executor::activations(i) before and after the loop.
//
// Counters (read "time_per_activation 85n" as 85 ns of CPU time per activation):
//   act_per_iter         activations per iteration (exact; 6100 per simulated second here)
//   time_per_activation  CPU time / activations
//   time_per_instant     CPU time / instants
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "components/kernel/executor.h"
#include "tools/app/registry.h"

namespace tactus {
namespace {

// y = u: a component whose own work is one read and one write, so a system of these shows
// what the kernel itself costs per activation.
class Pass final : public Component {
 public:
  explicit Pass(Config& cfg)
      : Component(cfg), u_(this, {"u", "V", "", "input"}, 0.0), y_(this, {"y", "V", "", "u"}) {}
  void evaluate(Context&) override { y_.set(u_.get()); }

 private:
  Input<double> u_;
  Output<double> y_;
};

const Registry& bench_registry() {
  static const Registry reg = [] {
    Registry r = app::make_registry();
    r.add<Pass>("bench.pass", "tests/bench/scheduler_bench.cpp", "y = u (benchmark only)");
    return r;
  }();
  return reg;
}

// Ten real components at 1000 Hz (4), 500 Hz (3) and 200 Hz (3); every component but the
// source reads at least one connected input, with a delayed feedback edge and connections
// across rates. 1000 instants and 6100 activations per simulated second.
//
//   src ─► mix ─► lp1 ─► fb ─┐ (delayed, back into mix.b)            1000 Hz
//                  ├──► g2 ─► lp2 ─► sum2 ◄── src                    500 Hz
//                  └────────────────► sum3 ◄── integ ◄── g3 ◄── sum2 200 Hz
constexpr const char* kRealYaml = R"(tactus: 1
run:
  duration: 10 s
  seed: 1
instances:
  - {name: src,   impl: signal.sine,       rate: 1000 Hz, params: {amplitude: 1, frequency_Hz: 3}}
  - {name: mix,   impl: math.sum,          rate: 1000 Hz, params: {gains: [1, -0.5, 0]}}
  - {name: lp1,   impl: filter.lowpass,    rate: 1000 Hz, params: {cutoff_Hz: 20}}
  - {name: fb,    impl: math.gain,         rate: 1000 Hz, params: {k: 0.3}}
  - {name: g2,    impl: math.gain,         rate: 500 Hz,  params: {k: 2}}
  - {name: lp2,   impl: filter.lowpass,    rate: 500 Hz,  params: {cutoff_Hz: 5}}
  - {name: sum2,  impl: math.sum,          rate: 500 Hz,  params: {gains: [1, 1, 0]}}
  - {name: g3,    impl: math.gain,         rate: 200 Hz,  params: {k: 0.5}}
  - {name: integ, impl: filter.integrator, rate: 200 Hz,  params: {unit_out: V}}
  - {name: sum3,  impl: math.sum,          rate: 200 Hz,  params: {gains: [1, 1, 1]}}
connections:
  - src.y -> mix.a
  - mix.y -> lp1.u
  - lp1.y -> fb.u
  - {from: fb.y, to: mix.b, delayed: true}
  - lp1.y -> g2.u
  - g2.y -> lp2.u
  - lp2.y -> sum2.a
  - src.y -> sum2.b
  - sum2.y -> g3.u
  - g3.y -> integ.u
  - integ.y -> sum3.a
  - lp1.y -> sum3.b
  - g3.y -> sum3.c
)";

// The same shape and rates with bench.pass everywhere: the kernel's share.
constexpr const char* kPassYaml = R"(tactus: 1
run:
  duration: 10 s
  seed: 1
instances:
  - {name: p0, impl: bench.pass, rate: 1000 Hz}
  - {name: p1, impl: bench.pass, rate: 1000 Hz}
  - {name: p2, impl: bench.pass, rate: 1000 Hz}
  - {name: p3, impl: bench.pass, rate: 1000 Hz}
  - {name: p4, impl: bench.pass, rate: 500 Hz}
  - {name: p5, impl: bench.pass, rate: 500 Hz}
  - {name: p6, impl: bench.pass, rate: 500 Hz}
  - {name: p7, impl: bench.pass, rate: 200 Hz}
  - {name: p8, impl: bench.pass, rate: 200 Hz}
  - {name: p9, impl: bench.pass, rate: 200 Hz}
connections:
  - p0.y -> p1.u
  - p1.y -> p2.u
  - p2.y -> p3.u
  - {from: p3.y, to: p0.u, delayed: true}
  - p2.y -> p4.u
  - p4.y -> p5.u
  - p5.y -> p6.u
  - p6.y -> p7.u
  - p7.y -> p8.u
  - p8.y -> p9.u
)";

constexpr Duration kChunk = Duration::millis(100);  // 610 activations, 100 instants

int64_t total_activations(const Executor& ex, const System& sys) {
  int64_t n = 0;
  for (size_t i = 0; i < sys.instances.size(); ++i) n += ex.activations(static_cast<int>(i));
  return n;
}

void run_chunks(benchmark::State& state, const char* yaml, const std::string& trace_file) {
  System sys = elaborate(parse_schedule(yaml, "bench.yaml"), bench_registry());
  ExecOptions opts;
  opts.trace_file = trace_file;
  opts.profile = "bench";
  Executor ex(sys, opts);
  ex.initialize();
  const int64_t a0 = total_activations(ex, sys);
  const uint64_t i0 = ex.instants();
  for (auto _ : state) ex.run_until(ex.reached() + kChunk);
  const auto acts = static_cast<double>(total_activations(ex, sys) - a0);
  const auto instants = static_cast<double>(ex.instants() - i0);
  ex.close_files();
  using C = benchmark::Counter;
  state.SetItemsProcessed(static_cast<int64_t>(acts));
  state.counters["act_per_iter"] = C(acts, C::kAvgIterations);
  state.counters["time_per_activation"] = C(acts, C::kIsRate | C::kInvert);
  state.counters["time_per_instant"] = C(instants, C::kIsRate | C::kInvert);
  benchmark::DoNotOptimize(ex.digest());
}

std::string temp_trace(const char* name) {
  return (std::filesystem::temp_directory_path() / name).string();
}

// (a) Real components, no trace file (the digest is always computed).
void BM_Scheduler_Real(benchmark::State& state) {
  run_chunks(state, kRealYaml, "");
}
BENCHMARK(BM_Scheduler_Real);

// (a) The kernel's share: same shape, trivial components.
void BM_Scheduler_Pass(benchmark::State& state) {
  run_chunks(state, kPassYaml, "");
}
BENCHMARK(BM_Scheduler_Pass);

// (a) Real components with every output traced, written to /dev/null: encoding, record
// assembly and stdio, without the file system.
void BM_Scheduler_Real_TraceDevNull(benchmark::State& state) {
  run_chunks(state, kRealYaml, "/dev/null");
}
BENCHMARK(BM_Scheduler_Real_TraceDevNull);

// (a) Real components with every output traced to a real temporary file. A fixed iteration
// count bounds the file (2000 x 100 ms = 200 simulated seconds, about 22 MB); it is removed.
void BM_Scheduler_Real_TraceFile(benchmark::State& state) {
  const std::string path = temp_trace("tactus-bench-trace.tts");
  run_chunks(state, kRealYaml, path);
  std::error_code ec;
  std::filesystem::remove(path, ec);
}
BENCHMARK(BM_Scheduler_Real_TraceFile)->Iterations(2000);

}  // namespace
}  // namespace tactus
