#include "viz/camera.h"

#include <algorithm>
#include <cmath>

namespace tactus::viz {

namespace {

// A point's clip coordinates (x, y, z, w).
std::array<double, 4> transform(const Mat4& m, const std::array<double, 4>& p) {
  std::array<double, 4> r{};
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 4; ++k) r[i] += m[k * 4 + i] * p[k];
  return r;
}

}  // namespace

double Camera::distance_m() const {
  return (to_eigen(eye_m) - to_eigen(target_m)).norm();
}

ViewAxes view_axes(const Camera& c) {
  const Eigen::Vector3d f = (to_eigen(c.target_m) - to_eigen(c.eye_m)).normalized();
  Eigen::Vector3d s = f.cross(to_eigen(c.up)).normalized();
  if (s.squaredNorm() == 0)
    s = f.cross(std::abs(f.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY())
            .normalized();
  return {to_vec3(s), to_vec3(s.cross(f)), to_vec3(f)};
}

Mat4 view_matrix(const Camera& c) {
  const ViewAxes a = view_axes(c);
  const Eigen::Vector3d s = to_eigen(a.right), u = to_eigen(a.up), f = to_eigen(a.forward),
                        eye = to_eigen(c.eye_m);
  return {s[0], u[0], -f[0], 0, s[1],        u[1],        -f[1],      0,
          s[2], u[2], -f[2], 0, -s.dot(eye), -u.dot(eye), f.dot(eye), 1};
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
  for (const auto& p : points)
    radius_m = std::max(radius_m, (to_eigen(p) - to_eigen(centre)).norm() + 0.15);
  Camera c;
  c.fov_y_deg = fov_y_deg;
  c.target_m = centre;
  const double pi = std::acos(-1.0);
  // 0.7: the sphere is a loose bound (most scenes are wider than tall, and so is the image).
  const double distance_m = 0.7 * radius_m / std::sin(fov_y_deg * pi / 360);
  const Vec3 dir = to_vec3(Eigen::Vector3d(0.35, -1, 0.55).normalized());
  for (int k = 0; k < 3; ++k) c.eye_m[k] = centre[k] + distance_m * dir[k];
  return c;
}

}  // namespace tactus::viz
