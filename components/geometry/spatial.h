// Positions, rotations and rigid poses: the one representation of space the whole tree uses.
//
// Storage and math. Values that ports, traces, journals and scene files carry are plain
// arrays and structs (Vec3, Quat, Pose below): their layout is what the canonical encoding
// and the trace headers record, so it does not change. The math is done in Eigen: to_eigen()
// and to_vec3() / to_quat() convert at no cost beyond copying three or four doubles.
//
// Conventions.
//   - Units: positions in metres, angles in radians.
//   - Quaternions are (w, x, y, z), scalar first, Hamilton product; q and −q are the same
//     rotation. Functions that take a quaternion say whether they normalise it.
//   - Frames are named in the variables: p_AB is the position of B's origin in A, R_AB or q_AB
//     the rotation that maps B's axes into A (v_A = R_AB v_B), X_AB the pose of frame B in
//     frame A (p_A = X_AB · p_B = R_AB p_B + p_AB). Poses compose like their subscripts:
//     X_AC = compose(X_AB, X_BC), X_BA = inverse(X_AB).
//
// Euler angles. An EulerSeq names three distinct axes, as MuJoCo's mju_euler2Quat does:
//   lowercase "zyx" = intrinsic (rotating axes): turn about z by e[0], then about the new y by
//                     e[1], then about the newest x by e[2]:  R = Rz(e[0]) Ry(e[1]) Rx(e[2]);
//   uppercase "XYZ" = extrinsic (fixed axes): turn about the fixed X by e[0], then fixed Y by
//                     e[1], then fixed Z by e[2]:             R = Rz(e[2]) Ry(e[1]) Rx(e[0]).
// So "zyx" with (yaw, pitch, roll) and "XYZ" with (roll, pitch, yaw) are the same rotation.
// Only Tait–Bryan sequences (three distinct axes) are accepted, checked at compile time.
// Going back (euler_from_*), the first and third angles are in [−π, π], the middle one in
// [−π/2, π/2]. Gimbal lock: when the cosine of the middle angle is below kGimbalCos, the first
// and third axes coincide and only a combination of their angles is defined; the third angle
// (the rotation applied last) is then reported 0 and the first carries the whole turn.
#pragma once

#include <array>
#include <stdexcept>
#include <string_view>

#include <Eigen/Geometry>

namespace tactus {

using Vec3 = std::array<double, 3>;
using Quat = std::array<double, 4>;  // (w, x, y, z)

// A rigid pose: the position and orientation of a frame in its parent frame. Port value type;
// its type name and field layout are part of the trace format.
struct Pose {
  static constexpr std::string_view type_name = "devices.Pose";
  Vec3 p_m{0, 0, 0};
  Quat q{1, 0, 0, 0};  // unit quaternion
  template <class V>
  void visit(V& v) {
    v("p_m", p_m);
    v("q", q);
  }
};

// ---- Eigen adapters (copies, no normalisation).
inline Eigen::Vector3d to_eigen(const Vec3& v) {
  return {v[0], v[1], v[2]};
}
inline Eigen::Quaterniond to_eigen(const Quat& q) {
  return {q[0], q[1], q[2], q[3]};
}
inline Vec3 to_vec3(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}
inline Quat to_quat(const Eigen::Quaterniond& q) {
  return {q.w(), q.x(), q.y(), q.z()};
}

// ---- Rigid poses. The quaternions must be unit (they are not normalised again: Eigen's
// rotation of a vector assumes it); the quaternions returned are normalised.
// X_AC = X_AB · X_BC.
Pose compose(const Pose& X_AB, const Pose& X_BC);
// X_BA = X_AB⁻¹.
Pose inverse(const Pose& X_AB);
// X_AB = X_WA⁻¹ · X_WB: frame B seen from frame A, both given in W.
Pose relative(const Pose& X_WA, const Pose& X_WB);
// v_A = R_AB v_B (a direction: no translation).
Vec3 rotate(const Quat& q_AB, const Vec3& v_B);
// p_A = X_AB · p_B (a point).
Vec3 transform(const Pose& X_AB, const Vec3& p_B);

// ---- Rotation vectors (axis × angle).
// The rotation vector of q (normalised first), angle in [0, π]: q and −q give the same vector
// (the w ≥ 0 one, the shortest rotation). At exactly π (w = 0) the axis's sign is chosen so
// that its first non-zero component is positive.
Eigen::Vector3d rotation_vector(const Eigen::Quaterniond& q);
// The rotation by the rotation vector v; exact (w = 1) for v = 0.
Eigen::Quaterniond from_rotation_vector(const Eigen::Vector3d& v);
// Spherical interpolation from a (s = 0) to b (s = 1) along the shorter arc (a normalised
// linear interpolation where the arc is below 0.03 rad: cos > 0.9995); unit inputs.
Quat slerp(const Quat& a, const Quat& b, double s);

// ---- Euler angles (conventions above).
class EulerSeq {
 public:
  // "zyx", "XYZ", ...: three distinct axes, all lowercase (intrinsic) or all uppercase
  // (extrinsic). Anything else does not compile.
  consteval EulerSeq(const char (&seq)[4]) : intrinsic_(seq[0] >= 'a') {  // NOLINT: implicit
    for (int i = 0; i < 3; ++i) {
      const char c = seq[i];
      const char base = intrinsic_ ? 'x' : 'X';
      if (c < base || c > base + 2) throw std::invalid_argument("EulerSeq: expected xyz or XYZ");
      axes_[i] = c - base;
    }
    if (axes_[0] == axes_[1] || axes_[1] == axes_[2] || axes_[0] == axes_[2])
      throw std::invalid_argument("EulerSeq: the three axes must differ (Tait-Bryan)");
  }
  int axis(int i) const { return axes_[i]; }  // 0 x, 1 y, 2 z, in the order the angles are
  bool intrinsic() const { return intrinsic_; }

 private:
  std::array<int, 3> axes_{};
  bool intrinsic_;
};

// Roll, pitch, yaw (φ, θ, ψ) as this project's files and parameters give them (rpy_deg,
// rpy_rad): about the fixed X, then Y, then Z, R = Rz(ψ) Ry(θ) Rx(φ).
inline constexpr EulerSeq kRollPitchYaw{"XYZ"};

// Below this cosine of the middle angle, euler_from_* treat the rotation as gimbal-locked.
inline constexpr double kGimbalCos = 1e-9;

Eigen::Quaterniond quat_from_euler(const Vec3& angles_rad, EulerSeq seq);
Eigen::Matrix3d rotation_from_euler(const Vec3& angles_rad, EulerSeq seq);
Vec3 euler_from_rotation(const Eigen::Matrix3d& R, EulerSeq seq);
// The Euler angles of q, normalised first.
Vec3 euler_from_quat(const Quat& q, EulerSeq seq);

}  // namespace tactus
