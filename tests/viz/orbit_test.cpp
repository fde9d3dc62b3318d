// The window's camera controls (viz/orbit.h) against geometry: what orbit, pan and zoom keep,
// where they put the eye, and that dragging back returns to the start.
#include <cmath>

#include <gtest/gtest.h>

#include "viz/orbit.h"

namespace tactus::viz {
namespace {

const double kPi = std::acos(-1.0);
constexpr double kTol = 1e-12;  // metres, for cameras a few metres across

Vec3 sub(const Vec3& a, const Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
Vec3 unit(const Vec3& a) {
  const double n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  return {a[0] / n, a[1] / n, a[2] / n};
}
void expect_near(const Vec3& a, const Vec3& b, double tol) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], b[k], tol) << "component " << k;
}
Vec3 direction(const Camera& c) {
  return unit(sub(c.target_m, c.eye_m));
}

// A camera that is not axis-aligned: eye above and to the side, up not normalised.
Camera oblique() {
  Camera c;
  c.eye_m = {1.3, -2.1, 1.7};
  c.target_m = {0.2, 0.4, 0.3};
  c.up = {0, 0, 2.5};
  c.fov_y_deg = 40;
  return c;
}

TEST(Orbit, KeepsTargetDistanceAndUp) {
  const Camera c = oblique();
  for (const double az : {0.3, -1.2, 2.9})
    for (const double el : {0.2, -0.4, 0.0}) {
      const Camera r = orbit(c, az, el);
      expect_near(r.target_m, c.target_m, 0);
      EXPECT_NEAR(r.distance_m(), c.distance_m(), kTol);
      expect_near(r.up, c.up, 0);
      EXPECT_NEAR(elevation_rad(r), elevation_rad(c) + el, kTol);
    }
}

TEST(Orbit, TurnsAboutTheUpAxisThenRaisesTheEye) {
  Camera c;
  c.eye_m = {3, 1, 5};  // 2 m from the target along +x, at its height
  c.target_m = {1, 1, 5};
  c.up = {0, 0, 1};
  // A quarter turn counter-clockwise seen from above takes +x to +y.
  expect_near(orbit(c, kPi / 2, 0).eye_m, {1, 3, 5}, kTol);
  // Raising by 0.3 rad: the eye on a circle of radius 2 in the x-z plane.
  expect_near(orbit(c, 0, 0.3).eye_m, {1 + 2 * std::cos(0.3), 1, 5 + 2 * std::sin(0.3)}, kTol);
  // Another up axis: about +y, the eye at +z goes to +x with a quarter turn.
  Camera y = c;
  y.up = {0, 1, 0};
  y.eye_m = {1, 1, 7};
  expect_near(orbit(y, kPi / 2, 0).eye_m, {3, 1, 5}, kTol);
}

TEST(Orbit, ElevationIsClampedShortOfThePoles) {
  const Camera c = oblique();
  EXPECT_NEAR(elevation_rad(orbit(c, 0, 10)), kMaxElevation_rad, kTol);
  EXPECT_NEAR(elevation_rad(orbit(c, 0, -10)), -kMaxElevation_rad, kTol);
  EXPECT_NEAR(kMaxElevation_rad, 85 * kPi / 180, 1e-15);
  // Clamped, the eye is still 5 degrees from the up axis through the target: a valid view.
  const Vec3 u = unit(c.up), to_eye = unit(sub(orbit(c, 0.5, 10).eye_m, c.target_m));
  EXPECT_NEAR(u[0] * to_eye[0] + u[1] * to_eye[1] + u[2] * to_eye[2], std::cos(5 * kPi / 180),
              kTol);
  // A camera looking straight down (elevation 90 degrees) can still orbit: it comes down.
  Camera top = c;
  top.eye_m = {0.2, 0.4, 3.3};
  EXPECT_NEAR(elevation_rad(orbit(top, 0.1, 0)), kMaxElevation_rad, kTol);
  EXPECT_NEAR(orbit(top, 0.1, 0).distance_m(), 3.0, kTol);
}

