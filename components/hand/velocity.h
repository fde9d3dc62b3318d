// Linear and angular velocity of the hand frame from tracker poses (the paper's equation 6).
//
// Frames. W is the pose's parent frame (for the tracker, its transmitter frame T); the hand
// frame H has orientation R (H -> W). "World" quantities are expressed in W, "body"
// quantities in H: ω_body = Rᵀ · ω_world. Quaternions are (w, x, y, z), as in devices::Pose.
//
// Roll-pitch-yaw. Φ = (φ roll about x, θ pitch about y, ψ yaw about z), in that order, with
//   R(Φ) = Rz(ψ) · Ry(θ) · Rx(φ)
// the tracker's convention (devices::TrackerSample: azimuth ψ, elevation θ, roll φ; note
// that TrackerSample::euler_rad stores them in the order (ψ, θ, φ), the reverse of Φ here).
// Conversions are the spatial module's, with kRollPitchYaw (components/geometry/spatial.h):
// φ, ψ in [−π, π], θ in [−π/2, π/2]; at gimbal lock ψ = 0 and φ carries roll ∓ yaw.
//
// Equation 6: ω = N(Φ) · Φ̇. From Ṙ Rᵀ = [ω_world]× and R = Rz Ry Rx,
//   ω_world = ψ̇ ez + Rz(ψ) θ̇ ey + Rz(ψ) Ry(θ) φ̇ ex, so
//
//   N_world = | cψ·cθ  −sψ  0 |        N_body = Rᵀ N_world = | 1    0     −sθ   |
//             | sψ·cθ   cψ  0 |                              | 0    cφ   sφ·cθ  |
//             | −sθ     0   1 |                              | 0   −sφ   cφ·cθ  |
//
// (c = cos, s = sin). det N = cos θ: at pitch ±90° (gimbal lock) roll and yaw turn about the
// same axis. The forward map ω = N·Φ̇ stays finite there, but its inverse does not: for a
// given ω the Euler rates grow like 1/cos θ, and Euler angles differenced between samples
// (roll and yaw are then defined only through their sum or difference) give no usable Φ̇.
// HandVelocity therefore uses equation 6 only while |cos θ| ≥ a threshold at both samples,
// and otherwise the rotation-matrix form: ω_world = axis·angle of R1·R0ᵀ, divided by Δt,
// which has no singularity and is exact for a rotation about a constant axis at a constant
// rate. Both estimate ω at the interval's midpoint with O(Δt²) error (equation 6 is evaluated
// with N at the mid-interval angles Φ0 + ΔΦ/2), so the switch is continuous to O(Δt²).
#pragma once

#include <array>
#include <cstdint>

#include <Eigen/Dense>

#include "components/devices/types.h"
#include "components/geometry/spatial.h"

namespace tactus::hand {

enum class Frame { kWorld, kBody };

// N(Φ) of equation 6 in the given frame.
Eigen::Matrix3d rpy_rate_matrix(const Vec3& rpy, Frame frame = Frame::kWorld);
// Equation 6: ω (rad/s) = N(Φ) · Φ̇ for rpy (rad) and rpy rates (rad/s).
Vec3 omega_from_rpy_rates(const Vec3& rpy, const Vec3& rpy_rates, Frame frame = Frame::kWorld);
// Φ̇ (rad/s) by finite difference of two rpy samples dt_s apart, each component's difference
// wrapped to (−π, π] (so roll or yaw passing ±π does not jump). Useless near pitch ±90°.
Vec3 rpy_rates_from_samples(const Vec3& rpy0, const Vec3& rpy1, double dt_s);

// The rotation-matrix form: ω_world (rad/s) = axis·angle of R1·R0ᵀ / dt_s, the rotation
// angle taken in [0, π] (the shortest rotation from R0 to R1).
Vec3 omega_from_rotations(const Eigen::Matrix3d& r0, const Eigen::Matrix3d& r1, double dt_s);
// The same from two quaternion samples (normalized first; q and −q are the same rotation).
Vec3 omega_from_quaternions(const Quat& q0, const Quat& q1, double dt_s);

// v (m/s) = (p1 − p0) / dt_s: the chord velocity, the true velocity at mid-interval to
// O(Δt²).
Vec3 linear_velocity(const Vec3& p0_m, const Vec3& p1_m, double dt_s);

// The hand frame's twist, estimated from successive pose samples. Deterministic; update()
// does not allocate. Its state is a value (visit), so a component declares it as State.
class HandVelocity {
 public:
  static constexpr std::string_view type_name = "tactus.hand.HandVelocity";
  enum class Method : uint8_t {
    kNone,      // fewer than two samples so far: v = ω = 0
    kRpy,       // equation 6 on differenced roll-pitch-yaw
    kRotation,  // the rotation-matrix form (near pitch ±90°)
  };
  struct Twist {
    Vec3 v_mps{};        // linear velocity of the frame's origin, in W
    Vec3 omega_radps{};  // angular velocity, in W
    Method method = Method::kNone;
  };

  // Equation 6 is used while |cos θ| ≥ min_cos_pitch at both samples of an interval
  // (default 0.2: |θ| ≤ 78.5°). Throws std::invalid_argument unless 0 ≤ min_cos_pitch ≤ 1.
  HandVelocity() : HandVelocity(0.2) {}
  explicit HandVelocity(double min_cos_pitch);

  // Feeds the pose (in W) sampled at t_ns and returns the twist over the interval from the
  // previous sample (v and ω at its midpoint, to O(Δt²)). A sample not later than the
  // previous one (a held tracker sample) changes nothing and returns the last twist.
  const Twist& update(int64_t t_ns, const devices::Pose& pose);
  const Twist& twist() const { return twist_; }
  // Forgets the previous sample: the next update() returns a zero twist.
  void reset();
  // The whole state (the threshold is a parameter, not state).
  template <class V>
  void visit(V& v) {
    v("has_prev", has_prev_);
    v("prev_t_ns", prev_t_ns_);
    v("prev", prev_);
    v("v_mps", twist_.v_mps);
    v("omega_radps", twist_.omega_radps);
    v("method", twist_.method);
  }

 private:
  double min_cos_pitch_;
  bool has_prev_ = false;
  int64_t prev_t_ns_ = 0;
  devices::Pose prev_;
  Twist twist_;
};

}  // namespace tactus::hand
