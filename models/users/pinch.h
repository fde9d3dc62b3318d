// Where the hand goes to pinch a box, a cylinder or a capsule for the thumb–index roll
// (user.task's `grasp OBJ pinch`, roll.h): the pads of thumb and index oppose across two
// opposite side faces at their centres, or across a round body's axis at its centre.
// docs/users.md "Roll" gives the rule.
//
//   pads  of the thumb's and the index's distal capsules, the segment end that reaches furthest
//         toward the other digit (the part that presses: with the hand pitched the distal bones
//         point down and apart, so it is often the proximal end), along the `pinch` path
//         (grip.h, all digits at s); the pad axis runs from the thumb's to the index's, the
//         gap is their distance less the two radii, the centre the middle of their surfaces;
//   u     the box's face axis, of the two most nearly horizontal ones, nearest (by |cos|) the
//         horizontal part of the neutral hand's pad axis at the middle of the path (reach.h:
//         the neutral hand for the approach), signed as it (thumb pad to index pad);
//         For a cylinder or a capsule u is across its own axis c (pinch_round_axis);
//   s*    the path value at which the gap is w, the box's extent along u;
//   R     the least turn of the neutral hand that brings the pad axis at s* onto u (from above
//         a pitch of about 35° and a yaw: the closing axis becomes horizontal, along a face
//         normal); for a cylinder or a capsule then the least turn about u that brings the
//         roll's axis a at s* (roll.h) onto ±c, so that the index's tip moves across c; then
//         the user's wrist error (roll, pitch, yaw in H);
//   p     the pads' midpoint at s* on the box's centre: the pads meet the two faces' centres
//         when both digits reach s*, whichever arrives first (each stops where it feels).
// The width is w; the pads come down clear of the box's top: s_pre opens them to a gap of
// w + 2 margin_m, s_mga to that or to max_aperture_m(w) if wider (reach.h's rule caps the
// preshape at the MGA: here the pads would come down onto the box's top edge).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "components/geometry/spatial.h"
#include "components/hand/hand_model.h"
#include "models/users/grip.h"
#include "models/users/reach.h"

namespace tactus::users {

// The thumb's and the index's pads in H with the hand at q (glove order): their surfaces along
// the pad axis (thumb pad to index pad, unit) and the gap between them.
struct Pads {
  Eigen::Vector3d thumb, index, axis;
  double gap_m = 0;
  int thumb_proxy = -1, index_proxy = -1;  // the distal capsules' proxies (HandModel::proxies)
};
Pads pads_H(hand::HandModel& model, const devices::JointAngles& q);

// The thumb and index pads along the pinch path, sampled at GripGeometry::kSamples values of s.
class PinchPads {
 public:
  explicit PinchPads(const hand::HandDimensions& dims);
  double gap_m(double s) const;
  // The least s whose gap is at most gap_m (0 if the open hand's is; 1 if none is).
  double s_for_gap(double gap_m) const;
  Eigen::Vector3d centre_H(double s) const;     // the pads' midpoint
  Eigen::Vector3d axis_H(double s) const;       // unit, thumb pad to index pad
  Eigen::Vector3d roll_axis_H(double s) const;  // unit, the roll's a there (roll.h)

 private:
  std::vector<double> gap_;
  std::vector<Eigen::Vector3d> centre_, axis_, roll_axis_;
};

// The face axis u (unit, in W) of a box at orientation q_W for a pad axis o_W: of the box's two
// axes most nearly horizontal, the one nearest ±o's horizontal part, signed as o.
Eigen::Vector3d pinch_face_axis(const Quat& q_W, const Eigen::Vector3d& o_W);

// The axis u (unit, in W) across a cylinder's or a capsule's own axis c (its local z) at
// orientation q_W for a pad axis o_W: the horizontal c × z, signed as o, so that the pads meet
// the two horizontal points of its section and the roll's axis a = o × t lies along c; for one
// standing upright (c within about 1° of the vertical) o's horizontal part.
Eigen::Vector3d pinch_round_axis(const Quat& q_W, const Eigen::Vector3d& o_W);

// Whether a `grasp OBJ pinch` of a body of this kind is placed by pinch_target (a box, a
// cylinder, a capsule) rather than by the Reach rule.
bool pinch_placed(physics::Shape::Kind kind);

// The pinch placement above, for a box, a cylinder or a capsule (pinch_placed; u from
// pinch_face_axis for a box, pinch_round_axis otherwise); grip is the `pinch` path's geometry
// (for the MGA).
GraspTarget pinch_target(const PinchPads& pads, const GripGeometry& grip, const ObjectShape& shape,
                         const Pose& X_WO, Approach approach, const Eigen::Vector3d& r_W, bool left,
                         const Vec3& wrist_error_rad, double margin_m);

// The pinch's corrective submovement (docs/users.md "Roll"): the user, watching the pads come
// down beside the object, corrects the reach's endpoint error before closing, by a second
// movement of that error's length. A movement's endpoint spread grows with its length at a given
// duration (Meyer et al., Psychol Rev 1988, the optimised submovement model: SD ∝ D / T), so the
// error left after it is the primary's scaled by |e| / D, D the primary's length (here the
// approach's, approach_m): e |e| / D, never larger than e.
Eigen::Vector3d corrected_error_m(const Eigen::Vector3d& error_m, double primary_m);

}  // namespace tactus::users