TEST(Pan, ThePointUnderTheCursorFollowsIt) {
  const Camera c = oblique();
  const int w = 1280, h = 720;
  const double dx = 37, dy = -21;
  const Camera r = pan(c, dx, dy, h);
  // The old target was at the image centre; it is now (dx, dy) pixels away.
  const auto p = project(r, w, h, c.target_m);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR((*p)[0], w / 2.0 + dx, 1e-9);
  EXPECT_NEAR((*p)[1], h / 2.0 + dy, 1e-9);
  // So does any other point at the target's depth, e.g. 0.1 m to its right.
  const Vec3 f = direction(c);
  const Vec3 right = unit({f[1] * c.up[2] - f[2] * c.up[1], f[2] * c.up[0] - f[0] * c.up[2],
                           f[0] * c.up[1] - f[1] * c.up[0]});
  const Vec3 off = {c.target_m[0] + 0.1 * right[0], c.target_m[1] + 0.1 * right[1],
                    c.target_m[2] + 0.1 * right[2]};
  const auto before = project(c, w, h, off), after = project(r, w, h, off);
  ASSERT_TRUE(before && after);
  EXPECT_NEAR((*after)[0] - (*before)[0], dx, 1e-9);
  EXPECT_NEAR((*after)[1] - (*before)[1], dy, 1e-9);
}

TEST(Pan, KeepsTheViewDirectionAndDistance) {
  const Camera c = oblique();
  const Camera r = pan(c, -120, 45, 600);
  expect_near(direction(r), direction(c), kTol);
  EXPECT_NEAR(r.distance_m(), c.distance_m(), kTol);
  // Eye and target moved by the same vector, perpendicular to the view direction.
  const Vec3 de = sub(r.eye_m, c.eye_m), dt = sub(r.target_m, c.target_m), f = direction(c);
  expect_near(de, dt, kTol);
  EXPECT_NEAR(de[0] * f[0] + de[1] * f[1] + de[2] * f[2], 0, kTol);
}

TEST(Zoom, ScalesTheDistanceGeometricallyAndKeepsDirectionAndTarget) {
  const Camera c = oblique();
  const Camera in = zoom(c, 3);
  EXPECT_NEAR(in.distance_m(), c.distance_m() * 0.9 * 0.9 * 0.9, kTol);
  expect_near(in.target_m, c.target_m, 0);
  expect_near(direction(in), direction(c), kTol);
  EXPECT_NEAR(zoom(c, -2).distance_m(), c.distance_m() / 0.81, kTol);
  EXPECT_NEAR(zoom(c, 500).distance_m(), kMinDistance_m, kTol);
  EXPECT_NEAR(zoom(c, -500).distance_m(), kMaxDistance_m, 1e-9);
  expect_near(direction(zoom(c, 500)), direction(c), kTol);
}

TEST(MouseCamera, DraggingBackReturnsToTheStart) {
  const Camera c = oblique();
  MouseCamera m(c);
  m.press(Drag::kOrbit, 400, 300);
  m.move(470, 260, 720);
  m.move(350, 380, 720);
  m.move(400, 300, 720);
  m.release();
  expect_near(m.camera().eye_m, c.eye_m, kTol);
  expect_near(m.camera().target_m, c.target_m, kTol);
  m.press(Drag::kPan, 10, 10);
  m.move(200, 90, 720);
  m.move(10, 10, 720);
  m.release();
  expect_near(m.camera().eye_m, c.eye_m, kTol);
  expect_near(m.camera().target_m, c.target_m, kTol);
  m.scroll(4);
  m.scroll(-1.5);
  m.scroll(-2.5);
  expect_near(m.camera().eye_m, c.eye_m, kTol);
  // A move without a pressed button changes nothing.
  const Camera before = m.camera();
  m.move(900, 700, 720);
  expect_near(m.camera().eye_m, before.eye_m, 0);
}

TEST(MouseCamera, ADragTurnsTheSceneWithTheCursor) {
  Camera c;
  c.eye_m = {0, -2, 0};  // in front of the target, looking along +y; the image's right is +x
  c.target_m = {0, 0, 0};
  MouseCamera m(c);
  m.press(Drag::kOrbit, 100, 100);
  m.move(120, 100, 720);  // 20 px right: 0.1 rad less azimuth, the eye goes to -x
  expect_near(m.camera().eye_m, {-2 * std::sin(0.1), -2 * std::cos(0.1), 0}, kTol);
  m.move(120, 140, 720);  // 40 px down: the eye rises by 0.2 rad
  EXPECT_NEAR(elevation_rad(m.camera()), 0.2, kTol);
  m.release();
  // A pan to the right moves the camera to the left (-x).
  m.set_camera(c);
  m.press(Drag::kPan, 0, 0);
  m.move(10, 0, 720);
  EXPECT_LT(m.camera().eye_m[0], 0);
  EXPECT_NEAR(m.camera().eye_m[1], -2, kTol);
}

TEST(Translate, MovesEyeAndTargetTogether) {
  const Camera r = translate(oblique(), {0.5, -1, 2});
  expect_near(r.eye_m, {1.8, -3.1, 3.7}, kTol);
  expect_near(r.target_m, {0.7, -0.6, 2.3}, kTol);
}

}  // namespace
}  // namespace tactus::viz
