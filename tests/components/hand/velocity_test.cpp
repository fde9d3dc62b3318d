// Hand velocities: equation 6 against the rotation-matrix derivative, the fallback near pitch
// ±90°, continuity across the switch, and linear velocity.
#include "components/hand/velocity.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace tactus::hand {
namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Vector3d vec(const Vec3& a) {
  return to_eigen(a);
}

Quat quat_of(const Eigen::Matrix3d& r) {
  return to_quat(Eigen::Quaterniond(r));
}

devices::Pose pose_of(const Vec3& p, const Eigen::Matrix3d& r) {
  devices::Pose pose;
  pose.p_m = p;
  pose.q = quat_of(r);
  return pose;
}

// Rz Ry Rx built from elementary matrices, independent of the library's Eigen::AngleAxis.
Eigen::Matrix3d rzyx(double roll, double pitch, double yaw) {
  const double cr = std::cos(roll), sr = std::sin(roll), cp = std::cos(pitch), sp = std::sin(pitch),
               cy = std::cos(yaw), sy = std::sin(yaw);
  Eigen::Matrix3d rx, ry, rz;
  rx << 1, 0, 0, 0, cr, -sr, 0, sr, cr;
  ry << cp, 0, sp, 0, 1, 0, -sp, 0, cp;
  rz << cy, -sy, 0, sy, cy, 0, 0, 0, 1;
  return rz * ry * rx;
}

// ω of R(t + h) R(t)ᵀ by Eigen's own axis-angle, for an independent reference.
Eigen::Vector3d axis_angle_rate(const Eigen::Matrix3d& r0, const Eigen::Matrix3d& r1, double h) {
  const Eigen::AngleAxisd aa(r1 * r0.transpose());
  return aa.axis() * aa.angle() / h;
}

TEST(Velocity, RotationFromRpyIsRzRyRx) {
  EXPECT_TRUE(
      rotation_from_euler({0.3, -0.2, 0.5}, kRollPitchYaw).isApprox(rzyx(0.3, -0.2, 0.5), 1e-15));
}

TEST(Velocity, RpyRoundTripsThroughQuaternions) {
  for (const Vec3& rpy : {Vec3{0.3, -0.2, 0.5}, Vec3{-3.0, 1.2, 2.9}, Vec3{1.0, -1.5, -2.0}}) {
    const Vec3 back = euler_from_quat(quat_of(rzyx(rpy[0], rpy[1], rpy[2])), kRollPitchYaw);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(back[i], rpy[i], 1e-12);
  }
  // At pitch ±90° only roll ∓ yaw is defined; yaw is reported as 0.
  for (const double pitch : {kPi / 2, -kPi / 2}) {
    const Eigen::Matrix3d lock = rzyx(0.7, pitch, 0.2);
    const Vec3 rpy = euler_from_rotation(lock, kRollPitchYaw);
    EXPECT_NEAR(rpy[0], pitch > 0 ? 0.5 : 0.9, 1e-12);
    EXPECT_NEAR(rpy[1], pitch, 1e-12);
    EXPECT_EQ(rpy[2], 0.0);
    EXPECT_TRUE(rotation_from_euler(rpy, kRollPitchYaw).isApprox(lock, 1e-12));
  }
}

TEST(Velocity, Equation6MatchesTheRotationMatrixDerivative) {
  // Φ(t) = Φ0 + Φ̇ t. The one-sided difference over h estimates ω at t + h/2, so it differs
  // from ω(t) by |dω/dt|·h/2 + O(h²) with |dω/dt| ≈ 0.066 rad/s² here (measured 3.3e-8 at
  // h = 1e-6 and 3.3e-7 at 1e-5: first order); rounding adds ~1e-16/h = 1e-10. Tolerance
  // 1e-7, i.e. O(h).
  const Vec3 rpy{0.3, -0.2, 0.5}, rates{0.1, 0.2, 0.3};
  const double h = 1e-6;
  const Eigen::Matrix3d r0 = rzyx(rpy[0], rpy[1], rpy[2]);
  const Eigen::Matrix3d r1 =
      rzyx(rpy[0] + rates[0] * h, rpy[1] + rates[1] * h, rpy[2] + rates[2] * h);
  const Eigen::Vector3d w_fd = axis_angle_rate(r0, r1, h);
  const Eigen::Vector3d w = vec(omega_from_rpy_rates(rpy, rates));
  EXPECT_LT((w - w_fd).norm(), 1e-7) << w.transpose() << " vs " << w_fd.transpose();
  // The header's explicit matrix.
  const double cp = std::cos(rpy[1]), sp = std::sin(rpy[1]), cy = std::cos(rpy[2]),
               sy = std::sin(rpy[2]);
  const Eigen::Vector3d by_hand(cy * cp * 0.1 - sy * 0.2, sy * cp * 0.1 + cy * 0.2,
                                -sp * 0.1 + 0.3);
  EXPECT_LT((w - by_hand).norm(), 1e-15);
  // The body frame: ω_body = Rᵀ ω_world, and the derivative of R(t)ᵀ R(t + h).
  const Eigen::Vector3d wb = vec(omega_from_rpy_rates(rpy, rates, Frame::kBody));
  EXPECT_LT((wb - r0.transpose() * w).norm(), 1e-15);
  const Eigen::AngleAxisd body(r0.transpose() * r1);
  EXPECT_LT((wb - body.axis() * body.angle() / h).norm(), 1e-7);
  // The library's own rotation-matrix form agrees with Eigen's axis-angle.
  EXPECT_LT((vec(omega_from_rotations(r0, r1, h)) - w_fd).norm(), 1e-9);
}

