// The reach rules of user.task (models/users/reach.h): Fitts' law, minimum-jerk transport, the
// aperture law, the orientation rules and the grasp target.
#include "models/users/reach.h"

#include <cmath>

#include <gtest/gtest.h>

#include "models/devices/virtual_user.h"

namespace tactus::users {
namespace {

physics::Body box_body(double edge_m) {
  physics::Body b;
  b.name = "cube";
  b.shape.kind = physics::Shape::kBox;
  b.shape.size_m = {edge_m, edge_m, edge_m};
  return b;
}

TEST(Reach, FittsDurationIsTheShannonForm) {
  // MT = a + b log2(D/W + 1): D = 0.3 m, W = 0.05 m gives log2(7) bits.
  EXPECT_DOUBLE_EQ(fitts_duration_s(0.4, 0.1115, 0.3, 0.05), 0.4 + 0.1115 * std::log2(7.0));
  EXPECT_DOUBLE_EQ(fitts_duration_s(0.4, 0.1115, 0, 0.05), 0.4);  // no distance: a alone
  // A longer reach or a smaller object takes longer, by b per doubling of D/W + 1.
  EXPECT_NEAR(fitts_duration_s(0, 1, 0.15, 0.05) - fitts_duration_s(0, 1, 0.05, 0.05), 1, 1e-12);
  EXPECT_DOUBLE_EQ(fitts_duration_s(0.1, 0.2, 0.3, 0), fitts_duration_s(0.1, 0.2, 0.3, 1e-3));
}

TEST(Reach, TransportIsMinimumJerk) {
  const Transport t{
      {{0, 0, 0}, {1, 0, 0, 0}}, {{0.3, -0.1, 0.2}, {1, 0, 0, 0}}, 1'000'000'000, 500'000'000};
  for (const double tau : {0.0, 0.21, 0.5, 0.8, 1.0}) {
    const double s = 10 * std::pow(tau, 3) - 15 * std::pow(tau, 4) + 6 * std::pow(tau, 5);
    const Pose p = t.at(1'000'000'000 + static_cast<int64_t>(tau * 5e8));
    EXPECT_NEAR(p.p_m[0], 0.3 * s, 1e-12) << tau;
    EXPECT_NEAR(p.p_m[1], -0.1 * s, 1e-12) << tau;
    EXPECT_NEAR(p.p_m[2], 0.2 * s, 1e-12) << tau;
  }
  EXPECT_EQ(t.at(0).p_m, t.from.p_m);  // before the start: at the start
  EXPECT_EQ(t.at(2'000'000'000).p_m, t.to.p_m);
  // Peak speed 1.875 D / T at the middle.
  const double d = std::sqrt(0.3 * 0.3 + 0.1 * 0.1 + 0.2 * 0.2);
  const Pose a = t.at(1'249'999'000), b = t.at(1'250'001'000);
  const double v = std::sqrt(std::pow(b.p_m[0] - a.p_m[0], 2) + std::pow(b.p_m[1] - a.p_m[1], 2) +
                             std::pow(b.p_m[2] - a.p_m[2], 2)) /
                   2e-6;
  EXPECT_NEAR(v, 1.875 * d / 0.5, 1e-6);
}

TEST(Reach, MaximumApertureGrowsWithTheObjectsWidth) {
  // The linear law a + b·w; with a floor margin (a block's) never narrower than w + margin, so
  // from w = 5 cm on for a 1 cm margin.
  EXPECT_DOUBLE_EQ(max_aperture_m(0, 0), 0.020);
  EXPECT_DOUBLE_EQ(max_aperture_m(0.05, 0), 0.020 + 0.8 * 0.05);
  EXPECT_NEAR(max_aperture_m(0.08, 0) - max_aperture_m(0.03, 0), 0.8 * 0.05, 1e-15);
  EXPECT_DOUBLE_EQ(max_aperture_m(0.10, 0), 0.10);     // the law meets the width at 10 cm
  EXPECT_DOUBLE_EQ(max_aperture_m(0.05, 0.01), 0.06);  // both 60 mm
  EXPECT_DOUBLE_EQ(max_aperture_m(0.08, 0.01), 0.09);  // the law: 84 mm
  EXPECT_DOUBLE_EQ(max_aperture_m(0.10, 0.01), 0.11);
  // The preshape: w + margin, but never wider than the MGA; a block's always w + margin.
  const GripGeometry power(hand::HandDimensions{}, *find_grasp_type("power"));
  EXPECT_NEAR(power.aperture_m(preshape_s(power, 0.08, 0.01, 0)), 0.084, 1e-9);
  EXPECT_NEAR(power.aperture_m(preshape_s(power, 0.08, 0.01, 0.01)), 0.09, 1e-9);
  EXPECT_NEAR(power.aperture_m(preshape_s(power, 0.10, 0.01, 0.01)), 0.11, 1e-9);
  // The grip opens to it: the path value found for an aperture gives that aperture.
  const GripGeometry grip(hand::HandDimensions{}, *find_grasp_type("pinch"));
  for (const double w : {0.05, 0.06, 0.07, 0.08, 0.10}) {
    const double s = grip.s_for_aperture(max_aperture_m(w, 0));
    EXPECT_NEAR(grip.aperture_m(s), max_aperture_m(w, 0), 1e-9) << w;
  }
  // Wider objects, wider hands: the path value falls as the width grows.
  EXPECT_GT(grip.s_for_aperture(max_aperture_m(0.05, 0)),
            grip.s_for_aperture(max_aperture_m(0.08, 0)));
  // Wider than the open hand: it opens fully (s = 0); narrower than the path ever gets (the
  // pinch posture's tips meet within 1 mm, below): the end of the path.
  EXPECT_EQ(grip.s_for_aperture(1.0), 0);
  EXPECT_EQ(grip.s_for_aperture(1e-4), 1);
  // The pinch closes thumb and index tip to tip (postures.h) for the population's hands
  // (hand length 0.16–0.22 m, breadth 0.07–0.10 m, both sides): 1 mm for the model's hand.
  EXPECT_LT(grip.aperture_m(1), 1e-3);
  for (const double length : {0.16, 0.19, 0.22})
    for (const double breadth : {0.07, 0.085, 0.10})
      for (const devices::Hand side : {devices::Hand::kRight, devices::Hand::kLeft}) {
        const GripGeometry g(hand::HandDimensions{length, breadth, side},
                             *find_grasp_type("pinch"));
        EXPECT_LT(g.aperture_m(1), 0.01) << length << " " << breadth;
      }
}

TEST(Reach, NeutralHandsPointTheFingersAlongTheReach) {
  const Eigen::Vector3d r(0, 1, 0);  // reaching along +y
  const Eigen::Quaterniond above = neutral_orientation(Approach::kAbove, r, false);
  EXPECT_TRUE((above * Eigen::Vector3d(0, 0, -1)).isApprox(r, 1e-12));  // fingers along r
  EXPECT_TRUE((above * Eigen::Vector3d(0, -1, 0)).isApprox(-Eigen::Vector3d::UnitZ(), 1e-12));
  const Eigen::Quaterniond side = neutral_orientation(Approach::kSide, r, false);
  EXPECT_TRUE((side * Eigen::Vector3d(0, 0, -1)).isApprox(r, 1e-12));
  EXPECT_TRUE((side * Eigen::Vector3d(-1, 0, 0)).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  // The right palm faces medially: +z × r = -x for r = +y.
  EXPECT_TRUE((side * Eigen::Vector3d(0, -1, 0)).isApprox(Eigen::Vector3d(-1, 0, 0), 1e-12));
  const Eigen::Quaterniond left = neutral_orientation(Approach::kSide, r, true);
  EXPECT_TRUE((left * Eigen::Vector3d(0, -1, 0)).isApprox(Eigen::Vector3d(1, 0, 0), 1e-12));
}

TEST(Reach, OnABoxTheOppositionAxisSnapsToTheNearestFace) {
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d o(std::cos(0.3), std::sin(0.3), 0);  // 0.3 rad off the box's x axis
  const Eigen::Quaterniond q = snap_to_faces(physics::Shape::kBox, {1, 0, 0, 0}, up, o);
  EXPECT_TRUE((q * o).isApprox(Eigen::Vector3d::UnitX(), 1e-12));
  const Eigen::Vector3d o2(std::cos(1.2), std::sin(1.2), 0);  // nearer the y axis
  EXPECT_TRUE((snap_to_faces(physics::Shape::kBox, {1, 0, 0, 0}, up, o2) * o2)
                  .isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_TRUE(snap_to_faces(physics::Shape::kSphere, {1, 0, 0, 0}, up, o)
                  .isApprox(Eigen::Quaterniond::Identity()));
}

TEST(Reach, ObjectExtentsFollowTheirShapes) {
  const ObjectShape cube(box_body(0.05));
  EXPECT_NEAR(cube.extent_m({1, 0, 0, 0}, Eigen::Vector3d::UnitX()), 0.05, 1e-15);
  EXPECT_NEAR(cube.extent_m({1, 0, 0, 0}, Eigen::Vector3d(1, 1, 0).normalized()),
              0.05 * std::sqrt(2.0), 1e-15);
  physics::Body ball;
  ball.shape.kind = physics::Shape::kSphere;
  ball.shape.radius_m = 0.04;
  EXPECT_DOUBLE_EQ(ObjectShape(ball).support_m({1, 0, 0, 0}, Eigen::Vector3d::UnitZ()), 0.04);
}

TEST(Reach, ADigitPairRisingAcrossALowBoxIsTiltedJustEnoughToFitOnItsFaces) {
  // An opposition axis rising 30° along +y across a 5 cm tall box, the palm coming down (−z).
  const Eigen::Vector3d n(0, 0, -1), face(0, 1, 0);
  const Eigen::Vector3d o(0, std::cos(M_PI / 6), std::sin(M_PI / 6));
  // 11 cm apart the digits rise 5.5 cm: above the 3 cm left by a 1 cm inset at the top and the
  // bottom. Tilted to asin(3 / 11), with the axis still in the plane of o and the face axis.
  const Eigen::Vector3d t = level_onto_faces(o, face, n, 0.05, 0.11, 0.01) * o;
  EXPECT_NEAR(std::asin(t.z()), std::asin(0.03 / 0.11), 1e-12);
  EXPECT_NEAR(t.x(), 0, 1e-12);
  EXPECT_GT(t.y(), 0);
  EXPECT_NEAR(t.norm(), 1, 1e-12);
  // 6 cm apart they rise 3 cm: they fit, no tilt.
  EXPECT_TRUE(level_onto_faces(o, face, n, 0.05, 0.06, 0.01)
                  .isApprox(Eigen::Quaterniond::Identity(), 1e-12));
  // Falling the other way, the tilt is the mirror image; a box lower than two insets: level.
  const Eigen::Vector3d down(0, std::cos(M_PI / 6), -std::sin(M_PI / 6));
  EXPECT_NEAR((level_onto_faces(down, face, n, 0.05, 0.11, 0.01) * down).z(), -0.03 / 0.11, 1e-12);
  EXPECT_NEAR((level_onto_faces(o, -face, n, 0.015, 0.11, 0.01) * o).z(), 0, 1e-12);
}

TEST(Reach, TheOpenGripClearsTheObjectAtTheEndOfTheReach) {
  // At the end of the reach (s_pre) no digit tip of a pinch or power grip is inside the cube,
  // and the pinch's thumb and index tips lie on either side of its centre.
  const ObjectShape shape(box_body(0.05));
  const Pose X_WO{{0.45, 0, 0.425}, {1, 0, 0, 0}};
  for (const char* name : {"pinch", "power"}) {
    const GraspType type = *find_grasp_type(name);
    const GripGeometry grip(hand::HandDimensions{}, type);
    const GraspTarget g =
        grasp_target(grip, shape, X_WO, Approach::kAbove, {1, 0, 0}, false, false, {0, 0, 0}, 0.01);
    // w + margin, the aperture the hand closes from (a box's MGA is at least that).
    EXPECT_NEAR(grip.aperture_m(g.s_pre), g.width_m + 0.01, 1e-9) << name;
    EXPECT_GE(g.s_pre, g.s_mga) << name;
    EXPECT_GE(g.s_pre, 0);
    hand::HandModel model;
    const devices::JointAngles q =
        path_posture(type, {g.s_pre, g.s_pre, g.s_pre, g.s_pre, g.s_pre});
    std::array<double, hand::HandModel::kJoints> qm{};
    for (int i = 0; i < hand::HandModel::kJoints; ++i) qm[i] = q[model.joints()[i].glove];
    model.set_state(qm);
    for (int f = 0; f < 2; ++f) {
      const Vec3 p = transform(g.X_WH, model.fingertip(f));
      const double inside =
          std::max({std::abs(p[0] - 0.45), std::abs(p[1]), std::abs(p[2] - 0.425)});
      EXPECT_GT(inside, 0.025) << name << " digit " << f;
    }
  }
}

TEST(Reach, ATraysGripGoesClearOfTheBoxOnItWithTheDigitsAcrossIt) {
  // The tray of schedules/users/scenes/tray_carry.yaml with its box, the hand where that scene
  // puts it: the grip centre at the preshape goes to the free end nearest the hand, the thumb
  // and index tips there on either side of the tray at the same distance along it.
  physics::Body tray_body = box_body(0.05), box = box_body(0.04);
  tray_body.shape.size_m = {0.14, 0.10, 0.05};
  const ObjectShape tray(tray_body), cube(box);
  const Pose X_WO{{0.45, -0.05, 0.425}, {1, 0, 0, 0}};
  SiteContext ctx;
  ctx.digit_radius_m = 0.011;
  ctx.clear_of.push_back({&cube, {{0.45, -0.05, 0.47}, {1, 0, 0, 0}}});
  const GraspType type = *find_grasp_type("power");
  const GripGeometry grip(hand::HandDimensions{}, type);
  const Eigen::Vector3d r =
      Eigen::Vector3d(0.45, -0.05, 0.425) - Eigen::Vector3d(0.20, -0.12, 0.55);
  const GraspTarget g =
      grasp_target(grip, tray, X_WO, Approach::kAbove, r, false, false, {0, 0, 0}, 0.01, ctx);
  const Vec3 centre = transform(g.X_WH, to_vec3(grip.centre_H(g.s_pre)));
  // Between the tray's near end (0.38 m) and the box's near side (0.43 m), a digit radius
  // clear of each: the middle of [0.391, 0.419].
  EXPECT_NEAR(centre[0], 0.405, 1e-9);
  EXPECT_NEAR(centre[1], -0.05, 1e-9);
  EXPECT_NEAR(centre[2], 0.425, 1e-9);
  hand::HandModel model;
  model.set_state(
      model_angles(model, path_posture(type, {g.s_pre, g.s_pre, g.s_pre, g.s_pre, g.s_pre})));
  const Vec3 thumb = transform(g.X_WH, model.fingertip(0)),
             index = transform(g.X_WH, model.fingertip(1));
  // The opposition axis at the preshape across the tray: turned for the path value of the
  // face's 10 cm, while the preshape is for the 11 cm of the tilted axis (within 1 mm).
  EXPECT_NEAR(thumb[0], index[0], 1e-3);
  EXPECT_GT(thumb[1], 0.0);    // the thumb beyond the tray's +y side (y = 0) ...
  EXPECT_LT(index[1], -0.10);  // ... the index beyond its −y side
  // Without the box named the grip stays at the centre.
  const GraspTarget c =
      grasp_target(grip, tray, X_WO, Approach::kAbove, r, false, false, {0, 0, 0}, 0.01);
  EXPECT_NEAR(transform(c.X_WH, to_vec3(grip.centre_H(c.s_pre)))[0], 0.45, 1e-9);
}

TEST(Reach, AHandFromAboveWithdrawsUntilItsOpenTipsClearAHeight) {
  const GripGeometry grip(hand::HandDimensions{}, *find_grasp_type("power"));
  const Eigen::Quaterniond down = neutral_orientation(Approach::kAbove, {1, 0, 0}, false);
  const Pose low{{0.4, 0, 0.5}, to_quat(down)};
  // The open hand's lower tip (the thumb's: the opposition axis rises toward the index).
  auto lowest = [&](const Pose& X) {
    const Eigen::Quaterniond R = to_eigen(X.q);
    double z = 1e300;
    for (const double side : {-0.5, 0.5})
      z = std::min(z, (to_eigen(X.p_m) +
                       R * (grip.centre_H(0) + side * grip.aperture_m(0) * grip.opposition_H(0)))
                          .z());
    return z;
  };
  const double below = lowest(low);
  ASSERT_LT(below, 0.5);  // the tips hang below the wrist
  // Tips 3 cm too low: the hand rises straight up by 3 cm (palm down, its normal is +z).
  const Pose up = clear_above(low, grip, below + 0.03);
  EXPECT_NEAR(up.p_m[2], 0.53, 1e-12);
  EXPECT_NEAR(up.p_m[0], 0.4, 1e-12);
  EXPECT_NEAR(up.p_m[1], 0, 1e-12);
  EXPECT_NEAR(lowest(up), below + 0.03, 1e-12);
  // Already clear: unchanged.
  EXPECT_EQ(clear_above(low, grip, below - 0.01).p_m, low.p_m);
  // From the side (the palm's normal horizontal): unchanged however low the tips are.
  const Pose side{{0.4, 0, 0.5}, to_quat(neutral_orientation(Approach::kSide, {1, 0, 0}, false))};
  EXPECT_EQ(clear_above(side, grip, 1.0).p_m, side.p_m);
}

TEST(Reach, TheLaunchDirectionHitsTheTarget) {
  const Eigen::Vector3d from(0, 0, 1), to(2, 0, 0.5);
  const double v = 5, g = 9.81;
  const Eigen::Vector3d u = launch_direction(from, to, v, g);
  EXPECT_NEAR(u.norm(), 1, 1e-12);
  const double t = 2 / (v * u.x());  // time to cover the horizontal distance
  EXPECT_NEAR(from.z() + v * u.z() * t - 0.5 * g * t * t, 0.5, 1e-9);
  // Too slow to get there: 45 degrees.
  EXPECT_NEAR(launch_direction(from, Eigen::Vector3d(20, 0, 1), 1, g).z(), std::sqrt(0.5), 1e-12);
}

}  // namespace
}  // namespace tactus::users
