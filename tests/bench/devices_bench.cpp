// Device costs: the lock-free hand-off of a sample, the two record parsers, and one polled
// glove activation end to end against the emulator over a real pty.
//
// BM_LatestHandOff           publish() + take() of an 18-value glove record, one thread
//                            (the cost each side pays; no contention is measured)
// BM_CyberGloveParse         1000 18-sensor records with status byte (21 bytes each)
// BM_FastrakParse            1000 binary records of list 2,4,11,1 (45 bytes each)
// BM_HandStep/0, /1          one 1 kHz step of the simulated glove and tracker, without and
//                            with hand.kinematics
// BM_GlovePollOverPty        one activation of glove.hw.cyberglove in poll mode with `wait`:
//                            the kernel's instant, the 'G' to the emulator thread over the pty,
//                            its reply, the reader thread, the hand-off
// Counters: time_per_op (per hand-off / per activation) and bytes_per_second.
#include <benchmark/benchmark.h>

#include "components/devices/cyberglove_protocol.h"
#include "components/devices/fastrak_protocol.h"
#include "components/kernel/elaborate.h"
#include "components/kernel/executor.h"
#include "components/kernel/schedule.h"
#include "hw/cyberglove_link.h"
#include "tools/app/registry.h"

namespace tactus {
namespace {

namespace cg = devices::cyberglove;
namespace ft = devices::fastrak;

void BM_LatestHandOff(benchmark::State& state) {
  hw::Latest<hw::GloveRecord> latest;
  hw::GloveRecord in, out;
  in.record.values.assign(18, 100);
  in.record.status = 0x81;
  for (auto _ : state) {
    latest.publish(in);
    benchmark::DoNotOptimize(latest.take(out));
  }
  state.counters["time_per_op"] = benchmark::Counter(
      double(state.iterations()), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_LatestHandOff);

void BM_CyberGloveParse(benchmark::State& state) {
  std::vector<uint8_t> stream;
  cg::Record r;
  r.header = 'S';
  r.status = 0x81;
  for (int k = 0; k < 1000; ++k) {
    r.values.assign(18, static_cast<uint8_t>(1 + k % 250));
    cg::encode_record(r, stream);
  }
  std::vector<cg::Frame> frames;
  for (auto _ : state) {
    cg::Parser p({18, true, false});
    frames.clear();
    p.feed(stream, frames);
    benchmark::DoNotOptimize(frames.data());
  }
  state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(stream.size()));
}
BENCHMARK(BM_CyberGloveParse);

void BM_FastrakParse(benchmark::State& state) {
  ft::Format f;
  f.binary = true;
  f.centimetres = true;
  f.items = {ft::kPosition, ft::kEuler, ft::kQuaternion, ft::kCrLf};
  std::vector<uint8_t> stream;
  for (int k = 0; k < 1000; ++k) {
    devices::Pose p;
    p.p_m = {0.3 + 1e-4 * k, -0.1, 0.2};
    ft::encode_record(f, ft::from_pose(p, ' ', f), stream);
  }
  std::vector<ft::Record> records;
  for (auto _ : state) {
    ft::Parser p;
    p.set_format(1, f);
    records.clear();
    p.feed(stream, records);
    benchmark::DoNotOptimize(records.data());
  }
  state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(stream.size()));
}
BENCHMARK(BM_FastrakParse);

void BM_GlovePollOverPty(benchmark::State& state) {
  const Registry reg = app::make_registry();
  System sys = elaborate(parse_schedule(R"(
run: {duration: 100000 s}
instances:
  - {name: glove, impl: glove.hw.cyberglove, rate: 100 Hz, params: {port: emulator}}
)",
                                        "bench.yaml"),
                         reg);
  Executor ex(sys, {});
  ex.initialize();
  Time t{};
  for (auto _ : state) {
    t = t + Duration::millis(10);
    ex.run_until(t);
  }
  state.counters["time_per_op"] = benchmark::Counter(
      double(state.iterations()), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_GlovePollOverPty)->UseRealTime();

// The hand's cost per step: the simulated glove (22 sensors) and tracker at 1 kHz, alone (0),
// with hand.kinematics (1) and with the hand's proxies moved in a physics world (2: the scene of
// schedules/hand.yaml, a block on the ground, at a 1 ms step). 1 - 0 is the hand kinematics plus
// the 16 proxies' poses and velocities (the issue's goal: <= 20 us per step); 2 - 1 adds the
// contact solver's step with the proxies as kinematic bodies.
void BM_HandStep(benchmark::State& state) {
  const int64_t level = state.range(0);
  const Registry reg = app::make_registry();
  std::string yaml = R"(
run: {duration: 100000 s}
instances:
  - {name: glove, impl: glove.sim, rate: 1 kHz, params: {sensors: 22}}
  - {name: tracker, impl: tracker.sim, rate: 1 kHz}
)";
  if (level >= 1)
    yaml += R"(  - {name: hand, impl: hand.kinematics, rate: 1 kHz, params: {sensors: 22}}
)";
  if (level >= 2)
    yaml += R"(  - {name: world, impl: physics.ode,
     params: {scene: ../../schedules/scenes/hand_touch.yaml, step: 1 ms}}
)";
  if (level >= 1)
    yaml +=
        R"(connections: [glove.angles_rad -> hand.angles_rad, glove.sample_time_ns -> hand.glove_time_ns,
              tracker.station1 -> hand.tracker)";
  if (level >= 2) yaml += ", hand.proxies -> world.hand_proxies";
  if (level >= 1) yaml += "]\n";
  System sys = elaborate(parse_schedule(yaml, std::string(TACTUS_BENCH_DIR) + "/bench.yaml"), reg);
  Executor ex(sys, {});
  ex.initialize();
  Time t{};
  for (auto _ : state) {
    t = t + Duration::millis(1);
    ex.run_until(t);
  }
  state.counters["time_per_step"] = benchmark::Counter(
      double(state.iterations()), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_HandStep)->Arg(0)->Arg(1)->Arg(2);

}  // namespace
}  // namespace tactus