TEST(Velocity, RateMatrixIsSingularOnlyAtPitch90) {
  for (const double pitch : {-1.5, -0.2, 0.0, 0.9, kPi / 2}) {
    EXPECT_NEAR(rpy_rate_matrix({0.4, pitch, -1.1}).determinant(), std::cos(pitch), 1e-15);
    EXPECT_NEAR(rpy_rate_matrix({0.4, pitch, -1.1}, Frame::kBody).determinant(), std::cos(pitch),
                1e-15);
  }
}

TEST(Velocity, QuaternionAndRotationFormsAgreeAndTakeTheShortWay) {
  const Eigen::Matrix3d r0 = rzyx(0.3, -0.2, 0.5), r1 = rzyx(0.35, -0.1, 0.45);
  Quat q0 = quat_of(r0), q1 = quat_of(r1);
  const Vec3 a = omega_from_rotations(r0, r1, 0.01);
  for (Quat* q : {&q1, &q0}) {
    for (double& c : *q) c = -c;  // the same rotations
    const Vec3 b = omega_from_quaternions(q0, q1, 0.01);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], 1e-12);
  }
  EXPECT_LT((vec(a) - axis_angle_rate(r0, r1, 0.01)).norm(), 1e-12);
  const Vec3 zero = omega_from_quaternions(q0, q0, 0.01);
  EXPECT_EQ(vec(zero).norm(), 0.0);
}

TEST(Velocity, RpyRatesWrapAcrossPi) {
  const Vec3 r = rpy_rates_from_samples({3.1, 0.0, -3.1}, {-3.1, 0.01, 3.1}, 0.1);
  EXPECT_NEAR(r[0], (2 * kPi - 6.2) / 0.1, 1e-12);
  EXPECT_NEAR(r[1], 0.1, 1e-12);
  EXPECT_NEAR(r[2], -(2 * kPi - 6.2) / 0.1, 1e-12);
}

// A rotation at constant rate w about the constant world axis a: R(t) = exp(w t [a]×) R0.
Eigen::Matrix3d about_axis(const Eigen::Vector3d& a, double w, double t,
                           const Eigen::Matrix3d& r0) {
  return Eigen::AngleAxisd(w * t, a.normalized()).toRotationMatrix() * r0;
}

TEST(Velocity, NearPitch90TheFallbackGivesTheTrueOmega) {
  // Start at pitch 89.5° (cos θ = 0.0087) and turn about a fixed oblique axis at 2 rad/s,
  // sampled at 120 Hz; the rotation form is exact for a constant axis (bound: rounding).
  const Eigen::Vector3d axis = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  const Eigen::Matrix3d r0 = rzyx(0.4, 89.5 * kPi / 180, -0.7);
  const double w = 2.0;
  const int64_t dt_ns = 8'333'333;
  HandVelocity hv;
  EXPECT_EQ(hv.update(0, pose_of({}, r0)).method, HandVelocity::Method::kNone);
  const double t = 1e-9 * dt_ns;
  const HandVelocity::Twist& tw = hv.update(dt_ns, pose_of({}, about_axis(axis, w, t, r0)));
  ASSERT_EQ(tw.method, HandVelocity::Method::kRotation);
  EXPECT_LT((vec(tw.omega_radps) - w * axis).norm(), 1e-9);
  // Differenced Euler angles there are far off (measured 0.045 rad/s with N at the
  // mid-interval angles): the reason for the fallback.
  const Vec3 rpy0 = euler_from_rotation(r0, kRollPitchYaw),
             rpy1 = euler_from_rotation(about_axis(axis, w, t, r0), kRollPitchYaw);
  const Vec3 rates = rpy_rates_from_samples(rpy0, rpy1, t);
  Vec3 mid;
  for (int i = 0; i < 3; ++i) mid[i] = rpy0[i] + 0.5 * rates[i] * t;
  EXPECT_GT((vec(omega_from_rpy_rates(mid, rates)) - w * axis).norm(), 0.02);
}

