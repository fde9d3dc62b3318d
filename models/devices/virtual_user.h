// The scripted virtual user: keyframes of hand posture and wrist pose, joined by minimum-jerk
// motion, and the `user.scripted` component that plays them.
//
// A keyframe (YAML, in a schedule's `keyframes:` parameter or a script file's `keyframes:`):
//
//   - at: 1.5 s                        # a duration; strictly increasing from one to the next
//     posture: power                   # optional, a name from postures.h
//     joints: {index_mcp: 1.2}         # optional, rad, overrides after the posture
//     wrist: {p_m: [0.35, 0, -0.15], rpy_rad: [0, 0, 0.3]}   # optional; or q: [w, x, y, z]
//
// Whatever a keyframe does not give it inherits from the previous one; the first inherits the
// `open` posture and the identity orientation at kDefaultWrist_m. Between keyframes a and b,
// with τ = (t − t_a)/(t_b − t_a) and s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ (zero velocity and acceleration
// at both ends), every joint and the position move as x_a + s(τ)(x_b − x_a) and the
// orientation slerps along the shorter arc by s(τ). Before the first keyframe the user holds
// it; after the last, likewise. rpy_rad means R = Rz(yaw)·Ry(pitch)·Rx(roll), as the tracker.
//
// user.scripted — plays a Script; no inputs, rate from the schedule. Neither keyframes nor
// script holds `open` at kDefaultWrist_m. State: none (the outputs are a function of time).
// Ports:
//   out wrist     devices.Pose  unit ""     frame T  the wrist (the tracker receiver) in the
//                                                    transmitter frame
//   out hand_rad  f64[22]       unit "rad"  frame -  the 22 joint angles (JointAngles,
//                                                    kGloveJointNames order)
// Parameters:
//   keyframes  default none  unit ""  range -  the keyframes, as above
//   script     default ""    unit ""  range -  a YAML file whose top-level `keyframes:` holds them
//                                              (not with keyframes)
#pragma once

#include <array>
#include <string>
#include <vector>

#include "components/devices/types.h"
#include "components/kernel/component.h"

namespace YAML {
class Node;
}

namespace tactus::devices {

// The minimum-jerk profile 10τ³ − 15τ⁴ + 6τ⁵, τ clamped to [0, 1].
double min_jerk(double tau);

// 35 cm in front of the transmitter and 15 cm above it (+Z is down in T).
inline constexpr std::array<double, 3> kDefaultWrist_m = {0.35, 0.0, -0.15};

struct UserState {
  Pose wrist;  // frame T
  JointAngles hand_rad{};
};

struct Keyframe {
  Time at;
  UserState state;
};

class Script {
 public:
  // No keyframes: holds `open` at kDefaultWrist_m.
  Script();
  // Keyframes with strictly increasing times (throws SpecError otherwise).
  explicit Script(std::vector<Keyframe> keyframes);
  // Parses a `keyframes:` list; `file` names its source in messages (file:line:column).
  static Script parse(const YAML::Node& keyframes, const std::string& file);
  // Reads a YAML file whose top level holds `keyframes:`.
  static Script load(const std::string& path);

  UserState at(Time t) const;
  const std::vector<Keyframe>& keyframes() const { return keyframes_; }

 private:
  std::vector<Keyframe> keyframes_;
};

class ScriptedUser final : public Component {
 public:
  explicit ScriptedUser(Config& cfg);
  void evaluate(Context& ctx) override;

 private:
  Script script_;
  Output<Pose> wrist_;
  Output<JointAngles> hand_rad_;
};

}  // namespace tactus::devices
