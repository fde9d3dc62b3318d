#include "components/grasp/impedance.h"

#include <cmath>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

namespace tactus::grasp {
namespace {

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

Vec3 point_velocity(const Vec3& v_ref, const Vec3& w_rad_s, const Vec3& p_ref, const Vec3& p) {
  return to_vec3(
      Eigen::Vector3d(to_eigen(v_ref) + to_eigen(w_rad_s).cross(to_eigen(p) - to_eigen(p_ref))));
}

double norm(const Vec3& v) {
  return to_eigen(v).norm();
}

Mat3 world_inertia(const Mat3& I_body_kg_m2, const Quat& q) {
  const Eigen::Matrix3d R = to_eigen(q).normalized().toRotationMatrix();
  return arr(Eigen::Matrix3d(R * mat(I_body_kg_m2) * R.transpose()));
}

Deviation deviation(const physics::BodyState& target, const physics::BodyState& object) {
  Deviation e;
  for (int i = 0; i < 3; ++i) {
    e.d_m[i] = target.p_m[i] - object.p_m[i];
    e.v_m_s[i] = object.v_m_s[i] - target.v_m_s[i];
    e.w_rad_s[i] = object.w_rad_s[i] - target.w_rad_s[i];
  }
  e.theta_rad = to_vec3(rotation_vector(to_eigen(target.q) * to_eigen(object.q).conjugate()));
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
  const Eigen::Vector3d b = g.k_R_N_m_rad * to_eigen(e.theta_rad) - c_R * to_eigen(e.w_rad_s);
  w.tau_N_m = to_vec3(Eigen::Vector3d(J * A.ldlt().solve(b)));
  return w;
}

physics::Wrench release_wrench(const physics::BodyState& object, const Vec3& v_m_s,
                               const Vec3& w_rad_s, double mass_kg, const Mat3& J_W_kg_m2,
                               const Vec3& gravity_m_s2, double h_s) {
  physics::Wrench w;
  for (int i = 0; i < 3; ++i)
    w.f_N[i] = mass_kg * (v_m_s[i] - object.v_m_s[i]) / h_s - mass_kg * gravity_m_s2[i];
  w.tau_N_m = to_vec3(
      Eigen::Vector3d(mat(J_W_kg_m2) * (to_eigen(w_rad_s) - to_eigen(object.w_rad_s)) / h_s));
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
