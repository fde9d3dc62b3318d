// The grip of a virtual user (user.task, task_user.h): grasp types as closing paths of the
// digits, and the hand geometry along them. docs/users.md "Grip" gives the rules.
//
// A grasp type names the digits that close on the object (the active digits, which feel and
// stop) and an end posture. Digit f (0 thumb .. 4 little) closes along the straight path from
// the `open` posture to the end posture in joint space, q_f(s) = open + s·(end − open) on the
// digit's joints, s in [0, 1]; s = 1 is where a digit that feels nothing stops (its limit for
// this grasp). The digits' joints: thumb roll, mcp, ip, abd; index mcp, pip, dip and the
// index-middle abduction; middle mcp, pip, dip; ring mcp, pip, dip and the middle-ring
// abduction; little mcp, pip, dip, the ring-little abduction and the palm arch. The wrist
// joints stay 0 (the tracked wrist carries the hand).
//
//   power    every digit active, end posture `fist` (fingers at full flexion);
//   pinch    thumb and index active, end `pinch` (their tips meet; the others relaxed);
//   tripod   thumb, index and middle active, end `tripod`;
//   lateral  thumb and index active, end kLateral (the index curled, the thumb adducted onto
//            its side, the others curled);
//   a posture of models/devices/postures.h (flat, open, relaxed, fist, point, ...): every digit
//            active, ending at that posture.
//
// Geometry along the path (all digits at the same s, the hand model of hand/hand_model.h):
// the aperture is the distance from the thumb tip to the index tip (the aperture measured in
// people), the opposition axis runs from the thumb tip to the index tip, and the grip centre is
// the middle of the two. A path's aperture need not close to 0 (a `power` grasp's tips do not
// meet): an aperture below the path's narrowest is reached only at its end (s_for_aperture
// gives 1). The `pinch` path closes tip to tip (postures.h).
#pragma once

#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "components/devices/types.h"
#include "components/hand/hand_model.h"

namespace tactus::users {

inline constexpr int kDigits = 5;  // thumb, index, middle, ring, little (haptic regions 0..4)

struct GraspType {
  std::string name;
  devices::JointAngles end{};
  std::array<bool, kDigits> active{};
};

// The grasp type called `name`, or nothing.
std::optional<GraspType> find_grasp_type(std::string_view name);
// "power, pinch, tripod, lateral or a posture (flat, open, ...)", for messages.
std::string grasp_type_names();

// The digit (0..4) a glove joint (kGloveJointNames index) belongs to, -1 for the wrist joints.
int digit_of_joint(int joint);

// The glove-order angles q in the hand model's order (JointInfo::glove), for
// HandModel::set_state.
std::array<double, hand::HandModel::kJoints> model_angles(const hand::HandModel& model,
                                                          const devices::JointAngles& q);

// The hand with digit f at s[f] on the path of `type`.
devices::JointAngles path_posture(const GraspType& type, const std::array<double, kDigits>& s);

// How far s moves for `rad` of the digit's fastest joint: rad / max_j |end_j − open_j|.
double path_step(const GraspType& type, int digit, double rad);

// Linear interpolation in path samples v at s = 0, 1/(n−1), ..., 1 (n ≥ 2; s clamped to [0, 1]).
template <class T>
T sample_path(const std::vector<T>& v, double s) {
  const double x = std::clamp(s, 0.0, 1.0) * (static_cast<double>(v.size()) - 1);
  const size_t i = std::min(static_cast<size_t>(x), v.size() - 2);
  return T(v[i] + (x - static_cast<double>(i)) * (v[i + 1] - v[i]));
}
// The least s at which samples v (as sample_path reads them) are at most `value`: 0 if v[0]
// is, 1 if none is.
double least_s_at_most(const std::vector<double>& v, double value);

// The hand geometry along a grasp type's path, sampled at kSamples values of s (in H).
class GripGeometry {
 public:
  static constexpr int kSamples = 41;
  GripGeometry(const hand::HandDimensions& dims, const GraspType& type);
  double aperture_m(double s) const;
  // The least s whose aperture is at most `aperture_m` (0 if the open hand is narrower).
  double s_for_aperture(double aperture_m) const;
  Eigen::Vector3d centre_H(double s) const;
  Eigen::Vector3d opposition_H(double s) const;  // unit
  // The palm's face (the side of the palm box the palm faces with, H's −Y): its centre in H.
  const Eigen::Vector3d& palm_face_H() const { return palm_face_; }

 private:
  std::vector<double> aperture_;
  std::vector<Eigen::Vector3d> centre_, opposition_;
  Eigen::Vector3d palm_face_;
};

}  // namespace tactus::users
