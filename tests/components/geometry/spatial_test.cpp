// The spatial module against independent constructions: elementary rotation matrices written
// out here, and analytic answers. Tolerances: 1e-12 for products of a few rotations and for
// round trips away from gimbal lock (rounding is ~1e-16 per operation; the angles' error grows
// like 1e-16 / cos(middle angle), at most ~1e-15 for the |middle| ≤ 80° used); 1e-9 rad near
// gimbal lock, where only the combined first and third angle is defined.
#include "components/geometry/spatial.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "components/devices/types.h"

namespace tactus {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;

// The elementary rotations, written out: R_axis(a) maps the rotated frame's axes into the
// fixed frame.
Eigen::Matrix3d elementary(int axis, double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d r;
  if (axis == 0)
    r << 1, 0, 0, 0, c, -s, 0, s, c;
  else if (axis == 1)
    r << c, 0, s, 0, 1, 0, -s, 0, c;
  else
    r << c, -s, 0, s, c, 0, 0, 0, 1;
  return r;
}

struct Named {
  EulerSeq seq;
  const char* name;
};
// Every Tait–Bryan sequence, both conventions.
const Named kAll[] = {{"xyz", "xyz"}, {"xzy", "xzy"}, {"yxz", "yxz"}, {"yzx", "yzx"},
                      {"zxy", "zxy"}, {"zyx", "zyx"}, {"XYZ", "XYZ"}, {"XZY", "XZY"},
                      {"YXZ", "YXZ"}, {"YZX", "YZX"}, {"ZXY", "ZXY"}, {"ZYX", "ZYX"}};

// The rotation by the sequence's definition: intrinsic = product left to right, extrinsic =
// right to left.
Eigen::Matrix3d by_definition(const Vec3& e, EulerSeq seq) {
  const Eigen::Matrix3d r0 = elementary(seq.axis(0), e[0]), r1 = elementary(seq.axis(1), e[1]),
                        r2 = elementary(seq.axis(2), e[2]);
  return seq.intrinsic() ? Eigen::Matrix3d(r0 * r1 * r2) : Eigen::Matrix3d(r2 * r1 * r0);
}

void expect_near(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b, double tol) {
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), tol) << a << "\n vs\n" << b;
}

TEST(Spatial, EulerToRotationMatchesTheProductOfElementaryRotations) {
  for (const Named& n : kAll)
    for (const Vec3& e : {Vec3{0.3, -0.2, 0.5}, Vec3{-2.9, 1.2, 3.0}, Vec3{1.0, -1.5, -0.7}}) {
      SCOPED_TRACE(n.name);
      expect_near(rotation_from_euler(e, n.seq), by_definition(e, n.seq), 1e-12);
    }
}

TEST(Spatial, EulerRoundTripsForEverySequence) {
  for (const Named& n : kAll)
    for (double a = -170; a <= 180; a += 35)
      for (double b = -80; b <= 80; b += 16)
        for (double c = -175; c <= 180; c += 40) {
          const Vec3 e{a * kDeg, b * kDeg, c * kDeg};
          const Vec3 back = euler_from_quat(to_quat(quat_from_euler(e, n.seq)), n.seq);
          for (int i = 0; i < 3; ++i)  // ±180° are the same angle
            EXPECT_NEAR(std::remainder(back[i] - e[i], 2 * kPi), 0.0, 1e-12)
                << n.name << " " << a << " " << b << " " << c;
        }
}

TEST(Spatial, IntrinsicIsExtrinsicReversed) {
  const Vec3 e{0.4, -0.9, 2.1}, reversed{e[2], e[1], e[0]};
  EXPECT_TRUE(quat_from_euler(e, "zyx").isApprox(quat_from_euler(reversed, "XYZ"), 1e-15));
  EXPECT_TRUE(quat_from_euler(e, "xzy").isApprox(quat_from_euler(reversed, "YZX"), 1e-15));
}

TEST(Spatial, GimbalLockReportsTheLastTurnZeroAndTheSameRotation) {
  for (const Named& n : kAll)
    for (double b : {kPi / 2, -kPi / 2}) {
      SCOPED_TRACE(n.name);
      const Vec3 e{0.5, b, -0.8};
      const Eigen::Matrix3d R = by_definition(e, n.seq);
      const Vec3 back = euler_from_rotation(R, n.seq);
      // The last turn is the third angle for both conventions.
      EXPECT_EQ(back[2], 0.0);
      EXPECT_NEAR(back[1], b, 1e-9);
      expect_near(by_definition(back, n.seq), R, 1e-12);
    }
}

TEST(Spatial, JustOutsideGimbalLockAllThreeAnglesAreRecovered) {
  const Vec3 e{0.5, kPi / 2 - 1e-6, -0.8};
  const Vec3 back = euler_from_quat(to_quat(quat_from_euler(e, "zyx")), "zyx");
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(back[i], e[i], 1e-9);  // error ~1e-16 / 1e-6
}

