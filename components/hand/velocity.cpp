#include "components/hand/velocity.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace tactus::hand {
namespace {

// The angle a − b wrapped to (−π, π].
double angle_diff(double a, double b) {
  double d = std::remainder(a - b, 2 * std::numbers::pi);
  return d == -std::numbers::pi ? std::numbers::pi : d;
}

}  // namespace

Eigen::Matrix3d rpy_rate_matrix(const Vec3& rpy, Frame frame) {
  const double cr = std::cos(rpy[0]), sr = std::sin(rpy[0]);
  const double cp = std::cos(rpy[1]), sp = std::sin(rpy[1]);
  const double cy = std::cos(rpy[2]), sy = std::sin(rpy[2]);
  Eigen::Matrix3d n;
  if (frame == Frame::kWorld)
    n << cy * cp, -sy, 0,  //
        sy * cp, cy, 0,    //
        -sp, 0, 1;
  else
    n << 1, 0, -sp,      //
        0, cr, sr * cp,  //
        0, -sr, cr * cp;
  return n;
}

Vec3 omega_from_rpy_rates(const Vec3& rpy, const Vec3& rpy_rates, Frame frame) {
  return to_vec3(rpy_rate_matrix(rpy, frame) * to_eigen(rpy_rates));
}

Vec3 rpy_rates_from_samples(const Vec3& rpy0, const Vec3& rpy1, double dt_s) {
  Vec3 rates;
  for (int i = 0; i < 3; ++i) rates[i] = angle_diff(rpy1[i], rpy0[i]) / dt_s;
  return rates;
}

Vec3 omega_from_rotations(const Eigen::Matrix3d& r0, const Eigen::Matrix3d& r1, double dt_s) {
  return to_vec3(rotation_vector(Eigen::Quaterniond(r1 * r0.transpose())) / dt_s);
}

Vec3 omega_from_quaternions(const Quat& q0, const Quat& q1, double dt_s) {
  return to_vec3(rotation_vector(to_eigen(q1) * to_eigen(q0).conjugate()) / dt_s);
}

Vec3 linear_velocity(const Vec3& p0_m, const Vec3& p1_m, double dt_s) {
  return {(p1_m[0] - p0_m[0]) / dt_s, (p1_m[1] - p0_m[1]) / dt_s, (p1_m[2] - p0_m[2]) / dt_s};
}

HandVelocity::HandVelocity(double min_cos_pitch) : min_cos_pitch_(min_cos_pitch) {
  if (!(min_cos_pitch >= 0 && min_cos_pitch <= 1))
    throw std::invalid_argument("HandVelocity: min_cos_pitch must be within 0..1");
}

const HandVelocity::Twist& HandVelocity::update(int64_t t_ns, const devices::Pose& pose) {
  if (has_prev_ && t_ns <= prev_t_ns_) return twist_;
  if (has_prev_) {
    const double dt = static_cast<double>(t_ns - prev_t_ns_) * 1e-9;
    twist_.v_mps = linear_velocity(prev_.p_m, pose.p_m, dt);
    const Vec3 rpy0 = euler_from_quat(prev_.q, kRollPitchYaw);
    const Vec3 rpy1 = euler_from_quat(pose.q, kRollPitchYaw);
    if (std::abs(std::cos(rpy0[1])) >= min_cos_pitch_ &&
        std::abs(std::cos(rpy1[1])) >= min_cos_pitch_) {
      const Vec3 rates = rpy_rates_from_samples(rpy0, rpy1, dt);
      Vec3 mid;
      for (int i = 0; i < 3; ++i) mid[i] = rpy0[i] + 0.5 * rates[i] * dt;
      twist_.omega_radps = omega_from_rpy_rates(mid, rates);
      twist_.method = Method::kRpy;
    } else {
      twist_.omega_radps = omega_from_quaternions(prev_.q, pose.q, dt);
      twist_.method = Method::kRotation;
    }
  }
  has_prev_ = true;
  prev_t_ns_ = t_ns;
  prev_ = pose;
  return twist_;
}

void HandVelocity::reset() {
  has_prev_ = false;
  twist_ = Twist{};
}

}  // namespace tactus::hand
