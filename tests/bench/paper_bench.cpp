// The real-time factor of each paper experiment (schedules/paper/), headless, simulated devices:
// one iteration is the whole run (elaboration and initialisation outside the timed part).
//
// Counters: rtf = simulated seconds / wall seconds of the run (issue 8's goal: at least 20 for
// throw.yaml on the two-core machine); the time column is the wall time of one run.
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <string>

#include "components/kernel/executor.h"
#include "tools/app/registry.h"

namespace tactus {
namespace {

const Registry& paper_registry() {
  static const Registry reg = app::make_registry();  // with viz: the schedules' cameras
  return reg;
}

void BM_PaperSchedule(benchmark::State& state, const std::string& name) {
  const std::string file = std::string(TACTUS_BENCH_DIR) + "/../../schedules/paper/" + name;
  double sim_s = 0, wall_s = 0;
  for (auto _ : state) {
    state.PauseTiming();
    System sys = elaborate(load_schedule(file), paper_registry());
    Executor ex(sys, {});
    ex.initialize();
    const Time end{sys.schedule.duration.ns};
    state.ResumeTiming();
    const auto t0 = std::chrono::steady_clock::now();
    ex.run_until(end);
    wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    sim_s += end.to_seconds();
    benchmark::DoNotOptimize(ex.digest());
  }
  state.counters["rtf"] = wall_s > 0 ? sim_s / wall_s : 0;
}

BENCHMARK_CAPTURE(BM_PaperSchedule, throw, std::string("throw.yaml"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_PaperSchedule, bunny, std::string("bunny.yaml"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_PaperSchedule, tray, std::string("tray.yaml"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_PaperSchedule, tray_sharp, std::string("tray_sharp.yaml"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_PaperSchedule, lift, std::string("lift.yaml"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace tactus
