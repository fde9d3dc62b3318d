// The thumb–index roll plan (models/users/roll.h): finger joints only, each on a straight line
// in joint space, the tips moving in opposite directions along the tangent by about θ w / 2,
// within the joint limits, shortened by one factor when a limit would be passed.
#include "models/users/roll.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "models/users/grip.h"

namespace tactus::users {
namespace {

constexpr double kQuarter = std::numbers::pi / 2;

hand::HandModel& model() {
  static hand::HandModel m(hand::HandDimensions{0.19, 0.085, devices::Hand::kRight});
  return m;
}

// The end of the pinch path: thumb and index opposed, tip to tip.
devices::JointAngles pinched() {
  return path_posture(*find_grasp_type("pinch"), {1, 1, 1, 1, 1});
}

devices::JointAngles at(const devices::JointAngles& q, const devices::JointAngles& offset) {
  devices::JointAngles out = q;
  for (int j = 0; j < devices::kHandJoints; ++j) out[j] += offset[j];
  return out;
}

// Each tip's travel along the tangent at every sample (thumb, index).
std::vector<std::array<double, 2>> travel(const devices::JointAngles& q, const RollPlan& p) {
  const auto [thumb0, index0] = thumb_index_tips_H(model(), q);
  std::vector<std::array<double, 2>> out;
  for (const devices::JointAngles& d : p.path) {
    const auto [thumb, index] = thumb_index_tips_H(model(), at(q, d));
    out.push_back({(thumb - thumb0).dot(p.tangent_H), (index - index0).dot(p.tangent_H)});
  }
  return out;
}

// The joints are not monotone in general (the least-squares steps trade joints against each
// other as the digits curl); the tips' travel is (below).
TEST(Roll, OnlyTheThumbAndIndexJointsMoveTheWristStays) {
  const RollPlan p = plan_roll(model(), pinched(), 0.01, kQuarter, 3);
  ASSERT_EQ(p.path.size(), RollPlan::kSamples + 1u);
  for (int j = 0; j < devices::kHandJoints; ++j) {
    if (j > 6) {  // thumb roll, mcp, ip, abd and index mcp, pip, dip are 0..6
      for (const devices::JointAngles& d : p.path) EXPECT_EQ(d[j], 0) << "joint " << j;
    }
  }
  double thumb = 0, index = 0;
  for (int j = 0; j < 4; ++j) thumb += std::abs(p.path.back()[j]);
  for (int j = 4; j < 7; ++j) index += std::abs(p.path.back()[j]);
  EXPECT_GT(thumb, 0.05);
  EXPECT_GT(index, 0.05);
}

TEST(Roll, TheTipsMoveInOppositeDirectionsByThetaWOverTwo) {
  const devices::JointAngles q = pinched();
  const RollPlan p = plan_roll(model(), q, 0.01, kQuarter, 3);  // a pencil by 90°
  EXPECT_NEAR(p.index_m, 0.5 * kQuarter * 0.01, 1e-12);         // both reach: an equal split
  EXPECT_NEAR(p.thumb_m, 0.5 * kQuarter * 0.01, 1e-12);
  EXPECT_DOUBLE_EQ(p.angle_rad, kQuarter);
  EXPECT_NEAR(p.tangent_H.dot(p.opposition_H), 0, 1e-9);
  EXPECT_GT(p.tangent_H.z(), 0);  // proximal
  EXPECT_NEAR((p.axis_H - p.opposition_H.cross(p.tangent_H)).norm(), 0, 1e-12);
  const auto tips = travel(q, p);
  for (size_t k = 1; k < tips.size(); ++k) {
    EXPECT_LT(tips[k][0], tips[k - 1][0]) << "sample " << k;  // the thumb along −t
    EXPECT_GT(tips[k][1], tips[k - 1][1]) << "sample " << k;  // the index along +t
  }
  EXPECT_NEAR(tips.back()[1], p.index_m, 0.02 * p.index_m);
  EXPECT_NEAR(-tips.back()[0], p.thumb_m, 0.02 * p.thumb_m);
}

TEST(Roll, ANegativeAngleReversesTheTipsAndTheDurationIsTheLargestTravelAtTheSpeed) {
  const devices::JointAngles q = pinched();
  const RollPlan n = plan_roll(model(), q, 0.02, -kQuarter / 2, 2);
  EXPECT_DOUBLE_EQ(n.angle_rad, -kQuarter / 2);
  const auto tips = travel(q, n);
  EXPECT_NEAR(tips.back()[0], n.thumb_m, 0.02 * n.thumb_m);  // the thumb along +t now
  EXPECT_NEAR(tips.back()[1], -n.index_m, 0.02 * n.index_m);
  double most = 0;
  for (int j = 0; j < devices::kHandJoints; ++j) {
    double sum = 0;
    for (size_t k = 1; k < n.path.size(); ++k) sum += std::abs(n.path[k][j] - n.path[k - 1][j]);
    most = std::max(most, sum);
  }
  EXPECT_NEAR(n.duration_s, most / 2, 1e-12);
}

// From the end of the pinch path the thumb tip extends little: for a 3 cm object by 90° the
// index takes most of the 47 mm of relative travel.
TEST(Roll, WhenOneDigitFallsShortTheOtherTakesTheRest) {
  const devices::JointAngles q = pinched();
  const RollPlan p = plan_roll(model(), q, 0.03, kQuarter, 3);
  ASSERT_EQ(p.path.size(), RollPlan::kSamples + 1u);
  EXPECT_NEAR(p.index_m + p.thumb_m, kQuarter * 0.03, 1e-12);
  EXPECT_GT(p.index_m, 2 * p.thumb_m);
  EXPECT_DOUBLE_EQ(p.angle_rad, kQuarter);
  const auto tips = travel(q, p);
  EXPECT_NEAR(tips.back()[1], p.index_m, 0.25 * p.index_m / RollPlan::kSamples);
  EXPECT_NEAR(-tips.back()[0], p.thumb_m, 0.25 * p.thumb_m / RollPlan::kSamples);
}

// A 5 cm object by 180° needs 157 mm of relative travel: more than both digits give. The plan
// stops where they do, within the joint limits, and says the angle it reaches.
TEST(Roll, ARollBeyondTheDigitsReachIsPlannedAsFarAsTheyGoWithinTheLimits) {
  const devices::JointAngles q = pinched();
  const RollPlan p = plan_roll(model(), q, 0.05, std::numbers::pi, 3);
  EXPECT_LT(p.angle_rad, 0.9 * std::numbers::pi);
  EXPECT_GT(p.angle_rad, 0);
  EXPECT_NEAR(p.angle_rad, (p.index_m + p.thumb_m) / 0.05, 1e-12);
  const auto tips = travel(q, p);
  EXPECT_NEAR(tips.back()[1] - tips.back()[0], p.index_m + p.thumb_m, 0.002);
  for (const devices::JointAngles& d : p.path)
    for (const hand::JointInfo& j : model().joints()) {
      if (d[j.glove] == 0) continue;
      EXPECT_GE(q[j.glove] + d[j.glove], j.min_rad) << j.name;
      EXPECT_LE(q[j.glove] + d[j.glove], j.max_rad) << j.name;
    }
}

// The opening (open_per_m): 4 mm of it moves the tips 4 mm further apart along o (each about
// half), and hardly along the tangent; only the thumb's and the index's joints.
TEST(Roll, TheOpeningMovesTheTipsApartAlongTheOppositionAxis) {
  const devices::JointAngles q = path_posture(*find_grasp_type("pinch"), {0.6, 0.6, 1, 1, 1});
  const RollPlan p = plan_roll(model(), q, 0.05, kQuarter, 3);
  devices::JointAngles d{};
  for (int j = 0; j < devices::kHandJoints; ++j) d[j] = 0.004 * p.open_per_m[j];
  for (int j = 7; j < devices::kHandJoints; ++j) EXPECT_EQ(d[j], 0) << "joint " << j;
  const auto [thumb0, index0] = thumb_index_tips_H(model(), q);
  const auto [thumb, index] = thumb_index_tips_H(model(), at(q, d));
  const Eigen::Vector3d& o = p.opposition_H;
  EXPECT_NEAR((index - thumb).dot(o) - (index0 - thumb0).dot(o), 0.004, 4e-4);
  EXPECT_NEAR((index - index0).dot(o), 0.002, 4e-4);
  EXPECT_NEAR((thumb - thumb0).dot(o), -0.002, 4e-4);
  EXPECT_NEAR((index - index0).dot(p.tangent_H), 0, 4e-4);
  EXPECT_NEAR((thumb - thumb0).dot(p.tangent_H), 0, 4e-4);
}

// fit_digits finds the thumb's and the index's joints from where their capsules are (the drawn
// hand the hold after a roll looks at) and leaves every other joint as it was.
TEST(FitDigits, RecoversTheThumbAndIndexJointsFromTheirCapsuleCentres) {
  hand::HandModel& m = model();
  const devices::JointAngles truth = pinched();
  m.set_state(model_angles(m, truth));
  std::vector<Eigen::Vector3d> centres;
  for (size_t i = 0; i < m.proxies().size(); ++i)
    centres.push_back(to_eigen(m.proxy_pose(static_cast<int>(i)).p_m));
  devices::JointAngles from = truth;
  for (int j = 0; j <= 6; ++j) from[j] += j % 2 == 0 ? 0.08 : -0.08;
  from[8] += 0.3;  // the middle finger's mcp: not the roll's
  const devices::JointAngles fit = fit_digits(m, from, centres);
  double worst = 0;
  for (int j = 0; j <= 6; ++j) worst = std::max(worst, std::abs(fit[j] - truth[j]));
  EXPECT_LT(worst, 0.01);
  EXPECT_GT(std::abs(from[1] - truth[1]), 0.05);
  for (int j = 7; j < devices::kHandJoints; ++j) EXPECT_EQ(fit[j], from[j]) << "joint " << j;
  // From the truth itself it stays there.
  const devices::JointAngles same = fit_digits(m, truth, centres);
  for (int j = 0; j <= 6; ++j) EXPECT_NEAR(same[j], truth[j], 1e-6) << "joint " << j;
}

}  // namespace
}  // namespace tactus::users
