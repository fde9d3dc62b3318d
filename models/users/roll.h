// The roll of a held object between thumb and index (user.task's `roll` line, tasks.h): the
// two fingertips move in opposite directions along a tangent t, by finger joints alone (the
// wrist still), and the object between them rolls. docs/users.md "Roll" gives the rule.
//
//   o   the opposition axis, thumb tip to index tip (unit, in H), at the hand's posture q;
//   t   across o in the plane the index's three flexion joints move its tip in (t = n × o, n
//       the plane's normal: the least left singular vector of the index tip's Jacobian),
//       signed toward the wrist (+Z of H: proximal): a positive angle moves the index tip along
//       t (proximally, along the thumb's pad) and the thumb tip along −t, a negative one the
//       reverse;
//   a   = o × t: the axis the object turns about, by θ = (s_i + s_t) / w for an index tip
//       travelling s_i, a thumb tip s_t the other way and an object w wide across the grip
//       (rolling without slip at both tips; its centre moves by (s_i − s_t) / 2 along t).
// Each digit's joints (thumb roll, mcp, ip, abd; index mcp, pip, dip) move its tip on a straight
// line, the other fingers and the wrist still, by damped least squares (four steps
// Jᵀ(J Jᵀ + λ² I)⁻¹(goal − tip) per sample, J the tip's Jacobian in H by finite differences of
// hand/hand_model.h, λ = 2 mm: the index's hinges are parallel, so its tip cannot leave their
// plane and that part of the goal is not asked). A line ends at a sample past a joint limit
// (hand_model.h) or one its tip misses by more than a quarter of a step, so the tips' travel is
// monotone (the joints need not be). The split: s_i = s_t = θ w / 2 if both digits reach that;
// else the one that falls short goes as far as it can (measured in 2·kSamples steps) and the
// other takes the rest, up to its own reach; the planned angle is then what the two reach. The
// path is kSamples steps of both lines together. The duration is the largest joint travel over
// `speed_rad_s` (the user's closing speed); user.task follows the samples (linear between
// them) on a minimum-jerk profile.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "components/devices/types.h"
#include "components/hand/hand_model.h"

namespace tactus::users {

struct RollPlan {
  static constexpr int kSamples = 20;
  // The joint change from the start at each sample (glove order): path[0] is zero, path[k]
  // after k / kSamples of the tips' travel; fewer than kSamples + 1 if a limit ended it.
  std::vector<devices::JointAngles> path;
  Eigen::Vector3d opposition_H{0, 0, 0};  // o
  Eigen::Vector3d tangent_H{0, 0, 0};     // t
  Eigen::Vector3d axis_H{0, 0, 0};        // a = o × t
  double index_m = 0, thumb_m = 0;  // each tip's planned travel (s_i along ±t, s_t the other way)
  double angle_rad = 0;             // the planned angle (θ, or the part reached; signed as θ)
  double duration_s = 0;
  // The joint change (glove order) per metre that opens the tips apart along o at q (the index
  // along o's part in its plane, so far that the tips' distance along o grows by one metre: each
  // tip half), linearised from a 1 mm step: user.task scales it by how much wider the object has
  // become across the grip as it turns (the tips follow it, keeping their squeeze).
  devices::JointAngles open_per_m{};
};

// The thumb tip and the index tip in H with the hand at q (glove order).
std::array<Eigen::Vector3d, 2> thumb_index_tips_H(hand::HandModel& model,
                                                  const devices::JointAngles& q);

// o, t and a above (unit, in H) at posture q, and n, the index's flexion plane's normal; o is
// across_H (normalised) if that is not zero, else thumb tip to index tip.
struct RollAxes {
  Eigen::Vector3d opposition_H, tangent_H, axis_H, normal_H;
};
RollAxes roll_axes_H(hand::HandModel& model, const devices::JointAngles& q,
                     const Eigen::Vector3d& across_H = Eigen::Vector3d::Zero());

// The plan for rolling an object `width_m` wide across the grip by `angle_rad` from posture q.
// across_H, if not zero, is o: the direction from the thumb's contact to the index's across the
// object when the user knows it better than the tips say (a cylinder's diameter through the
// pads, across its axis: the tips of a squeezing hand are inside the object, docs/users.md Roll).
RollPlan plan_roll(hand::HandModel& model, const devices::JointAngles& q, double width_m,
                   double angle_rad, double speed_rad_s,
                   const Eigen::Vector3d& across_H = Eigen::Vector3d::Zero());

// The thumb's and the index's joints (the roll's: thumb roll, mcp, ip, abd; index mcp, pip,
// dip; the others as in q) at which those digits' capsule proxies are centred nearest centre_H
// (in H, one per proxy in HandModel::proxies order): the posture of the drawn (simulated)
// digits the user sees, by damped least squares from q, within the joints' limits. The hold
// after a roll (docs/users.md "Roll") puts the tracked digits at the drawn ones' posture plus
// the pinch's squeeze.
devices::JointAngles fit_digits(hand::HandModel& model, const devices::JointAngles& q,
                                const std::vector<Eigen::Vector3d>& centre_H);

}  // namespace tactus::users
