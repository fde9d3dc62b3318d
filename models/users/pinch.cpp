#include "models/users/pinch.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace tactus::users {

Eigen::Vector3d pinch_face_axis(const Quat& q_W, const Eigen::Vector3d& o_W) {
  const Eigen::Matrix3d R = to_eigen(q_W).toRotationMatrix();
  // The box's axis most nearly vertical is left out: the tips cannot meet under or over it.
  int vertical = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(R(2, k)) > std::abs(R(2, vertical))) vertical = k;
  const Eigen::Vector3d o(o_W.x(), o_W.y(), 0);
  Eigen::Vector3d best = Eigen::Vector3d::UnitX();
  double best_cos = -1;
  for (int k = 0; k < 3; ++k) {
    if (k == vertical) continue;
    const Eigen::Vector3d u = R.col(k);
    const double c = std::abs(u.dot(o));
    if (c > best_cos) {
      best_cos = c;
      best = u.dot(o_W) < 0 ? Eigen::Vector3d(-u) : u;
    }
  }
  return best;
}

GraspTarget pinch_target(const GripGeometry& grip, const ObjectShape& shape, const Pose& X_WO,
                         Approach approach, const Eigen::Vector3d& r_W, bool left,
                         const Vec3& wrist_error_rad, double margin_m, double digit_radius_m) {
  const Eigen::Quaterniond R0 = neutral_orientation(approach, r_W, left);
  // u from the axis at the middle of the path; then s* from the width along u.
  const Eigen::Vector3d u = pinch_face_axis(X_WO.q, R0 * grip.opposition_H(0.5));
  GraspTarget g;
  g.width_m = shape.extent_m(X_WO.q, u);
  const double s_star = grip.s_for_aperture(g.width_m);
  const Eigen::Quaterniond turn =
      Eigen::Quaterniond::FromTwoVectors(R0 * grip.opposition_H(s_star), u);
  const Eigen::Quaterniond R =
      (turn * R0 * quat_from_euler(wrist_error_rad, kRollPitchYaw)).normalized();
  const double clear_m = g.width_m + 2 * digit_radius_m + margin_m;
  g.s_pre = grip.s_for_aperture(clear_m);
  g.s_mga = grip.s_for_aperture(std::max(clear_m, max_aperture_m(g.width_m)));
  const Eigen::Vector3d p = to_eigen(X_WO.p_m) - R * grip.centre_H(s_star);
  g.X_WH = {to_vec3(p), to_quat(R)};
  return g;
}

}  // namespace tactus::users
