// The simulated hand through physics.ode (`hand_mode: simulated`): schedules/hand_sim.yaml
// passes its expectations and resumes from a checkpoint to the same run and state digests;
// elaboration refuses unstable drive gains with the fix. Replay bit for bit: the schedule's
// device variants (tests/CMakeLists.txt, variants_hand_sim: the adapters' journals replayed
// must give the adapter run's digest).
#include <gtest/gtest.h>

#include <fstream>

#include "components/kernel/schedule.h"
#include "tests/support/run_helpers.h"

namespace tactus::test {
namespace {

Schedule hand_sim() {
  return load_schedule(source_path("schedules/hand_sim.yaml"));
}

RunResult run(Schedule s) {
  System sys = elaborate(std::move(s), test_registry());
  return run_system(sys);
}

TEST(SimHandRun, TheDemoScheduleMeetsItsExpectations) {
  const RunResult r = run(hand_sim());
  ASSERT_FALSE(r.expects.empty());
  for (const auto& e : r.expects) EXPECT_TRUE(e.passed) << e.name << ": " << e.detail;
}

TEST(SimHandRun, ACheckpointResumesToTheSameDigests) {
  const RunResult full = run(hand_sim());
  const RunResult resumed = resumed_run([] { return elaborate(hand_sim(), test_registry()); },
                                        Time{950'000'000});  // pressing
  EXPECT_EQ(resumed.digest, full.digest);
  EXPECT_EQ(resumed.state_digest, full.state_digest);
}

TEST(SimHandRun, ElaborationRefusesUnstableGainsSayingTheFix) {
  const std::string scene = temp_path("scene.yaml");
  std::ofstream(scene) << "hands:\n  - {name: hand}\n";
  const std::string line = "  - {name: world, impl: physics.ode, params: {scene: " + scene +
                           ", hand_mode: simulated, hand_frequency_Hz: 300}}";
  // The column is the value's, after the scene's path (which depends on TMPDIR).
  const std::string column = std::to_string(line.find("300}}") + 1);
  EXPECT_EQ(spec_error("run: {duration: 1 s}\ninstances:\n" + line + "\n"),
            "test.yaml:3:" + column +
                ": instance 'world', parameter 'hand_frequency_Hz': hand_frequency_Hz "
                "300 is unstable at the inner step h = 5 ms (step / substeps): 2 pi f h = "
                "9.42477796076938 must stay below 2 zeta + 2 sqrt(zeta^2 + 1) = 8.47213595499958 "
                "(hand_damping_ratio 2); lower hand_frequency_Hz below 269.6764631569517, or set "
                "substeps to 2 or more");
}

}  // namespace
}  // namespace tactus::test
