// schedules/grasp.yaml end to end: each object is grasped and released once, a released object
// leaves with the hand's velocity at its centre of mass, and the run resumes bit for bit from a
// checkpoint taken while the cube is held.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "tests/support/device_support.h"
#include "components/devices/types.h"
#include "components/physics/types.h"

namespace tactus::test {
namespace {

std::string schedule_text() {
  return file_text(source_path("schedules/grasp.yaml"));
}

const TracedRun& grasp_run() {
  static const TracedRun r = run_traced("schedules/grasp.yaml", "grasp.trace");
  return r;
}

TEST(GraspSchedule, EveryExpectationHolds) {
  for (const ExpectResult& e : grasp_run().result.expects)
    EXPECT_TRUE(e.passed) << e.name << ": " << e.detail;
}

TEST(GraspSchedule, EachObjectIsGraspedAndReleasedOnce) {
  std::map<std::string, int> counts;
  std::vector<double> grasped, released;
  for (const Event& e : grasp_run().result.events) {
    if (e.source != "grasp") continue;
    ++counts[e.type];
    if (e.type == "grasp") {
      grasped.push_back(event_field(e, "object"));
      EXPECT_GT(event_field(e, "epsilon"), 0.01) << "a grasp needs a margin";
    }
    if (e.type == "release") {
      released.push_back(event_field(e, "object"));
      // As the hand opens in the throw its fingers leave the object before the flexion has
      // fallen open_release_rad: the closure is lost first.
      EXPECT_EQ(event_field(e, "opened"), 0.0);
    }
  }
  EXPECT_EQ(counts["grasp"], 2);
  EXPECT_EQ(counts["release"], 2);
  EXPECT_EQ(grasped, (std::vector<double>{0, 1}));  // cube, then ball (scene order)
  EXPECT_EQ(released, grasped);
}

// At the release instant t_r the coupling applies, for one 5 ms step, the wrench that leaves
// the object with the hand's velocity at its centre of mass, v_h = v_wrist + w x (p_com -
// p_wrist), and angular velocity w. The object's state at t_r + 5 ms must carry them: exactly
// for v up to the contacts' impulses (none: the hand's bodies stay unpushed until it lets go)
// and to O(h |w|^2) for w (ODE's gyroscopic term). Tolerances: 1 % of |v_h| for v, 2 % of |w|
// plus 0.01 rad/s for w.
TEST(GraspSchedule, AReleasedObjectLeavesWithTheHandsVelocityAtItsCentreOfMass) {
  const TracedRun& r = grasp_run();
  int checked = 0;
  for (const Event& e : r.result.events) {
    if (e.source != "grasp" || e.type != "release") continue;
    const std::string object = event_field(e, "object") == 0 ? "world.cube" : "world.ball";
    const Release x = release_at(r.trace, object, e.t);
    const std::array<double, 3>& expected = x.v_hand_m_s;
    const double speed = std::sqrt(expected[0] * expected[0] + expected[1] * expected[1] +
                                   expected[2] * expected[2]);
    const auto& wh = x.w_hand_rad_s;
    const double spin = std::sqrt(wh[0] * wh[0] + wh[1] * wh[1] + wh[2] * wh[2]);
    EXPECT_GT(speed, 0.3) << object << ": a throw";
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(x.after.v_m_s[k], expected[k], 0.01 * speed) << object << " v[" << k << "]";
      EXPECT_NEAR(x.after.w_rad_s[k], wh[k], 0.02 * spin + 0.01) << object << " w[" << k << "]";
    }
    ++checked;
  }
  EXPECT_EQ(checked, 2);
}

// A checkpoint at 2 s (the cube held and lifted) resumed to the end gives the whole run's
// digest: the classifier, the couplings and the hand save all they need.
TEST(GraspSchedule, ResumesBitForBitWhileHolding) {
  const std::string text = schedule_text(), file = source_path("schedules/grasp.yaml");
  const RunResult resumed =
      resumed_run([&] { return make_system(text, file); }, Time{2'000'000'000});
  EXPECT_EQ(resumed.digest, grasp_run().result.digest);
}

}  // namespace
}  // namespace tactus::test
