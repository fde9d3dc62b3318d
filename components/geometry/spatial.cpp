#include "components/geometry/spatial.h"

#include <cmath>

namespace tactus {
namespace {

// The rotation by `angle_rad` about axis 0 (x), 1 (y) or 2 (z).
Eigen::Quaterniond about(int axis, double angle_rad) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle_rad, Eigen::Vector3d::Unit(axis)));
}

}  // namespace

Pose compose(const Pose& X_AB, const Pose& X_BC) {
  const Eigen::Quaterniond q_AB = to_eigen(X_AB.q);
  return {to_vec3(to_eigen(X_AB.p_m) + q_AB * to_eigen(X_BC.p_m)),
          to_quat((q_AB * to_eigen(X_BC.q)).normalized())};
}

Pose inverse(const Pose& X_AB) {
  const Eigen::Quaterniond q_BA = to_eigen(X_AB.q).conjugate();
  return {to_vec3(-(q_BA * to_eigen(X_AB.p_m))), to_quat(q_BA.normalized())};
}

Pose relative(const Pose& X_WA, const Pose& X_WB) {
  const Eigen::Quaterniond q_AW = to_eigen(X_WA.q).conjugate();
  return {to_vec3(q_AW * (to_eigen(X_WB.p_m) - to_eigen(X_WA.p_m))),
          to_quat((q_AW * to_eigen(X_WB.q)).normalized())};
}

Vec3 rotate(const Quat& q_AB, const Vec3& v_B) {
  return to_vec3(to_eigen(q_AB) * to_eigen(v_B));
}

Vec3 transform(const Pose& X_AB, const Vec3& p_B) {
  return to_vec3(to_eigen(X_AB.p_m) + to_eigen(X_AB.q) * to_eigen(p_B));
}

Eigen::Vector3d rotation_vector(const Eigen::Quaterniond& q) {
  const Eigen::Quaterniond n = q.normalized();
  double w = n.w();
  Eigen::Vector3d u = n.vec();
  if (w == 0) {  // a half turn: the axis's sign is a convention
    const int first = u.x() != 0 ? 0 : u.y() != 0 ? 1 : 2;
    if (u[first] < 0) u = -u;
  } else if (w < 0) {
    w = -w;
    u = -u;
  }
  const double s = u.norm();
  if (s == 0) return Eigen::Vector3d::Zero();
  // 2 atan2(s, w)/s is accurate for small s as well (atan2(s, w) = s/w to rounding there).
  return u * (2 * std::atan2(s, w) / s);
}

Eigen::Quaterniond from_rotation_vector(const Eigen::Vector3d& v) {
  const double angle = v.norm();
  if (angle == 0) return Eigen::Quaterniond::Identity();
  const Eigen::Vector3d u = v * (std::sin(angle / 2) / angle);
  return {std::cos(angle / 2), u.x(), u.y(), u.z()};
}

Quat slerp(const Quat& a, const Quat& b, double s) {
  const Eigen::Quaterniond qa = to_eigen(a);
  Eigen::Quaterniond qb = to_eigen(b);
  double dot = qa.dot(qb);
  if (dot < 0) {
    qb.coeffs() = -qb.coeffs();
    dot = -dot;
  }
  double wa = 1 - s, wb = s;
  if (dot < 0.9995) {
    const double theta = std::acos(dot);
    wa = std::sin((1 - s) * theta) / std::sin(theta);
    wb = std::sin(s * theta) / std::sin(theta);
  }
  return to_quat(Eigen::Quaterniond(wa * qa.coeffs() + wb * qb.coeffs()).normalized());
}

Eigen::Quaterniond quat_from_euler(const Vec3& e, EulerSeq seq) {
  const Eigen::Quaterniond q0 = about(seq.axis(0), e[0]), q1 = about(seq.axis(1), e[1]),
                           q2 = about(seq.axis(2), e[2]);
  // Intrinsic: each turn is about an axis of the frame the previous ones made, so it
  // multiplies on the right; extrinsic: about a fixed axis, on the left.
  return seq.intrinsic() ? q0 * q1 * q2 : q2 * q1 * q0;
}

Eigen::Matrix3d rotation_from_euler(const Vec3& angles_rad, EulerSeq seq) {
  return quat_from_euler(angles_rad, seq).toRotationMatrix();
}

Vec3 euler_from_rotation(const Eigen::Matrix3d& R, EulerSeq seq) {
  // As an intrinsic sequence (i, j, k) with angles (a, b, c), R = R_i(a) R_j(b) R_k(c); an
  // extrinsic sequence is the intrinsic one with axes and angles reversed. With s = +1 for a
  // cyclic (i, j, k) (xyz, yzx, zxy), −1 otherwise:
  //   column k = (s sin b, −s sin a cos b, cos a cos b) in rows (i, j, k),
  //   row i    = (cos b cos c, −s cos b sin c, s sin b) in columns (i, j, k).
  const bool in = seq.intrinsic();
  const int i = seq.axis(in ? 0 : 2), j = seq.axis(1), k = seq.axis(in ? 2 : 0);
  const double s = (j - i + 3) % 3 == 1 ? 1.0 : -1.0;
  const double cos_b = std::hypot(R(k, k), R(j, k));
  const double b = std::atan2(s * R(i, k), cos_b);
  double a = 0, c = 0;
  if (cos_b >= kGimbalCos) {
    a = std::atan2(-s * R(j, k), R(k, k));
    c = std::atan2(-s * R(i, j), R(i, i));
  } else if (in) {  // the last turn, c, is 0: column j of R_i(a) R_j(b) is (s sin a, cos a)
    a = std::atan2(s * R(k, j), R(j, j));  // in rows (k, j)
  } else {  // the last turn, a, is 0: row j of R_j(b) R_k(c) is (s sin c, cos c) in columns (i, j)
    c = std::atan2(s * R(j, i), R(j, j));
  }
  return in ? Vec3{a, b, c} : Vec3{c, b, a};
}

Vec3 euler_from_quat(const Quat& q, EulerSeq seq) {
  return euler_from_rotation(to_eigen(q).normalized().toRotationMatrix(), seq);
}

}  // namespace tactus
