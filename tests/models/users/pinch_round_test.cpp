// The pinch placement for a round body (models/users/pinch.h, pinch_round_axis): a cylinder or a
// capsule lying on a table is pinched across its axis, the pads at the two horizontal points of
// its section, so the roll's axis a = o × t lies along the body's own axis (docs/users.md
// "Roll").
#include <cmath>
#include <numbers>
#include <string>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include "components/hand/hand_model.h"
#include "components/physics/scene.h"
#include "models/users/grip.h"
#include "models/users/pinch.h"
#include "models/users/roll.h"

namespace tactus::users {
namespace {

const hand::HandDimensions kHand{0.19, 0.085, devices::Hand::kRight};
constexpr double kRadius_m = 0.0125, kLength_m = 0.08;

ObjectShape round_body(physics::Shape::Kind kind) {
  physics::Body b;
  b.shape.kind = kind;
  b.shape.radius_m = kRadius_m;
  b.shape.length_m = kLength_m;
  return ObjectShape(b);
}

// A body lying with its axis (local z) horizontal at `yaw_deg` from the world's y, rolled
// about its own axis by `spin_deg` (a cylinder on a table may have rolled).
Quat lying(double yaw_deg, double spin_deg) {
  const double k = std::numbers::pi / 180;
  return to_quat(
      Eigen::Quaterniond(Eigen::AngleAxisd(yaw_deg * k, Eigen::Vector3d::UnitZ()) *
                         Eigen::AngleAxisd(-std::numbers::pi / 2, Eigen::Vector3d::UnitX()) *
                         Eigen::AngleAxisd(spin_deg * k, Eigen::Vector3d::UnitZ())));
}

TEST(PinchRound, PutsThePadsAcrossALyingCylindersAxisAtItsCentre) {
  const PinchPads pads(kHand);
  const GripGeometry grip(kHand, *find_grasp_type("pinch"));
  for (const physics::Shape::Kind kind : {physics::Shape::kCylinder, physics::Shape::kCapsule})
    for (const double yaw_deg : {0.0, 25.0, -40.0})
      for (const double spin_deg : {0.0, 70.0}) {
        const Pose X_WO{{0.45, 0, 0.4125}, lying(yaw_deg, spin_deg)};
        const GraspTarget g = pinch_target(pads, grip, round_body(kind), X_WO, Approach::kAbove,
                                           {0.25, 0.02, -0.12}, false, {0, 0, 0}, 0.01);
        SCOPED_TRACE("kind " + std::to_string(kind) + " yaw " + std::to_string(yaw_deg) + " spin " +
                     std::to_string(spin_deg));
        EXPECT_NEAR(g.width_m, 2 * kRadius_m, 1e-9);
        const double s_star = pads.s_for_gap(g.width_m);
        const Eigen::Quaterniond R = to_eigen(g.X_WH.q);
        const Eigen::Vector3d o = R * pads.axis_H(s_star);
        const Eigen::Vector3d c = to_eigen(X_WO.q) * Eigen::Vector3d::UnitZ();
        // The pads' axis horizontal and perpendicular to the body's axis within 0.1°.
        EXPECT_LT(std::abs(o.z()), std::sin(0.1 * std::numbers::pi / 180));
        EXPECT_LT(std::abs(o.dot(c)), std::sin(0.1 * std::numbers::pi / 180));
        // Their midpoint on the axis: the two horizontal points of the section.
        const Eigen::Vector3d mid = R * pads.centre_H(s_star) + to_eigen(g.X_WH.p_m);
        EXPECT_LT((mid - to_eigen(X_WO.p_m)).norm(), 1e-9);
      }
}

TEST(PinchRound, TheRollFromThatPinchTurnsAboutTheCylindersAxisAndAsksThetaDOfTravel) {
  // The posture at the closure (both digits at s*) and the hand placed for a cylinder lying
  // across the reach: the roll's axis a = o × t (roll.h) lies along the cylinder's axis within
  // 5° (measured 2.9°; 17.7° before the placement's turn about u, the tilt of the index's
  // flexion plane), and its plan asks s_i + s_t = θ d of the tips.
  const PinchPads pads(kHand);
  const GripGeometry grip(kHand, *find_grasp_type("pinch"));
  const Pose X_WO{{0.45, 0, 0.4125}, lying(0, 0)};
  const GraspTarget g = pinch_target(pads, grip, round_body(physics::Shape::kCylinder), X_WO,
                                     Approach::kAbove, {0.25, 0.02, -0.12}, false, {0, 0, 0}, 0.01);
  const double s_star = pads.s_for_gap(g.width_m);
  hand::HandModel model(kHand);
  const devices::JointAngles q =
      path_posture(*find_grasp_type("pinch"), {s_star, s_star, s_star, s_star, s_star});
  const RollPlan plan = plan_roll(model, q, g.width_m, std::numbers::pi / 2, 2.0);
  const Eigen::Vector3d a = to_eigen(g.X_WH.q) * plan.axis_H;
  const Eigen::Vector3d c = to_eigen(X_WO.q) * Eigen::Vector3d::UnitZ();
  EXPECT_GT(std::abs(a.dot(c)), std::cos(5 * std::numbers::pi / 180));
  EXPECT_NEAR(plan.index_m + plan.thumb_m, std::numbers::pi / 2 * 2 * kRadius_m, 1e-4);
  EXPECT_NEAR(plan.angle_rad, std::numbers::pi / 2, 1e-3);
}

TEST(PinchRound, AStandingCylinderIsPinchedAlongThePadsOwnHorizontalPart) {
  const Eigen::Vector3d o = Eigen::Vector3d(0.3, -0.4, 0.5);
  const Eigen::Vector3d u = pinch_round_axis({1, 0, 0, 0}, o);
  EXPECT_NEAR(u.x(), 0.6, 1e-9);
  EXPECT_NEAR(u.y(), -0.8, 1e-9);
  EXPECT_NEAR(u.z(), 0, 1e-9);
}

}  // namespace
}  // namespace tactus::users
