#include "viz/camera.h"

#include <algorithm>
#include <cmath>

namespace tactus::viz {

namespace {

Vec3 sub(const Vec3& a, const Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
double dot(const Vec3& a, const Vec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3 normalized(const Vec3& a) {
  const double n = std::sqrt(dot(a, a));
  return n > 0 ? Vec3{a[0] / n, a[1] / n, a[2] / n} : Vec3{0, 0, 0};
}

// A point's clip coordinates (x, y, z, w).
std::array<double, 4> transform(const Mat4& m, const std::array<double, 4>& p) {
  std::array<double, 4> r{};
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 4; ++k) r[i] += m[k * 4 + i] * p[k];
  return r;
}

}  // namespace

double Camera::distance_m() const {
  const Vec3 d = sub(eye_m, target_m);
  return std::sqrt(dot(d, d));
}

Mat4 view_matrix(const Camera& c) {
  const Vec3 f = normalized(sub(c.target_m, c.eye_m));
  Vec3 s = normalized(cross(f, c.up));
  if (dot(s, s) == 0)
    s = normalized(cross(f, std::abs(f[2]) < 0.9 ? Vec3{0, 0, 1} : Vec3{0, 1, 0}));
  const Vec3 u = cross(s, f);
  return {s[0],
          u[0],
          -f[0],
          0,
          s[1],
          u[1],
          -f[1],
          0,
          s[2],
          u[2],
          -f[2],
          0,
          -dot(s, c.eye_m),
          -dot(u, c.eye_m),
          dot(f, c.eye_m),
          1};
}

Mat4 projection_matrix(const Camera& c, double aspect) {
  const double pi = std::acos(-1.0);
  const double t = 1 / std::tan(c.fov_y_deg * pi / 360), n = c.near_m(), f = c.far_m();
  return {t / aspect,          0, 0, 0, 0, t, 0, 0, 0, 0, (f + n) / (n - f), -1, 0, 0,
          2 * f * n / (n - f), 0};
}

std::optional<std::array<double, 2>> project(const Camera& c, int width_px, int height_px,
                                             const Vec3& p_W) {
  const auto eye = transform(view_matrix(c), {p_W[0], p_W[1], p_W[2], 1});
  const auto clip = transform(projection_matrix(c, double(width_px) / height_px), eye);
  if (clip[3] <= 0) return std::nullopt;
  const double x = clip[0] / clip[3], y = clip[1] / clip[3];
  return std::array<double, 2>{(x + 1) / 2 * width_px, (1 - y) / 2 * height_px};
}

Camera default_camera(const physics::Scene& scene, double fov_y_deg) {
  std::vector<Vec3> points;
  for (const auto& b : scene.bodies)
    if (!b.is_static) points.push_back(b.pose.p_m);
  if (points.empty())
    for (const auto& b : scene.bodies)
      if (b.shape.kind != physics::Shape::kPlane) points.push_back(b.pose.p_m);
  Vec3 centre{0, 0, 0};
  for (const auto& p : points)
    for (int k = 0; k < 3; ++k) centre[k] += p[k] / static_cast<double>(points.size());
  double radius_m = 0.25;  // at least a quarter metre, plus a margin for the bodies' size
  for (const auto& p : points) {
    const Vec3 d = sub(p, centre);
    radius_m = std::max(radius_m, std::sqrt(dot(d, d)) + 0.15);
  }
  Camera c;
  c.fov_y_deg = fov_y_deg;
  c.target_m = centre;
  const double pi = std::acos(-1.0);
  // 0.7: the sphere is a loose bound (most scenes are wider than tall, and so is the image).
  const double distance_m = 0.7 * radius_m / std::sin(fov_y_deg * pi / 360);
  const Vec3 dir = normalized({0.35, -1, 0.55});
  for (int k = 0; k < 3; ++k) c.eye_m[k] = centre[k] + distance_m * dir[k];
  return c;
}

}  // namespace tactus::viz
