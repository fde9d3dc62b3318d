// The pinch placement for the thumb–index roll (models/users/pinch.h): the pads' axis at the
// closure lies along a horizontal face normal of the box, their midpoint on its centre, and
// they come down clear of its top; and with the simulated hand holding by friction alone
// (schedules/users/roll_cube_sim.yaml) that pinch lifts the 10 g cube and holds it still.
#include "models/users/pinch.h"

#include <cmath>
#include <numbers>
#include <string>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include "components/kernel/schedule.h"
#include "components/physics/scene.h"
#include "tests/support/run_helpers.h"

namespace tactus::users {
namespace {

const hand::HandDimensions kHand{0.19, 0.085, devices::Hand::kRight};

ObjectShape cube() {
  physics::Body b;
  b.shape.kind = physics::Shape::kBox;
  b.shape.size_m = {0.05, 0.05, 0.05};
  return ObjectShape(b);
}

// The pads in W for the hand at g with both digits at s.
std::pair<Eigen::Vector3d, Eigen::Vector3d> pads_W(const PinchPads& pads, const GraspTarget& g,
                                                   double s) {
  const Eigen::Quaterniond R = to_eigen(g.X_WH.q);
  const Eigen::Vector3d c = R * pads.centre_H(s) + to_eigen(g.X_WH.p_m);
  const Eigen::Vector3d half = 0.5 * (pads.gap_m(s)) * (R * pads.axis_H(s));
  return {c - half, c + half};  // the thumb's and the index's pad surfaces
}

TEST(PinchTarget, OpposesThePadsAcrossTwoSideFacesAtTheirCentres) {
  const PinchPads pads(kHand);
  const GripGeometry grip(kHand, *find_grasp_type("pinch"));
  for (const double yaw_deg : {0.0, 30.0, -70.0}) {
    const Quat q = to_quat(Eigen::Quaterniond(
        Eigen::AngleAxisd(yaw_deg * std::numbers::pi / 180, Eigen::Vector3d::UnitZ())));
    const Pose X_WO{{0.45, 0, 0.425}, q};
    const GraspTarget g = pinch_target(pads, grip, cube(), X_WO, Approach::kAbove,
                                       {0.25, 0.02, -0.12}, false, {0, 0, 0}, 0.01);
    SCOPED_TRACE("yaw " + std::to_string(yaw_deg));
    EXPECT_NEAR(g.width_m, 0.05, 1e-9);
    const double s_star = pads.s_for_gap(g.width_m);
    EXPECT_NEAR(pads.gap_m(s_star), 0.05, 1e-6);
    const auto [thumb, index] = pads_W(pads, g, s_star);
    const Eigen::Vector3d o = (index - thumb).normalized();
    EXPECT_NEAR(o.z(), 0, 1e-9) << "the closing axis is horizontal";
    // Along one of the cube's side-face normals: the pads on the two faces' centres.
    const Eigen::Matrix3d R = to_eigen(q).toRotationMatrix();
    EXPECT_NEAR(std::max(std::abs(o.dot(R.col(0))), std::abs(o.dot(R.col(1)))), 1, 1e-9);
    EXPECT_NEAR((0.5 * (thumb + index) - to_eigen(X_WO.p_m)).norm(), 0, 1e-9);
    // The preshape: each pad a margin outside its face, so both come down past the top.
    EXPECT_LT(g.s_pre, s_star);
    EXPECT_LE(g.s_mga, g.s_pre);
    EXPECT_NEAR(pads.gap_m(g.s_pre), 0.07, 1e-6);
  }
}

TEST(PinchTarget, LeavesOutTheVerticalAxis) {
  // A cube on its side (turned 90° about x): its face axes are x, z and y; the pads go along x
  // or y, never z.
  const Quat q = to_quat(
      Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitX())));
  const Eigen::Vector3d u = pinch_face_axis(q, Eigen::Vector3d(0.3, 0.1, 0.9).normalized());
  EXPECT_NEAR(u.z(), 0, 1e-9);
  EXPECT_NEAR(u.x(), 1, 1e-9);
}

// Users 10001-10006 (development seeds) of roll_cube_sim.yaml: the pinch lifts the cube 5 cm and
// holds it through the 0.5 s wait by friction alone (before this rule most dropped it during the
// lift: docs/users.md "Roll"). At least five of the six.
TEST(PinchTarget, TheSimulatedPinchLiftsAndHoldsTheCube) {
  int held = 0;
  for (uint64_t seed = 10001; seed <= 10006; ++seed) {
    Schedule s = load_schedule(test::source_path("schedules/users/roll_cube_sim.yaml"));
    s.seed = seed;
    System sys = elaborate(s, test::test_registry());
    const test::RunResult r = test::run_system(sys);
    bool lifted = false, waited = false;
    double released_s = 1e9, waited_s = 0;
    for (const Event& e : r.events) {
      auto outcome = [&] {
        for (const Field& f : e.values)
          if (f.name == "outcome") return f.value;
        return -1.0;
      };
      if (e.source == "user" && e.type == "lift") lifted = outcome() == 0;
      if (e.source == "user" && e.type == "wait" && !waited)
        waited = outcome() == 0, waited_s = e.t.to_seconds();
      if (e.source == "grasp" && e.type == "release")
        released_s = std::min(released_s, e.t.to_seconds());
    }
    if (lifted && waited && released_s > waited_s) ++held;
  }
  EXPECT_GE(held, 5);
}

}  // namespace
}  // namespace tactus::users
