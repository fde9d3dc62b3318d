#include "models/users/roll.h"

#include <algorithm>
#include <cmath>
#include <span>

#include <Eigen/Cholesky>
#include <Eigen/SVD>

#include "models/users/grip.h"
#include "models/users/pinch.h"

namespace tactus::users {
namespace {

constexpr std::array<int, 4> kThumbJoints = {0, 1, 2, 3};  // roll, mcp, ip, abd (glove order)
constexpr std::array<int, 3> kIndexJoints = {4, 5, 6};     // mcp, pip, dip
constexpr double kStep_rad = 1e-6;                         // finite differences
constexpr double kDamping_m = 0.002;                       // λ of the damped least squares
constexpr int kIterations = 4;                             // steps per sample
constexpr int kFitIterations = 10;                         // steps of fit_digits

// The point a digit's line moves: its fingertip (proxy < 0) or a point fixed in one of its
// proxies (`local` in the proxy's frame).
struct Point {
  int digit = 0, proxy = -1;
  Eigen::Vector3d local{0, 0, 0};
};

Eigen::Vector3d tip_H(hand::HandModel& model, const devices::JointAngles& q, const Point& digit) {
  model.set_state(model_angles(model, q));
  if (digit.proxy >= 0) {
    const devices::Pose& X = model.proxy_pose(digit.proxy);
    return to_eigen(X.p_m) + to_eigen(X.q) * digit.local;
  }
  const auto& p = model.fingertip(digit.digit);
  return {p[0], p[1], p[2]};
}

// The point of proxy `proxy` at p_H (in H) with the hand at q.
Point fixed_point(hand::HandModel& model, const devices::JointAngles& q, int digit, int proxy,
                  const Eigen::Vector3d& p_H) {
  model.set_state(model_angles(model, q));
  const devices::Pose& X = model.proxy_pose(proxy);
  return {digit, proxy, to_eigen(X.q).conjugate() * (p_H - to_eigen(X.p_m))};
}

// The Jacobian of digit's point in H over `joints` (glove order) at q.
Eigen::MatrixXd jacobian(hand::HandModel& model, const devices::JointAngles& q, const Point& digit,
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
void step_toward(hand::HandModel& model, devices::JointAngles& q, const Point& digit,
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

// Digit's tip from its place at q along the unit u by `travel_m` in `samples` equal steps (its
// joints only): the joint change at each step from q, [0] zero; it ends early at a step past a
// joint limit or one whose tip misses its goal by more than a quarter of the step.
std::vector<devices::JointAngles> digit_line(hand::HandModel& model, const devices::JointAngles& q,
                                             const Point& digit, std::span<const int> joints,
                                             const Eigen::Vector3d& u, double travel_m,
                                             int samples) {
  std::vector<devices::JointAngles> out(1);
  if (!(travel_m > 0)) {
    out.resize(static_cast<size_t>(samples) + 1);
    return out;
  }
  const Eigen::Vector3d tip0 = tip_H(model, q, digit);
  const double step = travel_m / samples;
  devices::JointAngles at = q;
  for (int k = 1; k <= samples; ++k) {
    const Eigen::Vector3d goal = tip0 + k * step * u;
    for (int iteration = 0; iteration < kIterations; ++iteration)
      step_toward(model, at, digit, joints, goal);
    if ((tip_H(model, at, digit) - goal).norm() > 0.25 * step || !within_limits(model, at, q))
      break;
    devices::JointAngles offset{};
    for (int j : joints) offset[j] = at[j] - q[j];
    out.push_back(offset);
  }
  return out;
}

}  // namespace

std::array<Eigen::Vector3d, 2> thumb_index_tips_H(hand::HandModel& model,
                                                  const devices::JointAngles& q) {
  return {tip_H(model, q, Point{0}), tip_H(model, q, Point{1})};
}

RollAxes roll_axes_H(hand::HandModel& model, const devices::JointAngles& q,
                     const Eigen::Vector3d& across_H) {
  RollAxes out;
  const auto [thumb0, index0] = thumb_index_tips_H(model, q);
  out.opposition_H = across_H.norm() > 0 ? across_H.normalized() : (index0 - thumb0).normalized();
  // The index's flexion joints move its tip in a plane: the normal n of that plane is the
  // Jacobian's least left singular vector; t = n × o lies in it, across o, signed proximal.
  const Eigen::MatrixXd J = jacobian(model, q, Point{1}, kIndexJoints);
  out.normal_H = J.jacobiSvd(Eigen::ComputeFullU).matrixU().col(2);
  const Eigen::Vector3d& o = out.opposition_H;
  out.tangent_H = out.normal_H.cross(o).normalized();
  if (out.tangent_H.z() < 0) out.tangent_H = -out.tangent_H;
  out.axis_H = o.cross(out.tangent_H);
  return out;
}

RollPlan plan_roll(hand::HandModel& model, const devices::JointAngles& q, double width_m,
                   double angle_rad, double speed_rad_s, const Eigen::Vector3d& across_H) {
  RollPlan plan;
  const RollAxes axes = roll_axes_H(model, q, across_H);
  plan.opposition_H = axes.opposition_H;
  plan.tangent_H = axes.tangent_H;
  plan.axis_H = axes.axis_H;
  const Eigen::Vector3d& o = plan.opposition_H;
  const Eigen::Vector3d& normal = axes.normal_H;
  const double total = std::abs(angle_rad) * width_m;                       // s_index + s_thumb
  const Eigen::Vector3d u = (angle_rad < 0 ? -1.0 : 1.0) * plan.tangent_H;  // the index's way
  // The points moved: the fingertips, or with across_H the pads (pinch.h), fixed in their
  // distal phalanges where they are at q.
  Point thumb_point{0}, index_point{1};
  if (across_H.norm() > 0) {
    const Pads pads = pads_H(model, q);
    thumb_point = fixed_point(model, q, 0, pads.thumb_proxy, pads.thumb);
    index_point = fixed_point(model, q, 1, pads.index_proxy, pads.index);
  }
  const auto reach = [&](const Point& digit, std::span<const int> joints,
                         const Eigen::Vector3d& dir) {
    const size_t n = digit_line(model, q, digit, joints, dir, total, 2 * RollPlan::kSamples).size();
    return total * static_cast<double>(n - 1) / (2 * RollPlan::kSamples);
  };
  const double reach_index = reach(index_point, kIndexJoints, u),
               reach_thumb = reach(thumb_point, kThumbJoints, -u);
  const double s_index = std::min(reach_index, std::max(0.5 * total, total - reach_thumb));
  const double s_thumb = std::min(reach_thumb, total - s_index);
  const auto index =
      digit_line(model, q, index_point, kIndexJoints, u, s_index, RollPlan::kSamples);
  const auto thumb =
      digit_line(model, q, thumb_point, kThumbJoints, -u, s_thumb, RollPlan::kSamples);
  const size_t n = std::min(index.size(), thumb.size());
  std::array<double, devices::kHandJoints> travel{};
  for (size_t k = 0; k < n; ++k) {
    devices::JointAngles offset{};
    for (int j = 0; j < devices::kHandJoints; ++j) {
      offset[j] = index[k][j] + thumb[k][j];
      if (k > 0) travel[j] += std::abs(offset[j] - plan.path.back()[j]);
    }
    plan.path.push_back(offset);
  }
  const double reached = static_cast<double>(n - 1) / RollPlan::kSamples;
  plan.index_m = s_index * reached;
  plan.thumb_m = s_thumb * reached;
  plan.angle_rad =
      width_m > 0 ? std::copysign((plan.index_m + plan.thumb_m) / width_m, angle_rad) : 0;
  // Opening: each tip 0.5 mm out along o (the index in its plane: it cannot leave it).
  const Eigen::Vector3d in_plane = (o - o.dot(normal) * normal).normalized();
  const double index_out = 0.5e-3 / std::max(0.1, in_plane.dot(o));
  const auto open_index = digit_line(model, q, index_point, kIndexJoints, in_plane, index_out, 1);
  const auto open_thumb = digit_line(model, q, thumb_point, kThumbJoints, -o, 0.5e-3, 1);
  for (int j = 0; j < devices::kHandJoints; ++j)
    plan.open_per_m[j] = ((open_index.size() > 1 ? open_index[1][j] : 0) +
                          (open_thumb.size() > 1 ? open_thumb[1][j] : 0)) /
                         1e-3;
  const double most = *std::max_element(travel.begin(), travel.end());
  plan.duration_s = speed_rad_s > 0 ? most / speed_rad_s : 0;
  return plan;
}

devices::JointAngles fit_digits(hand::HandModel& model, const devices::JointAngles& q,
                                const std::vector<Eigen::Vector3d>& centre_H) {
  devices::JointAngles at = q;
  for (int digit = 0; digit < 2; ++digit) {
    const std::span<const int> joints =
        digit == 0 ? std::span<const int>(kThumbJoints) : std::span<const int>(kIndexJoints);
    std::vector<int> proxies;
    for (size_t i = 0; i < model.proxies().size(); ++i)
      if (model.proxies()[i].region == digit &&
          model.proxies()[i].shape == hand::HandModel::Proxy::kCapsule)
        proxies.push_back(static_cast<int>(i));
    const auto n = static_cast<Eigen::Index>(proxies.size());
    const auto m = static_cast<Eigen::Index>(joints.size());
    for (int iteration = 0; iteration < kFitIterations; ++iteration) {
      Eigen::MatrixXd J(3 * n, m);
      Eigen::VectorXd r(3 * n);
      for (Eigen::Index k = 0; k < n; ++k) {
        const Point p{digit, proxies[static_cast<size_t>(k)], Eigen::Vector3d::Zero()};
        J.block(3 * k, 0, 3, m) = jacobian(model, at, p, joints);
        r.segment<3>(3 * k) = centre_H[static_cast<size_t>(p.proxy)] - tip_H(model, at, p);
      }
      const Eigen::MatrixXd A =
          J.transpose() * J + kDamping_m * kDamping_m * Eigen::MatrixXd::Identity(m, m);
      const Eigen::VectorXd x = A.ldlt().solve(J.transpose() * r);
      for (Eigen::Index k = 0; k < m; ++k) at[joints[static_cast<size_t>(k)]] += x[k];
      for (const hand::JointInfo& j : model.joints())
        at[j.glove] =
            at[j.glove] == q[j.glove] ? at[j.glove] : std::clamp(at[j.glove], j.min_rad, j.max_rad);
    }
  }
  return at;
}

}  // namespace tactus::users
