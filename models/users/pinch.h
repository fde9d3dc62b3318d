// Where the hand goes to pinch a box for the thumb–index roll (user.task's `grasp OBJ pinch`
// of a box, roll.h): the fingertips oppose across two opposite side faces. docs/users.md
// "Roll" gives the rule.
//
//   s*   the path value (grip.h) at which the tips are w apart, w the box's extent along u;
//   u    the box's face axis, of the two most nearly horizontal ones, nearest (by |cos|) the
//        horizontal part of the neutral hand's opposition axis o(s*) (reach.h: neutral for the
//        approach), signed as o;
//   R    the least turn of the neutral hand that brings o(s*) onto u (for a pinch from above
//        a pitch of the hand about the horizontal across u and a yaw: the closing axis becomes
//        horizontal, along a face normal), then the user's wrist error (roll, pitch, yaw in H);
//   p    the tips' midpoint at s* on the box's centre: the tips meet the two faces' centres when
//        both digits reach s*, whichever arrives first (each stops where it feels, user.task);
//   the width is w; the tips come down clear of the box's top: s_pre opens them to
//   w + 2 r + margin_m (r the digits' radius, digit_radius_m), s_mga to that or to
//   max_aperture_m(w) if wider (reach.h's rule caps the preshape at the MGA: here each tip
//   would come down 5 mm outside a face, onto the box's top edge).
#pragma once

#include <Eigen/Core>

#include "components/geometry/spatial.h"
#include "models/users/grip.h"
#include "models/users/reach.h"

namespace tactus::users {

// The face axis u (unit, in W) of a box at orientation q_W for an opposition axis o_W: of the
// box's two axes most nearly horizontal, the one nearest ±o's horizontal part, signed as o.
Eigen::Vector3d pinch_face_axis(const Quat& q_W, const Eigen::Vector3d& o_W);

// The pinch placement above, for a box (shape.kind() == kBox).
GraspTarget pinch_target(const GripGeometry& grip, const ObjectShape& shape, const Pose& X_WO,
                         Approach approach, const Eigen::Vector3d& r_W, bool left,
                         const Vec3& wrist_error_rad, double margin_m, double digit_radius_m);

}  // namespace tactus::users
