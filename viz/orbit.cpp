#include "viz/orbit.h"

#include <algorithm>
#include <cmath>

namespace tactus::viz {

namespace {

// A unit vector perpendicular to unit `u`.
Eigen::Vector3d perpendicular(const Eigen::Vector3d& u) {
  return u.cross(std::abs(u.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX())
      .normalized();
}
Eigen::Vector3d unit_up(const Camera& c) {
  const Eigen::Vector3d u = to_eigen(c.up).normalized();
  return u.squaredNorm() > 0 ? u : Eigen::Vector3d::UnitZ();
}

}  // namespace

double elevation_rad(const Camera& c) {
  const double d = c.distance_m();
  if (d == 0) return 0;
  const Eigen::Vector3d offset = to_eigen(c.eye_m) - to_eigen(c.target_m);
  return std::asin(std::clamp(offset.dot(unit_up(c)) / d, -1.0, 1.0));
}

Camera orbit(const Camera& c, double d_azimuth_rad, double d_elevation_rad) {
  const double d = c.distance_m();
  if (d == 0) return c;
  const Eigen::Vector3d u = unit_up(c);
  const Eigen::Vector3d offset = to_eigen(c.eye_m) - to_eigen(c.target_m);
  Eigen::Vector3d h = (offset - u * offset.dot(u)).normalized();  // horizontal direction of eye
  if (h.squaredNorm() == 0) h = perpendicular(u);
  // Rotating h about u (it is perpendicular to u, so Rodrigues' formula has two terms).
  h = h * std::cos(d_azimuth_rad) + u.cross(h) * std::sin(d_azimuth_rad);
  const double el =
      std::clamp(elevation_rad(c) + d_elevation_rad, -kMaxElevation_rad, kMaxElevation_rad);
  Camera r = c;
  r.eye_m = to_vec3(to_eigen(c.target_m) + (h * std::cos(el) + u * std::sin(el)) * d);
  return r;
}

Camera pan(const Camera& c, double dx_px, double dy_px, int height_px) {
  const double d = c.distance_m();
  if (d == 0 || height_px <= 0) return c;
  const ViewAxes a = view_axes(c);
  const double pi = std::acos(-1.0);
  const double m_per_px = 2 * d * std::tan(c.fov_y_deg * pi / 360) / height_px;
  // The cursor moving right carries the scene right: the camera moves left (and likewise up).
  return translate(
      c, to_vec3(to_eigen(a.right) * (-dx_px * m_per_px) + to_eigen(a.up) * (dy_px * m_per_px)));
}

Camera zoom(const Camera& c, double steps) {
  const double d = c.distance_m();
  if (d == 0) return c;
  const double to_m = std::clamp(d * std::pow(kZoomPerStep, steps), kMinDistance_m, kMaxDistance_m);
  Camera r = c;
  r.eye_m = to_vec3(to_eigen(c.target_m) + (to_eigen(c.eye_m) - to_eigen(c.target_m)) * (to_m / d));
  return r;
}

Camera translate(const Camera& c, const Vec3& d_m) {
  Camera r = c;
  r.eye_m = to_vec3(to_eigen(c.eye_m) + to_eigen(d_m));
  r.target_m = to_vec3(to_eigen(c.target_m) + to_eigen(d_m));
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
