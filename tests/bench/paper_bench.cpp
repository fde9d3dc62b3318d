// The real-time factor of each paper experiment (schedules/paper/), headless, simulated devices:
// one iteration is the whole run (elaboration and initialisation outside the timed part).
//
// The simulated hand's cost (docs/performance.md, "Simulated hand cost"): the paper's throw with
// hand_mode simulated, the virtual user's throw with the simulated hand (users/throw_sim.yaml)
// and the finger pressed into a block (hand_sim.yaml).
//
// Some of them again with the stack rule switched (`world.stack_substeps`): the rule's cost.
//
// Counters: rtf = simulated seconds / wall seconds of the run (issue 8's goal: at least 20 for
// throw.yaml on the two-core machine); the time column is the wall time of one run.
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "components/kernel/executor.h"
#include "components/kernel/overrides.h"
#include "tools/app/registry.h"

namespace tactus {
namespace {

const Registry& paper_registry() {
  static const Registry reg = app::make_registry();  // with viz: the schedules' cameras
  return reg;
}

// `file` under schedules/, with `sets` as --set overrides.
void BM_Schedule(benchmark::State& state, const std::string& file,
                 const std::vector<std::string>& sets) {
  const std::string path = std::string(TACTUS_BENCH_DIR) + "/../../schedules/" + file;
  std::vector<Override> overrides;
  for (const std::string& s : sets) overrides.push_back(parse_override(s));
  double sim_s = 0, wall_s = 0;
  for (auto _ : state) {
    state.PauseTiming();
    System sys = elaborate(load_schedule(path, overrides), paper_registry());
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

void BM_PaperSchedule(benchmark::State& state, const std::string& name) {
  BM_Schedule(state, "paper/" + name, {});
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

// The paper schedules without the stack rule (stack_substeps 1: stacks stepped like the rest,
// as before issue 19's third pass; the files take the default 4): the rule's cost is the
// difference.
BENCHMARK_CAPTURE(BM_Schedule, throw_no_stack_rule, std::string("paper/throw.yaml"),
                  std::vector<std::string>{"world.stack_substeps=1"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Schedule, tray_no_stack_rule, std::string("paper/tray.yaml"),
                  std::vector<std::string>{"world.stack_substeps=1"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Schedule, lift_no_stack_rule, std::string("paper/lift.yaml"),
                  std::vector<std::string>{"world.stack_substeps=1"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK_CAPTURE(BM_Schedule, throw_sim_hand, std::string("paper/throw.yaml"),
                  std::vector<std::string>{"world.hand_mode=simulated"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Schedule, throw_sim_hand_no_stack_rule, std::string("paper/throw.yaml"),
                  std::vector<std::string>{"world.hand_mode=simulated", "world.stack_substeps=1"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Schedule, users_throw_sim, std::string("users/throw_sim.yaml"),
                  std::vector<std::string>{})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Schedule, hand_sim, std::string("hand_sim.yaml"), std::vector<std::string>{})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace tactus
