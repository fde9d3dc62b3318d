// Where a virtual user grips (models/users/grip_site.h): a box's grip clear of a body on it, a
// mesh's at its graspable section, and the turn onto an axis.
#include "models/users/grip_site.h"

#include <cmath>

#include <gtest/gtest.h>

#include "models/users/reach.h"

namespace tactus::users {
namespace {

physics::Body box_body(double x, double y, double z) {
  physics::Body b;
  b.name = "box";
  b.shape.kind = physics::Shape::kBox;
  b.shape.size_m = {x, y, z};
  return b;
}

const Quat kI{1, 0, 0, 0};

// A 14 x 10 x 5 cm tray at the origin with a 4 cm box on its centre; the hand comes from −x,
// from above, the digits opposing across the tray's 10 cm (y).
struct Tray {
  ObjectShape tray{box_body(0.14, 0.10, 0.05)}, box{box_body(0.04, 0.04, 0.04)};
  Pose X_WT{{0, 0, 0}, kI};
  SiteContext ctx;
  Tray() {
    ctx.digit_radius_m = 0.01;
    ctx.clear_of.push_back({&box, {{0, 0, 0.045}, kI}});
  }
  Eigen::Vector3d site(const Eigen::Vector3d& hand, bool* found = nullptr) const {
    return box_site(tray, X_WT, Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitZ(), hand, ctx,
                    found);
  }
};

TEST(GripSite, ABoxWithABodyOnItsCentreIsGrippedAtTheFreeEndNearestTheHand) {
  Tray t;
  bool found = false;
  const Eigen::Vector3d s = t.site({-0.3, 0.05, 0.2}, &found);
  EXPECT_TRUE(found);
  // The hand must be a digit radius beyond the box (x < −0.02 − 0.01) and the digits a radius
  // inside the tray's end (x > −0.07 + 0.01): the middle of that stretch.
  EXPECT_NEAR(s.x(), -0.045, 1e-12);
  EXPECT_NEAR(s.y(), 0, 1e-12);
  EXPECT_NEAR(s.z(), 0, 1e-12);
  EXPECT_GT(s.x() - t.ctx.digit_radius_m, -0.07);  // the digits still on the tray
  // From the other side: the other end.
  EXPECT_NEAR(t.site({0.4, -0.1, 0.2}).x(), 0.045, 1e-12);
}

TEST(GripSite, OnlyBodiesTouchingTheApproachedSideMoveTheGrip) {
  Tray t;
  const Eigen::Vector3d hand(-0.3, 0, 0.2);
  t.ctx.clear_of[0].X_WB.p_m = {0, 0, 0.06};  // 1.5 cm above the tray: not touching
  EXPECT_TRUE(t.site(hand).isApprox(Eigen::Vector3d::Zero()));
  t.ctx.clear_of[0].X_WB.p_m = {0, 0, -0.045};  // under it (a table): the far side
  EXPECT_TRUE(t.site(hand).isApprox(Eigen::Vector3d::Zero()));
  t.ctx.clear_of[0].X_WB.p_m = {0.05, 0, 0.045};  // on its far end: the centre is clear
  EXPECT_TRUE(t.site(hand).isApprox(Eigen::Vector3d::Zero()));
  t.ctx.clear_of.clear();  // nothing named: the centre of mass
  EXPECT_TRUE(t.site(hand).isApprox(Eigen::Vector3d::Zero()));
}

TEST(GripSite, ABoxCoveredToItsEndsKeepsTheCentre) {
  Tray t;
  const ObjectShape lid(box_body(0.13, 0.10, 0.01));
  t.ctx.clear_of = {{&lid, {{0, 0, 0.03}, kI}}};
  bool found = true;
  EXPECT_TRUE(t.site({-0.3, 0, 0.2}, &found).isApprox(Eigen::Vector3d::Zero()));
  EXPECT_FALSE(found);
}

TEST(GripSite, TouchingIsOverlapAlongTheObjectsAxes) {
  const ObjectShape a(box_body(0.1, 0.1, 0.1)), b(box_body(0.02, 0.02, 0.02));
  const Pose X_A{{0, 0, 0}, kI};
  EXPECT_TRUE(touches(a, X_A, b, {{0.06, 0, 0}, kI}, 0));       // faces meet
  EXPECT_TRUE(touches(a, X_A, b, {{0.064, 0, 0}, kI}, 0.005));  // 4 mm apart, 5 mm tolerance
  EXPECT_FALSE(touches(a, X_A, b, {{0.064, 0, 0}, kI}, 0.003));
  EXPECT_FALSE(touches(a, X_A, b, {{0, 0.2, 0}, kI}, 0.005));
}

TEST(GripSite, TheTurnBringsTheAxisOntoTheNearerSign) {
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ(), o = Eigen::Vector3d::UnitX();
  // An axis at 150°: its negative, at −30°, is nearer.
  const Eigen::Vector3d axis(std::cos(2.618), std::sin(2.618), 0.3);
  const Eigen::Quaterniond q = turn_onto(up, o, axis);
  EXPECT_NEAR(Eigen::AngleAxisd(q).angle() * Eigen::AngleAxisd(q).axis().z(), 2.618 - M_PI, 1e-12);
  EXPECT_TRUE(turn_onto(up, up, axis).isApprox(Eigen::Quaterniond::Identity()));
}

// A closed box of triangles from lo to hi, appended to m.
void add_box(geometry::TriMesh& m, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const uint32_t b = static_cast<uint32_t>(m.vertices.size());
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back(
        {i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z()});
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    m.triangles.push_back({b + f[0], b + f[1], b + f[2]});
    m.triangles.push_back({b + f[0], b + f[2], b + f[3]});
  }
}

TEST(GripSite, AMeshIsGrippedAcrossItsNarrowSection) {
  // A dumbbell lying on the table (z = 0): two end blocks 4 cm long, 14 cm wide and 10 cm tall
  // (too wide for the hand) joined by a bar 8 cm long, 6 cm wide and 8 cm tall (the pinch's
  // thumb–index axis rises about 30° across it). Lengthwise it is 16 cm. The only section that fits
  // a pinch (53 mm to 138 mm open, the MGA 20 mm + 0.8 w wider than w: w ≤ 10 cm) with opposed
  // sides is across the bar.
  physics::Body b;
  b.name = "dumbbell";
  b.is_static = true;  // its mesh frame is then its centre (as the site rule sees it)
  b.shape.kind = physics::Shape::kMesh;
  add_box(b.shape.mesh, {-0.08, -0.07, 0}, {-0.04, 0.07, 0.10});
  add_box(b.shape.mesh, {-0.04, -0.03, 0}, {0.04, 0.03, 0.08});
  add_box(b.shape.mesh, {0.04, -0.07, 0}, {0.08, 0.07, 0.10});
  const ObjectShape shape(b);
  const GripGeometry grip(hand::HandDimensions{}, *find_grasp_type("pinch"));
  const Eigen::Quaterniond R0 = neutral_orientation(Approach::kAbove, {1, 0, 0}, false);
  SiteContext ctx;
  ctx.digit_radius_m = 0.01;
  ctx.mu = 1.0;  // the friction cone (45°) holds the pinch's rising axis
  const std::optional<MeshSite> s = mesh_site(shape, {{0, 0, 0}, kI}, grip, R0, 0.01, ctx);
  ASSERT_TRUE(s.has_value());
  // On the bar, a digit radius clear of the blocks, within its height.
  EXPECT_LE(std::abs(s->centre_W.x()), 0.04 - ctx.digit_radius_m);
  EXPECT_NEAR(s->centre_W.y(), 0, 1e-9);
  EXPECT_GT(s->centre_W.z(), 0.01);
  EXPECT_LT(s->centre_W.z(), 0.08);
  // Across it: the width from 6 cm (square across) to 6 cm / cos(atan μ) at the cone's edge.
  EXPECT_GE(s->width_m, 0.06 - 1e-9);
  EXPECT_LE(s->width_m, 0.06 / std::cos(std::atan(1.0)) + 1e-9);
  EXPECT_LE(std::abs(s->axis_W.x()), std::sin(std::atan(1.0)) + 1e-9);
  EXPECT_NEAR(s->axis_W.z(), 0, 1e-12);  // the line's heading is horizontal
  // Turned on its end (the bar upright, an end block on top) the bar is under the top block:
  // the digits coming down would land on it, and every line across a block's corner meets one
  // face at 45° or more, outside a 26.6° cone (μ 0.5): no site fits.
  ctx.mu = 0.5;
  physics::Body upright = b;
  upright.shape.mesh = {};
  add_box(upright.shape.mesh, {-0.07, -0.07, 0}, {0.07, 0.07, 0.04});
  add_box(upright.shape.mesh, {-0.03, -0.03, 0.04}, {0.03, 0.03, 0.12});
  add_box(upright.shape.mesh, {-0.07, -0.07, 0.12}, {0.07, 0.07, 0.16});
  EXPECT_FALSE(mesh_site(ObjectShape(upright), {{0, 0, 0}, kI}, grip, R0, 0.01, ctx));
}

TEST(GripSite, AnObjectsHeadingIsThatOfItsMostNearlyHorizontalAxis) {
  const double yaw = 0.3;
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(heading_rad(Eigen::Quaterniond::Identity()), 0, 1e-15);
  EXPECT_NEAR(heading_rad(turn), yaw, 1e-12);
  // On its side (the bunny's mesh is rolled 90° about x): x is still the horizontal axis.
  const Eigen::Quaterniond rolled(Eigen::AngleAxisd(1.5708, Eigen::Vector3d::UnitX()));
  EXPECT_NEAR(heading_rad(turn * rolled), yaw, 1e-12);
  // Pitched 80° about y (x nearly vertical): its y axis, at 90° from x.
  const Eigen::Quaterniond pitched(Eigen::AngleAxisd(1.4, Eigen::Vector3d::UnitY()));
  EXPECT_NEAR(heading_rad(turn * pitched), yaw + 1.5707963267948966, 1e-12);
}

TEST(GripSite, AMeshTurnedOnTheTableIsGrippedAtTheSamePlaceInItsFrame) {
  // The dumbbell of the test above, but with a bar off its middle (so the site is not on an
  // axis of symmetry), moved and turned 17° about the vertical: the site moves with it.
  physics::Body b;
  b.name = "dumbbell";
  b.is_static = true;
  b.shape.kind = physics::Shape::kMesh;
  add_box(b.shape.mesh, {-0.08, -0.07, 0}, {-0.04, 0.07, 0.10});
  add_box(b.shape.mesh, {-0.04, -0.01, 0}, {0.04, 0.05, 0.08});
  add_box(b.shape.mesh, {0.04, -0.07, 0}, {0.08, 0.07, 0.10});
  const ObjectShape shape(b);
  const GripGeometry grip(hand::HandDimensions{}, *find_grasp_type("pinch"));
  const Eigen::Quaterniond R0 = neutral_orientation(Approach::kAbove, {1, 0, 0}, false);
  SiteContext ctx;
  ctx.mu = 1.0;
  const std::optional<MeshSite> s0 = mesh_site(shape, {{0, 0, 0}, kI}, grip, R0, 0.01, ctx);
  const Eigen::Quaterniond q(
      Eigen::AngleAxisd(17 * 3.14159265358979 / 180, Eigen::Vector3d::UnitZ()));
  const Eigen::Vector3d p(0.3, -0.1, 0);
  const std::optional<MeshSite> s1 =
      mesh_site(shape, {to_vec3(p), to_quat(q)}, grip, R0, 0.01, ctx);
  ASSERT_TRUE(s0 && s1);
  EXPECT_LT((q.conjugate() * (s1->centre_W - p) - s0->centre_W).norm(), 1e-9)
      << s0->centre_W.transpose() << " / " << (q.conjugate() * (s1->centre_W - p)).transpose();
  EXPECT_NEAR(s1->width_m, s0->width_m, 1e-9);
  EXPECT_NEAR(std::abs((q * s0->axis_W).dot(s1->axis_W)), 1, 1e-9);
}

}  // namespace
}  // namespace tactus::users
