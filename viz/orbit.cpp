#include "viz/orbit.h"

#include <algorithm>
#include <cmath>

namespace tactus::viz {

namespace {

Vec3 add(const Vec3& a, const Vec3& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
Vec3 sub(const Vec3& a, const Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
Vec3 scale(const Vec3& a, double s) {
  return {a[0] * s, a[1] * s, a[2] * s};
}
double dot(const Vec3& a, const Vec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3 normalized(const Vec3& a) {
  const double n = std::sqrt(dot(a, a));
  return n > 0 ? scale(a, 1 / n) : Vec3{0, 0, 0};
}
// A unit vector perpendicular to unit `u`.
Vec3 perpendicular(const Vec3& u) {
  return normalized(cross(u, std::abs(u[2]) < 0.9 ? Vec3{0, 0, 1} : Vec3{1, 0, 0}));
}
Vec3 unit_up(const Camera& c) {
  const Vec3 u = normalized(c.up);
  return dot(u, u) > 0 ? u : Vec3{0, 0, 1};
}

}  // namespace

double elevation_rad(const Camera& c) {
  const double d = c.distance_m();
  if (d == 0) return 0;
  return std::asin(std::clamp(dot(sub(c.eye_m, c.target_m), unit_up(c)) / d, -1.0, 1.0));
}

Camera orbit(const Camera& c, double d_azimuth_rad, double d_elevation_rad) {
  const double d = c.distance_m();
  if (d == 0) return c;
  const Vec3 u = unit_up(c);
  const Vec3 offset = sub(c.eye_m, c.target_m);
  Vec3 h = normalized(sub(offset, scale(u, dot(offset, u))));  // horizontal direction of eye
  if (dot(h, h) == 0) h = perpendicular(u);
  // Rotating h about u (it is perpendicular to u, so Rodrigues' formula has two terms).
  h = add(scale(h, std::cos(d_azimuth_rad)), scale(cross(u, h), std::sin(d_azimuth_rad)));
  const double el =
      std::clamp(elevation_rad(c) + d_elevation_rad, -kMaxElevation_rad, kMaxElevation_rad);
  Camera r = c;
  r.eye_m = add(c.target_m, scale(add(scale(h, std::cos(el)), scale(u, std::sin(el))), d));
  return r;
}

Camera pan(const Camera& c, double dx_px, double dy_px, int height_px) {
  const double d = c.distance_m();
  if (d == 0 || height_px <= 0) return c;
  // The image's right and up directions, as view_matrix() builds them.
  const Vec3 f = normalized(sub(c.target_m, c.eye_m));
  Vec3 right = normalized(cross(f, c.up));
  if (dot(right, right) == 0)
    right = normalized(cross(f, std::abs(f[2]) < 0.9 ? Vec3{0, 0, 1} : Vec3{0, 1, 0}));
  const Vec3 image_up = cross(right, f);
  const double pi = std::acos(-1.0);
  const double m_per_px = 2 * d * std::tan(c.fov_y_deg * pi / 360) / height_px;
  // The cursor moving right carries the scene right: the camera moves left (and likewise up).
  return translate(c, add(scale(right, -dx_px * m_per_px), scale(image_up, dy_px * m_per_px)));
}

Camera zoom(const Camera& c, double steps) {
  const double d = c.distance_m();
  if (d == 0) return c;
  const double to_m = std::clamp(d * std::pow(kZoomPerStep, steps), kMinDistance_m, kMaxDistance_m);
  Camera r = c;
  r.eye_m = add(c.target_m, scale(sub(c.eye_m, c.target_m), to_m / d));
  return r;
}

Camera translate(const Camera& c, const Vec3& d_m) {
  Camera r = c;
  r.eye_m = add(c.eye_m, d_m);
  r.target_m = add(c.target_m, d_m);
  return r;
}

void MouseCamera::press(Drag drag, double x_px, double y_px) {
  drag_ = drag;
  x_px_ = x_px;
  y_px_ = y_px;
}

void MouseCamera::move(double x_px, double y_px, int height_px) {
  const double dx = x_px - x_px_, dy = y_px - y_px_;
  x_px_ = x_px;
  y_px_ = y_px;
  if (drag_ == Drag::kOrbit) camera_ = orbit(camera_, -dx * kOrbitRadPerPx, dy * kOrbitRadPerPx);
  if (drag_ == Drag::kPan) camera_ = pan(camera_, dx, dy, height_px);
}

}  // namespace tactus::viz
