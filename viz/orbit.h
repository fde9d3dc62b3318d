// The window's camera controls: pure functions of a Camera (camera.h), and the mouse state
// that turns presses, moves and wheel steps into them.
//
// All in the world frame W, metres and radians; pixels are counted from the window's top-left
// corner (column right, row down), like camera.h's project().
//   orbit  turns the eye about the target: azimuth about the up axis through the target, then
//          elevation (the angle of the eye above the plane through the target perpendicular to
//          up) changed and clamped to ±kMaxElevation_rad, short of the poles. The target and
//          the distance to it are kept.
//   pan    moves eye and target together in the view plane, by the pixels the cursor moved
//          times the size of a pixel at the target's depth, so a point at that depth stays
//          under the cursor. The view direction and distance are kept.
//   zoom   scales the distance to the target geometrically (kZoomPerStep per wheel step,
//          positive steps come closer), clamped to kMinDistance_m..kMaxDistance_m. The target
//          and the view direction are kept.
#pragma once

#include "viz/camera.h"

namespace tactus::viz {

inline constexpr double kOrbitRadPerPx = 0.005;  // a 1256-pixel drag turns once around
inline constexpr double kMaxElevation_rad = 1.4835298641951802;  // 85 degrees
inline constexpr double kZoomPerStep = 0.9;                      // distance factor per step
inline constexpr double kMinDistance_m = 0.01, kMaxDistance_m = 1000;

// The eye's elevation above the target's plane perpendicular to `up`, in -pi/2..pi/2.
double elevation_rad(const Camera& c);

Camera orbit(const Camera& c, double d_azimuth_rad, double d_elevation_rad);
// The cursor moved by (dx_px, dy_px) in a window `height_px` pixels high.
Camera pan(const Camera& c, double dx_px, double dy_px, int height_px);
Camera zoom(const Camera& c, double steps);
// Eye and target moved by d_m (to follow a body the schedule's camera follows).
Camera translate(const Camera& c, const Vec3& d_m);

// What a mouse button does while held: the left button orbits, the right one (or the left
// one with Shift) pans.
enum class Drag { kNone, kOrbit, kPan };

class MouseCamera {
 public:
  explicit MouseCamera(const Camera& c) : camera_(c) {}
  const Camera& camera() const { return camera_; }
  void set_camera(const Camera& c) { camera_ = c; }
  // A drag starts with the cursor at (x_px, y_px); kNone ends it.
  void press(Drag drag, double x_px, double y_px);
  void release() { drag_ = Drag::kNone; }
  // The cursor is at (x_px, y_px) in a window `height_px` high: a drag to the right turns the
  // scene to the right (the eye's azimuth decreases) and a drag downwards raises the eye, by
  // kOrbitRadPerPx per pixel; a pan follows pan() above.
  void move(double x_px, double y_px, int height_px);
  // Wheel steps (positive: away from the user, closer to the target).
  void scroll(double steps) { camera_ = zoom(camera_, steps); }

 private:
  Camera camera_;
  Drag drag_ = Drag::kNone;
  double x_px_ = 0, y_px_ = 0;
};

}  // namespace tactus::viz
