// The pinhole camera of a frame: where it is, what it looks at, how wide it sees.
//
// All in the world frame W (z up), metres and degrees. Matrices are column-major 4 × 4, as
// OpenGL's glLoadMatrixd takes them. Pixels are counted from the top-left corner of the image
// (column right, row down), the order in which PNG rows are written.
#pragma once

#include <array>
#include <optional>

#include "components/physics/scene.h"

namespace tactus::viz {

using Mat4 = std::array<double, 16>;

struct Camera {
  Vec3 eye_m{2, -3, 2};
  Vec3 target_m{0, 0, 0};
  Vec3 up{0, 0, 1};           // need not be orthogonal to the view direction, nor parallel to it
  double fov_y_deg = 45;      // vertical field of view
  double distance_m() const;  // |eye - target|
  // Clipping planes: 1/100 and 100 times the distance to the target.
  double near_m() const { return distance_m() / 100; }
  double far_m() const { return distance_m() * 100; }
};

// The image's right and up directions and the viewing direction, unit vectors in W. When up
// is parallel to the viewing direction, right is taken from W's z (or y, looking along z).
struct ViewAxes {
  Vec3 right, up, forward;
};
ViewAxes view_axes(const Camera& c);

// World to eye coordinates (gluLookAt's matrix), from view_axes().
Mat4 view_matrix(const Camera& c);
// Eye to clip coordinates for a width / height aspect (gluPerspective's matrix).
Mat4 projection_matrix(const Camera& c, double aspect);

// The pixel (column, row from the top-left, fractional) where a point of W appears in a
// width × height image; nullopt if it is behind the camera.
std::optional<std::array<double, 2>> project(const Camera& c, int width_px, int height_px,
                                             const Vec3& p_W);

// Looks at the centre of the scene's moving bodies (dynamic, kinematic and hands' bodies; the
// static ones if there are none) from the front, above and to the right along the direction
// (0.35, -1, 0.55), at 0.7 × the distance at which a sphere around all of them (0.15 m
// beyond their centres, at least 0.25 m in radius) would fit the vertical field of view.
Camera default_camera(const physics::Scene& scene, double fov_y_deg = 45);

}  // namespace tactus::viz
