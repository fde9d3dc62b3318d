// The thumb–index roll plan (models/users/roll.h): finger joints only, each on a straight line
// in joint space, the tips moving in opposite directions along the tangent by about θ w / 2,
// within the joint limits, shortened by one factor when a limit would be passed.
#include "models/users/roll.h"

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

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

// A box turned by θ about a is w (|cos θ| + |sin θ|) across the grip: with its width as it
// turns the tips open along o by half of that growth each, at every sample; without it they keep
// their distance along o (within the index's 0.25-step tolerance of its line).
TEST(Roll, WithTheObjectsWidthAsItTurnsTheTipsOpenByItsGrowth) {
  const devices::JointAngles q = pinched();
  constexpr double w = 0.01;
  const WidthAt box = [](const Eigen::Quaterniond& turn) {
    const double theta = Eigen::AngleAxisd(turn).angle();
    return w * (std::abs(std::cos(theta)) + std::abs(std::sin(theta)));
  };
  const RollPlan p = plan_roll(model(), q, w, kQuarter / 2, 3, box);
  ASSERT_EQ(p.path.size(), RollPlan::kSamples + 1u);
  const auto separation = [&](const devices::JointAngles& d) {
    const auto [thumb, index] = thumb_index_tips_H(model(), at(q, d));
    return (index - thumb).dot(p.opposition_H);
  };
  const double s0 = separation(p.path.front());
  for (size_t k = 1; k < p.path.size(); ++k) {
    const double theta = p.angle_rad * static_cast<double>(k) / RollPlan::kSamples;
    const double grown = w * (std::cos(theta) + std::sin(theta)) - w;
    EXPECT_NEAR(separation(p.path[k]) - s0, grown, 3e-4) << "sample " << k;
  }
  EXPECT_GT(separation(p.path.back()) - s0, 0.003);  // 45°: (√2 − 1) w = 4.1 mm
  const RollPlan fixed = plan_roll(model(), q, w, kQuarter / 2, 3);
  const auto [thumb, index] = thumb_index_tips_H(model(), at(q, fixed.path.back()));
  EXPECT_NEAR((index - thumb).dot(fixed.opposition_H) - s0, 0, 3e-4);
}

}  // namespace
}  // namespace tactus::users
