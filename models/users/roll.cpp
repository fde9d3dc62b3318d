#include "models/users/roll.h"

#include <algorithm>
#include <cmath>
#include <span>

#include <Eigen/Cholesky>
#include <Eigen/SVD>

#include "models/users/grip.h"

namespace tactus::users {
namespace {

constexpr std::array<int, 4> kThumbJoints = {0, 1, 2, 3};  // roll, mcp, ip, abd (glove order)
constexpr std::array<int, 3> kIndexJoints = {4, 5, 6};     // mcp, pip, dip
constexpr double kStep_rad = 1e-6;                         // finite differences
constexpr double kDamping_m = 0.002;                       // λ of the damped least squares
constexpr int kIterations = 4;                             // steps per sample

Eigen::Vector3d tip_H(hand::HandModel& model, const devices::JointAngles& q, int digit) {
  model.set_state(model_angles(model, q));
  const auto& p = model.fingertip(digit);
  return {p[0], p[1], p[2]};
}

// The Jacobian of digit's tip in H over `joints` (glove order) at q.
Eigen::MatrixXd jacobian(hand::HandModel& model, const devices::JointAngles& q, int digit,
                         std::span<const int> joints) {
  const Eigen::Vector3d p0 = tip_H(model, q, digit);
  Eigen::MatrixXd J(3, static_cast<Eigen::Index>(joints.size()));
  for (size_t k = 0; k < joints.size(); ++k) {
    devices::JointAngles qk = q;
    qk[joints[k]] += kStep_rad;
    J.col(static_cast<Eigen::Index>(k)) = (tip_H(model, qk, digit) - p0) / kStep_rad;
  }
  return J;
}

// One step of digit's joints (on `joints`, in q) that moves its tip toward `goal` (in H):
// damped least squares, Jᵀ(J Jᵀ + λ² I)⁻¹(goal − tip), so that a direction the digit cannot
// move in (the index's three hinges are parallel: its tip moves in a plane) asks nothing.
void step_toward(hand::HandModel& model, devices::JointAngles& q, int digit,
                 std::span<const int> joints, const Eigen::Vector3d& goal) {
  const Eigen::MatrixXd J = jacobian(model, q, digit, joints);
  const Eigen::Matrix3d A =
      J * J.transpose() + kDamping_m * kDamping_m * Eigen::Matrix3d::Identity();
  const Eigen::VectorXd x = J.transpose() * A.ldlt().solve(goal - tip_H(model, q, digit));
  for (size_t k = 0; k < joints.size(); ++k) q[joints[k]] += x[static_cast<Eigen::Index>(k)];
}

bool within_limits(const hand::HandModel& model, const devices::JointAngles& q,
                   const devices::JointAngles& q0) {
  for (const hand::JointInfo& j : model.joints())
    if (q[j.glove] != q0[j.glove] && (q[j.glove] < j.min_rad || q[j.glove] > j.max_rad))
      return false;
  return true;
}

}  // namespace

std::array<Eigen::Vector3d, 2> thumb_index_tips_H(hand::HandModel& model,
                                                  const devices::JointAngles& q) {
  return {tip_H(model, q, 0), tip_H(model, q, 1)};
}

RollPlan plan_roll(hand::HandModel& model, const devices::JointAngles& q, double width_m,
                   double angle_rad, double speed_rad_s) {
  RollPlan plan;
  const auto [thumb0, index0] = thumb_index_tips_H(model, q);
  plan.opposition_H = (index0 - thumb0).normalized();
  // The index's flexion joints move its tip in a plane: the normal n of that plane is the
  // Jacobian's least left singular vector; t = n × o lies in it, across o, signed proximal.
  const Eigen::MatrixXd J = jacobian(model, q, 1, kIndexJoints);
  const Eigen::Vector3d n = J.jacobiSvd(Eigen::ComputeFullU).matrixU().col(2);
  const Eigen::Vector3d& o = plan.opposition_H;
  plan.tangent_H = n.cross(o).normalized();
  if (plan.tangent_H.z() < 0) plan.tangent_H = -plan.tangent_H;
  plan.axis_H = o.cross(plan.tangent_H);
  const double s = 0.5 * angle_rad * width_m;  // signed: negative moves the index along −t
  devices::JointAngles at = q;
  std::array<double, devices::kHandJoints> travel{};
  plan.path.push_back({});
  for (int k = 1; k <= RollPlan::kSamples; ++k) {
    const double f = static_cast<double>(k) / RollPlan::kSamples;
    devices::JointAngles next = at;
    for (int iteration = 0; iteration < kIterations; ++iteration) {
      step_toward(model, next, 1, kIndexJoints, index0 + f * s * plan.tangent_H);
      step_toward(model, next, 0, kThumbJoints, thumb0 - f * s * plan.tangent_H);
    }
    // A sample the tips miss by more than a quarter of the samples' spacing, or past a joint
    // limit, ends the path: the tips' travel stays monotone.
    const auto [thumb, index] = thumb_index_tips_H(model, next);
    const double miss = std::max((index - (index0 + f * s * plan.tangent_H)).norm(),
                                 (thumb - (thumb0 - f * s * plan.tangent_H)).norm());
    if (miss > 0.25 * std::abs(s) / RollPlan::kSamples || !within_limits(model, next, q)) break;
    devices::JointAngles offset{};
    for (int j = 0; j < devices::kHandJoints; ++j) {
      offset[j] = next[j] - q[j];
      travel[j] += std::abs(next[j] - at[j]);
    }
    plan.path.push_back(offset);
    at = next;
  }
  const double reached = static_cast<double>(plan.path.size() - 1) / RollPlan::kSamples;
  plan.tip_m = std::abs(s) * reached;
  plan.angle_rad = angle_rad * reached;
  const double most = *std::max_element(travel.begin(), travel.end());
  plan.duration_s = speed_rad_s > 0 ? most / speed_rad_s : 0;
  return plan;
}

}  // namespace tactus::users