// FASTRAK manual: the attitude is azimuth about Z, then elevation about Y, then roll about X,
// each about the axes the previous turns left (R = Rz(az) Ry(el) Rx(roll), the receiver's axes
// in the transmitter frame T); docs/devices.md and TrackerSample say the same.
TEST(Spatial, TrackerEulerIsAzimuthElevationRollAsTheManualDefinesThem) {
  const double az = 30 * kDeg, el = 20 * kDeg, roll = -40 * kDeg;
  const Eigen::Matrix3d R = elementary(2, az) * elementary(1, el) * elementary(0, roll);
  expect_near(rotation_from_euler({az, el, roll}, devices::kTrackerEuler), R, 1e-12);
  // The manual's direction cosines of the receiver's X axis: (cA cE, sA cE, −sE).
  const Eigen::Vector3d x_T = rotation_from_euler({az, el, roll}, devices::kTrackerEuler).col(0);
  EXPECT_NEAR(x_T.x(), std::cos(az) * std::cos(el), 1e-15);
  EXPECT_NEAR(x_T.y(), std::sin(az) * std::cos(el), 1e-15);
  EXPECT_NEAR(x_T.z(), -std::sin(el), 1e-15);
  const Vec3 back =
      euler_from_quat(to_quat(quat_from_euler({az, el, roll}, "zyx")), devices::kTrackerEuler);
  EXPECT_NEAR(back[0], az, 1e-12);
  EXPECT_NEAR(back[1], el, 1e-12);
  EXPECT_NEAR(back[2], roll, 1e-12);
  // At elevation ±90° roll is reported 0 and the azimuth carries the rotation (az − roll for
  // +90°: Rz(az) Ry(90°) Rx(roll) = Rz(az − roll) Ry(90°)).
  const Vec3 lock = euler_from_rotation(
      elementary(2, az) * elementary(1, kPi / 2) * elementary(0, roll), devices::kTrackerEuler);
  EXPECT_NEAR(lock[0], az - roll, 1e-12);
  EXPECT_EQ(lock[2], 0.0);
}

TEST(Spatial, ElementaryTurnsHaveTheirAnalyticQuaternions) {
  const Eigen::Quaterniond q = quat_from_euler({kPi / 2, 0, 0}, "zyx");
  EXPECT_NEAR(q.w(), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(q.z(), std::sqrt(0.5), 1e-15);
  // 90° about z takes x to y.
  const Vec3 y = rotate(to_quat(q), {1, 0, 0});
  EXPECT_NEAR(y[0], 0, 1e-15);
  EXPECT_NEAR(y[1], 1, 1e-15);
  EXPECT_NEAR(y[2], 0, 1e-15);
}

TEST(Spatial, ComposeInverseAndRelativeFollowTheSubscripts) {
  // B: 1 m along x of A, turned 90° about z; C: 2 m along x of B.
  const Pose X_AB{{1, 0, 0}, to_quat(quat_from_euler({kPi / 2, 0, 0}, "zyx"))};
  const Pose X_BC{{2, 0, 0}, {1, 0, 0, 0}};
  const Pose X_AC = compose(X_AB, X_BC);
  EXPECT_NEAR(X_AC.p_m[0], 1, 1e-15);  // B's x is A's y
  EXPECT_NEAR(X_AC.p_m[1], 2, 1e-15);
  EXPECT_NEAR(X_AC.p_m[2], 0, 1e-15);
  const Pose X_BA = inverse(X_AB);
  EXPECT_NEAR(X_BA.p_m[0], 0, 1e-15);  // A's origin seen from B: −R_BA p_AB = (0, 1, 0)
  EXPECT_NEAR(X_BA.p_m[1], 1, 1e-15);
  const Pose I = compose(X_AB, X_BA);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(I.p_m[i], 0, 1e-15);
  EXPECT_NEAR(std::abs(I.q[0]), 1, 1e-15);
  const Pose X_BC_again = relative(X_AB, X_AC);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(X_BC_again.p_m[i], X_BC.p_m[i], 1e-15);
  EXPECT_NEAR(std::abs(X_BC_again.q[0]), 1, 1e-15);
  const Vec3 p_A = transform(X_AB, {0, 1, 0});  // B's y is A's −x
  EXPECT_NEAR(p_A[0], 0, 1e-15);
  EXPECT_NEAR(p_A[1], 0, 1e-15);
}

TEST(Spatial, RotationVectorsAreAxisTimesTheShortestAngle) {
  const Eigen::Vector3d v = rotation_vector(quat_from_euler({0.7, 0, 0}, "zyx"));
  EXPECT_NEAR((v - Eigen::Vector3d(0, 0, 0.7)).norm(), 0, 1e-15);
  // −q is the same rotation; a turn of 1.5π is one of −0.5π.
  const Eigen::Quaterniond q = quat_from_euler({1.5 * kPi, 0, 0}, "zyx");
  EXPECT_NEAR((rotation_vector(q) - Eigen::Vector3d(0, 0, -0.5 * kPi)).norm(), 0, 1e-14);
  EXPECT_NEAR((rotation_vector(Eigen::Quaterniond(-q.coeffs())) - rotation_vector(q)).norm(), 0,
              1e-15);
  // A half turn about −z is reported about +z.
  EXPECT_EQ(rotation_vector(Eigen::Quaterniond(0, 0, 0, -1)), Eigen::Vector3d(0, 0, kPi));
  EXPECT_EQ(rotation_vector(Eigen::Quaterniond::Identity()), Eigen::Vector3d::Zero());
  const Eigen::Vector3d w(0.3, -0.4, 1.2);
  EXPECT_NEAR((rotation_vector(from_rotation_vector(w)) - w).norm(), 0, 1e-15);
  EXPECT_EQ(from_rotation_vector(Eigen::Vector3d::Zero()).w(), 1.0);
}

}  // namespace
}  // namespace tactus