TEST(Velocity, TheSwitchAtTheThresholdIsContinuous) {
  // Pitch rises through the threshold (cos θ = 0.2 at θ = 1.369 rad, t = 0.56 s) while roll
  // and yaw turn: Φ(t) = (0.2 + 0.5 t, 1.2 + 0.3 t, −0.4 + 0.7 t), 120 Hz for 1 s. For linear
  // Φ(t) equation 6 at the mid-interval angles is exact (measured 2e-13); the rotation form
  // is off by O(|ω̈|Δt²) (measured 8e-7); the bound 2e-6 covers both. A first-order estimate
  // (N at the interval's start) would be off by |ω̇|Δt/2 ≈ 1.5e-3 and fail. Successive
  // estimates differ by |ω̇|Δt ≈ 3.1e-3, and their second difference, ≈ 2.5e-5 everywhere,
  // shows no jump at the switch.
  const Vec3 phi0{0.2, 1.2, -0.4}, rates{0.5, 0.3, 0.7};
  const int64_t dt_ns = 8'333'333;
  const double dt = 1e-9 * dt_ns;
  auto phi = [&](double t) {
    return Vec3{phi0[0] + rates[0] * t, phi0[1] + rates[1] * t, phi0[2] + rates[2] * t};
  };
  HandVelocity hv;
  hv.update(0, pose_of({}, rotation_from_euler(phi(0), kRollPitchYaw)));
  int rpy_steps = 0, rotation_steps = 0;
  Eigen::Vector3d w1 = Eigen::Vector3d::Zero(), w2 = Eigen::Vector3d::Zero();  // the last two
  for (int k = 1; k <= 120; ++k) {
    const double t = k * dt;
    const HandVelocity::Twist& tw =
        hv.update(k * dt_ns, pose_of({}, rotation_from_euler(phi(t), kRollPitchYaw)));
    const Eigen::Vector3d w = vec(tw.omega_radps);
    const Eigen::Vector3d truth = vec(omega_from_rpy_rates(phi(t - dt / 2), rates));
    EXPECT_LT((w - truth).norm(), 2e-6) << "step " << k;
    if (k > 1) {
      EXPECT_LT((w - w1).norm(), 3.5e-3) << "step " << k;
    }
    if (k > 2) {
      EXPECT_LT((w - 2 * w1 + w2).norm(), 3e-5) << "step " << k;
    }
    w2 = w1;
    w1 = w;
    (tw.method == HandVelocity::Method::kRpy ? rpy_steps : rotation_steps)++;
  }
  EXPECT_EQ(rpy_steps, 67);  // cos θ(67 Δt) = 0.2019, cos θ(68 Δt) = 0.1994
  EXPECT_EQ(rotation_steps, 53);
}

TEST(Velocity, LinearVelocityOfKnownTrajectories) {
  // A straight line at constant velocity: exact.
  HandVelocity hv;
  const Eigen::Matrix3d r = rzyx(0.1, 0.2, 0.3);
  hv.update(1'000'000'000, pose_of({0.1, 0.2, 0.3}, r));
  const HandVelocity::Twist& tw = hv.update(1'010'000'000, pose_of({0.11, 0.195, 0.3}, r));
  EXPECT_NEAR(tw.v_mps[0], 1.0, 1e-12);
  EXPECT_NEAR(tw.v_mps[1], -0.5, 1e-12);
  EXPECT_NEAR(tw.v_mps[2], 0.0, 1e-12);
  EXPECT_LT(vec(tw.omega_radps).norm(), 1e-12);
  // A circle of radius 0.2 m at 3 rad/s: the chord velocity is the mid-interval velocity
  // scaled by sin(wΔt/2)/(wΔt/2), an error of ≈ 0.6 · (3 · 0.01)² / 24 = 2.3e-5 m/s.
  const double radius = 0.2, w = 3.0, dt = 0.01;
  const double t0 = 0.4, t1 = t0 + dt, tm = t0 + dt / 2;
  const Vec3 v = linear_velocity({radius * std::cos(w * t0), radius * std::sin(w * t0), 0},
                                 {radius * std::cos(w * t1), radius * std::sin(w * t1), 0}, dt);
  EXPECT_NEAR(v[0], -radius * w * std::sin(w * tm), 3e-5);
  EXPECT_NEAR(v[1], radius * w * std::cos(w * tm), 3e-5);
}

TEST(Velocity, HeldSamplesAndResetChangeNothing) {
  HandVelocity hv;
  const Eigen::Matrix3d r = rzyx(0.1, 0.2, 0.3);
  hv.update(0, pose_of({0, 0, 0}, r));
  const Vec3 v = hv.update(10'000'000, pose_of({0.01, 0, 0}, r)).v_mps;
  EXPECT_EQ(hv.update(10'000'000, pose_of({5, 5, 5}, r)).v_mps, v);  // same time: held
  EXPECT_NEAR(hv.update(11'000'000, pose_of({0.011, 0, 0}, r)).v_mps[0], v[0], 1e-9);
  hv.reset();
  EXPECT_EQ(hv.update(20'000'000, pose_of({1, 1, 1}, r)).method, HandVelocity::Method::kNone);
  EXPECT_EQ(hv.twist().v_mps, (Vec3{0, 0, 0}));
  EXPECT_THROW(HandVelocity(1.5), std::invalid_argument);
}

}  // namespace
}  // namespace tactus::hand
