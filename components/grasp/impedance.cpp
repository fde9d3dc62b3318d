#include "components/grasp/impedance.h"

#include <cmath>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

namespace tactus::grasp {
namespace {

Eigen::Quaterniond quat(const Quat& q) {
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
}
Eigen::Vector3d vec(const Vec3& v) {
  return Eigen::Vector3d(v[0], v[1], v[2]);
}
Vec3 arr(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}
Quat arr(const Eigen::Quaterniond& q) {
  return {q.w(), q.x(), q.y(), q.z()};
}
Eigen::Matrix3d mat(const Mat3& m) {
  Eigen::Matrix3d M;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) M(r, c) = m[3 * r + c];
  return M;
}
Mat3 arr(const Eigen::Matrix3d& M) {
  Mat3 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m[3 * r + c] = M(r, c);
  return m;
}

}  // namespace

devices::Pose relative_pose(const devices::Pose& X_WA, const devices::Pose& X_WB) {
  const Eigen::Quaterniond q_WA = quat(X_WA.q).normalized(), q_WB = quat(X_WB.q).normalized();
  const Eigen::Vector3d p_AB = q_WA.conjugate() * (vec(X_WB.p_m) - vec(X_WA.p_m));
  return {arr(p_AB), arr(q_WA.conjugate() * q_WB)};
}

devices::Pose compose(const devices::Pose& X_WA, const devices::Pose& X_AB) {
  const Eigen::Quaterniond q_WA = quat(X_WA.q).normalized();
  const Eigen::Vector3d p_WB = vec(X_WA.p_m) + q_WA * vec(X_AB.p_m);
  return {arr(p_WB), arr((q_WA * quat(X_AB.q)).normalized())};
}

Vec3 rotation_vector(const Quat& q) {
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  double w = q[0] / n;
  Eigen::Vector3d u(q[1] / n, q[2] / n, q[3] / n);
  if (w == 0) {  // a half turn: the axis's sign is a convention
    const int first = u.x() != 0 ? 0 : u.y() != 0 ? 1 : 2;
    if (u[first] < 0) u = -u;
  } else if (w < 0) {
    w = -w;
    u = -u;
  }
  const double s = u.norm();
  if (s == 0) return {0, 0, 0};
  // 2 atan2(s, w)/s is accurate for small s as well (atan2(s, w) = s/w to rounding there).
  return arr(Eigen::Vector3d(u * (2 * std::atan2(s, w) / s)));
}

Vec3 point_velocity(const Vec3& v_ref, const Vec3& w_rad_s, const Vec3& p_ref, const Vec3& p) {
  return arr(Eigen::Vector3d(vec(v_ref) + vec(w_rad_s).cross(vec(p) - vec(p_ref))));
}

double norm(const Vec3& v) {
  return vec(v).norm();
}

Mat3 world_inertia(const Mat3& I_body_kg_m2, const Quat& q) {
  const Eigen::Matrix3d R = quat(q).normalized().toRotationMatrix();
  return arr(Eigen::Matrix3d(R * mat(I_body_kg_m2) * R.transpose()));
}

Deviation deviation(const physics::BodyState& target, const physics::BodyState& object) {
  Deviation e;
  for (int i = 0; i < 3; ++i) {
    e.d_m[i] = target.p_m[i] - object.p_m[i];
    e.v_m_s[i] = object.v_m_s[i] - target.v_m_s[i];
    e.w_rad_s[i] = object.w_rad_s[i] - target.w_rad_s[i];
  }
  e.theta_rad = rotation_vector(arr(quat(target.q) * quat(object.q).conjugate()));
  return e;
}

physics::Wrench explicit_wrench(const Gains& g, const Deviation& e) {
  physics::Wrench w;
  for (int i = 0; i < 3; ++i) {
    w.f_N[i] = g.k_T_N_m * e.d_m[i] - g.c_T_N_s_m * e.v_m_s[i];
    w.tau_N_m[i] = g.k_R_N_m_rad * e.theta_rad[i] - g.c_R_N_m_s_rad * e.w_rad_s[i];
  }
  return w;
}

physics::Wrench implicit_wrench(const Gains& g, const Deviation& e, double mass_kg,
                                const Mat3& J_W_kg_m2, const Vec3& gravity_m_s2, double h_s) {
  const double h = h_s, m = mass_kg;
  const double c_T = g.c_T_N_s_m + h * g.k_T_N_m, c_R = g.c_R_N_m_s_rad + h * g.k_R_N_m_rad;
  const double den = 1 + h * g.c_T_N_s_m / m + h * h * g.k_T_N_m / m;
  physics::Wrench w;
  for (int i = 0; i < 3; ++i)
    w.f_N[i] = (g.k_T_N_m * e.d_m[i] - c_T * (e.v_m_s[i] + h * gravity_m_s2[i])) / den;
  const Eigen::Matrix3d J = mat(J_W_kg_m2);
  const Eigen::Matrix3d A =
      J + (h * g.c_R_N_m_s_rad + h * h * g.k_R_N_m_rad) * Eigen::Matrix3d::Identity();
  const Eigen::Vector3d b = g.k_R_N_m_rad * vec(e.theta_rad) - c_R * vec(e.w_rad_s);
  w.tau_N_m = arr(Eigen::Vector3d(J * A.ldlt().solve(b)));
  return w;
}

physics::Wrench release_wrench(const physics::BodyState& object, const Vec3& v_m_s,
                               const Vec3& w_rad_s, double mass_kg, const Mat3& J_W_kg_m2,
                               const Vec3& gravity_m_s2, double h_s) {
  physics::Wrench w;
  for (int i = 0; i < 3; ++i)
    w.f_N[i] = mass_kg * (v_m_s[i] - object.v_m_s[i]) / h_s - mass_kg * gravity_m_s2[i];
  w.tau_N_m = arr(Eigen::Vector3d(mat(J_W_kg_m2) * (vec(w_rad_s) - vec(object.w_rad_s)) / h_s));
  return w;
}

double stability_number(double k, double c, double m, double h_s) {
  return h_s * h_s * k / m + 2 * h_s * c / m;
}

double largest_stable_stiffness(double c, double m, double h_s) {
  return (4 * m - 2 * h_s * c) / (h_s * h_s);
}

double smallest_eigenvalue(const Mat3& I_kg_m2) {
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(mat(I_kg_m2), Eigen::EigenvaluesOnly)
      .eigenvalues()
      .minCoeff();
}

}  // namespace tactus::grasp
