// The physical-mode roll of a lying marker (schedules/users/roll_sim.yaml's scene and setup) by
// a deterministic user: tests/data/users/roll_scripted.yaml sets every spread of the default
// population to 0 and the devices' noise to 0, so this pins the roll's physics (the pinch
// placement across the axis, the pads moved by the roll, the simulated hand holding by friction
// alone), not a population draw: the mean user rolls it by 90° and holds it. docs/users.md
// "Roll".
#include <cmath>
#include <numbers>
#include <string>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include "components/kernel/schedule.h"
#include "tests/support/run_helpers.h"

namespace tactus::users {
namespace {

double field(const Event& e, const std::string& name) {
  for (const Field& f : e.values)
    if (f.name == name) return f.value;
  return NAN;
}

double measure(const test::RunResult& r, const std::string& name) {
  for (const MeasureResult& x : r.measures)
    if (x.name == name) return x.value;
  ADD_FAILURE() << "no measure '" << name << "'";
  return NAN;
}

Eigen::Quaterniond orientation(const test::RunResult& r, const std::string& when) {
  return Eigen::Quaterniond(measure(r, "q0_" + when), measure(r, "q1_" + when),
                            measure(r, "q2_" + when), measure(r, "q3_" + when));
}

bool passed(const test::RunResult& r, const std::string& name) {
  for (const ExpectResult& x : r.expects)
    if (x.name == name) return x.passed;
  ADD_FAILURE() << "no expectation '" << name << "'";
  return false;
}

TEST(RollRound, TheMeanUserRollsTheLyingMarkerAboutItsAxisAndKeepsItInTheHand) {
  Schedule s = load_schedule(test::source_path("tests/data/users/roll_scripted.yaml"));
  System sys = elaborate(s, test::test_registry());
  const test::RunResult r = test::run_system(sys);
  const double quarter = std::numbers::pi / 2;
  int rolls = 0;
  for (const Event& e : r.events) {
    if (e.source != "user") continue;
    // The roll (task 4) begins when the wait (task 3) ends: after the "before" window.
    if (e.type == "wait" && field(e, "task") == 3) {
      EXPECT_GT(e.t.to_seconds(), 3.35);
    }
    if (e.type == "roll") {
      ++rolls;
      EXPECT_EQ(field(e, "outcome"), 0) << "success: it reached the 90° asked";
      EXPECT_GE(field(e, "angle_rad"), quarter);
    }
  }
  EXPECT_EQ(rolls, 1);
  // Still turned at the end of the 1 s hold: the twist of q_end q_before⁻¹ about the marker's
  // axis before the roll, at least 90° (measured 94.3°), and its axis tilted by less than 15°.
  const Eigen::Quaterniond before = orientation(r, "before"), end = orientation(r, "end");
  const Eigen::Vector3d c = before * Eigen::Vector3d::UnitZ();
  const Eigen::Quaterniond d = end * before.conjugate();
  const double twist = 2 * std::atan2(std::abs(d.vec().dot(c)), std::abs(d.w()));
  EXPECT_GE(twist, quarter);
  EXPECT_GT((end * Eigen::Vector3d::UnitZ()).dot(c), std::cos(15 * std::numbers::pi / 180));
  EXPECT_TRUE(passed(r, "the user did every task"));
  EXPECT_TRUE(passed(r, "the classifier grasped the marker once"));
  EXPECT_TRUE(passed(r, "the classifier never let go"));
  EXPECT_TRUE(passed(r, "the marker is still up in the hand at the end"));
}

}  // namespace
}  // namespace tactus::users
