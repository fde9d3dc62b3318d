// grasp/contact_patch.h: a soft fingertip on a box's edge pushes on both faces. The cases are
// the geometry of a failed pick-up (users/cube_table_sim.yaml, a dev seed): a thumb resting on
// the top edge of a 5 cm cube with the capsule's normal 41° from the grip line, and an index
// finger on the opposite face; the closure answers are worked out by hand below.
#include "components/grasp/contact_patch.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tactus::grasp {
namespace {

physics::Body cube(double size_m) {
  physics::Body b;
  b.shape.kind = physics::Shape::kBox;
  b.shape.size_m = {size_m, size_m, size_m};
  return b;
}

GraspContact contact(Vec3 p_m, Vec3 n, double mu, double torsion_m) {
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  return {p_m, {n[0] / len, n[1] / len, n[2] / len}, mu, {}, torsion_m};
}

// patch_contacts into an empty list.
std::vector<GraspContact> patch(const GraspContact& c, const physics::Body& body,
                                const physics::BodyState& state, double radius_m) {
  std::vector<GraspContact> out;
  patch_contacts(c, body, state, radius_m, out);
  return out;
}

bool closed(const std::vector<GraspContact>& contacts, const physics::BodyState& s) {
  return force_closure(edge_wrenches(contacts, {s.p_m, 0.5 * std::sqrt(3.0) * 0.05}, 8));
}

TEST(ContactPatch, AnEdgeContactPushesOnBothFacesItsPatchTouches) {
  const physics::BodyState at{{0.45, 0, 0.425}, {1, 0, 0, 0}, {}, {}};
  // On the edge between the top (z = +25 mm) and the +y face, the capsule's normal between them.
  const GraspContact thumb = contact({0.44, 0.025, 0.45}, {0, -0.65, -0.75}, 0.5, 0.003);
  const auto got = patch(thumb, cube(0.05), at, 0.005);
  ASSERT_EQ(got.size(), 3u);  // the contact itself, then the faces in axis order: +y, top
  EXPECT_EQ(got[0].n, thumb.n);
  EXPECT_EQ(got[1].n, (Vec3{0, -1, 0}));
  EXPECT_EQ(got[2].n, (Vec3{0, 0, -1}));
  for (const GraspContact& c : got) {
    EXPECT_DOUBLE_EQ(c.mu, 0.5);
    EXPECT_DOUBLE_EQ(c.torsion_m, 0.003);
  }
  EXPECT_NEAR(got[1].p_m[1], 0.025, 1e-15);
  EXPECT_NEAR(got[2].p_m[2], 0.45, 1e-15);
}

TEST(ContactPatch, TheThumbOnTheEdgeClosesTheGraspOnlyWithItsPatch) {
  const physics::BodyState at{{0.45, 0, 0.425}, {1, 0, 0, 0}, {}, {}};
  const GraspContact thumb = contact({0.44, 0.025, 0.45}, {0, -0.65, -0.75}, 0.5, 0.003);
  const GraspContact index = contact({0.45, -0.025, 0.438}, {0, 1, 0}, 0.5, 0.003);
  // Point contacts: the line from the index to the thumb makes 41° with the thumb's normal,
  // outside its friction cone (atan 0.5 = 26.6°): no closure.
  EXPECT_FALSE(closed({thumb, index}, at));
  // With the patch the thumb also pushes along −y, straight against the index (two soft
  // fingers facing each other within their cones: closed).
  std::vector<GraspContact> patched = patch(thumb, cube(0.05), at, 0.005);
  patched.push_back(index);
  EXPECT_TRUE(closed(patched, at));
}

TEST(ContactPatch, OneFingertipOnACornerIsNeverClosed) {
  // Every force the corner's three faces and the contact can push with points into the box's
  // octant there (their cones' edges all have a positive part along the corner's inward
  // diagonal): the box can always be pulled away along the outward diagonal.
  const physics::BodyState at{{0.45, -0.1, 0.425}, {1, 0, 0, 0}, {}, {}};
  const GraspContact thumb = contact({0.425, -0.075, 0.45}, {1, -1, -1}, 0.5, 0.003);
  const auto patched = patch(thumb, cube(0.05), at, 0.005);
  ASSERT_EQ(patched.size(), 4u);
  EXPECT_FALSE(closed(patched, at));
}

TEST(ContactPatch, AFaceContactOrOneBeyondTheRadiusIsUnchanged) {
  const physics::BodyState at{{0, 0, 0}, {1, 0, 0, 0}, {}, {}};
  // The middle of the +x face, and 6 mm from the edge with a 5 mm patch.
  for (const Vec3& p : {Vec3{0.025, 0, 0}, Vec3{0.025, 0.019, 0}}) {
    const GraspContact c = contact(p, {-1, 0, 0}, 0.5, 0);
    const auto got = patch(c, cube(0.05), at, 0.005);
    ASSERT_EQ(got.size(), 1u) << p[1];
    EXPECT_EQ(got[0].n, c.n);
  }
  // A corner touches three faces; a radius of 0 or a shape other than a box touches none.
  const GraspContact corner = contact({0.025, 0.025, 0.025}, {-1, -1, -1}, 0.5, 0);
  EXPECT_EQ(patch(corner, cube(0.05), at, 0.005).size(), 4u);
  EXPECT_EQ(patch(corner, cube(0.05), at, 0).size(), 1u);
  physics::Body ball;
  ball.shape.kind = physics::Shape::kSphere;
  ball.shape.radius_m = 0.025;
  EXPECT_EQ(patch(corner, ball, at, 0.005).size(), 1u);
}

TEST(ContactPatch, ItAppendsAndKeepsWhatTheListHeld) {
  const physics::BodyState at{{0, 0, 0}, {1, 0, 0, 0}, {}, {}};
  const GraspContact before = contact({0, 0, 0.025}, {0, 0, -1}, 0.5, 0);
  std::vector<GraspContact> list{before};
  patch_contacts(contact({0.025, 0.025, 0}, {-1, -1, 0}, 0.5, 0), cube(0.05), at, 0.005, list);
  ASSERT_EQ(list.size(), 4u);  // the one before, the edge contact and its two faces
  EXPECT_EQ(list[0].p_m, before.p_m);
  EXPECT_EQ(list[0].n, before.n);
  // A face contact adds itself only, to the end.
  patch_contacts(before, cube(0.05), at, 0.005, list);
  ASSERT_EQ(list.size(), 5u);
  EXPECT_EQ(list[4].n, before.n);
}

TEST(ContactPatch, TheFacesTurnWithTheBox) {
  // The cube turned 90° about z: its +x face now faces +y, so the edge between the top and +y
  // in W is still found, with normals in W.
  const double h = std::sqrt(0.5);
  const physics::BodyState at{{0, 0, 0}, {h, 0, 0, h}, {}, {}};
  const auto got = patch(contact({0, 0.025, 0.025}, {0, -1, -1}, 0.5, 0), cube(0.05), at, 0.005);
  ASSERT_EQ(got.size(), 3u);
  EXPECT_NEAR(got[1].n[1], -1, 1e-12);
  EXPECT_NEAR(got[2].n[2], -1, 1e-12);
}

}  // namespace
}  // namespace tactus::grasp
