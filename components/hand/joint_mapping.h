// Glove sensor angles -> the 22 joint angles of the hand model.
//
// Input: one calibrated angle per glove sensor (rad, record order; devices/calibration.h).
// Calibration already makes these anatomical for either hand (positive = flexion, spread
// apart, thumb rotated across the palm, palm arched, wrist flexed, ulnar deviation; a left
// glove's abduction and wrist-yaw signs are flipped there: docs/devices.md, "Sensor order and
// signs"), so the mapping below is the same for both hands.
//
// Output: JointAngles, the same 22 slots in kGloveJointNames order, with one change of
// meaning. The glove's three finger abduction sensors are relative between neighbouring
// fingers; the hand model's abductions are absolute, relative to the middle finger (the
// reference: it has no abduction joint). The slots keep their glove names but hold:
//
//   slot          glove sensor (relative)       joint angle (absolute)
//   middle_abd    middle–index spread           index MCP abduction
//   ring_abd      ring–middle spread            ring MCP abduction
//   little_abd    little–ring spread            little MCP abduction
//   thumb_abd     thumb–index spread            thumb CMC abduction
//
// Each absolute abduction is positive away from the middle finger (index towards the thumb,
// ring and little towards the ulnar side). The thumb's CMC sits on the palm, so the
// thumb–index sensor is taken as the CMC abduction directly.
//
// Pipeline, for readings s (rad) of the glove's joints:
//   1. Scatter. Sensor i fills slot i (22 sensors) or slot kGlove18Sensors[i] (18).
//   2. DIP (18-sensor gloves, which have no DIP sensors; docs/devices.md, "Sensor order and
//      signs"): each finger's missing DIP reading is estimated from its MCP and PIP
//        kLinear:      s_dip = dip_ratio · s_pip            (default ratio 2/3)
//        kMeanMcpPip:  s_dip = (s_mcp + s_pip) / 2         (VESS)
//      From here on all 22 readings are treated alike.
//   3. Linear map per slot: a_j = gain_j · s_j + offset_rad_j (defaults 1 and 0).
//   4. Thumb coupling: a_thumb_roll += thumb_coupling · a_thumb_abd (default 0). CMC
//      abduction also rotates the thumb on a real hand; GraspIt couples its thumb DOFs to two
//      sensors the same way.
//   5. Relative -> absolute abduction (the middle finger is the reference, so the whole
//      middle–index spread is the index's):
//        index  = a_middle_abd
//        ring   = a_ring_abd
//        little = a_ring_abd + a_little_abd
//   6. Clamp to the hand model's joint limits, if given (the limits belong to the model, and
//      its abduction limits are absolute, like the output).
#pragma once

#include <array>
#include <span>
#include <utility>

#include "components/devices/types.h"
#include "components/kernel/config.h"

namespace tactus::hand {

using devices::JointAngles;
using devices::kHandJoints;

// How an 18-sensor glove's DIP angles are estimated (step 2 above).
enum class DipRule { kLinear, kMeanMcpPip };

struct MappingParams {
  std::array<double, kHandJoints> gain = filled(1.0);  // 1, per slot (step 3)
  std::array<double, kHandJoints> offset_rad{};        // rad, per slot (step 3)
  double thumb_coupling = 0.0;  // 1: thumb_roll gained per rad of thumb_abd (step 4)
  DipRule dip_rule = DipRule::kLinear;
  double dip_ratio = 2.0 / 3.0;  // 1: DIP = ratio · PIP for kLinear

 private:
  static constexpr std::array<double, kHandJoints> filled(double v) {
    std::array<double, kHandJoints> a{};
    a.fill(v);
    return a;
  }
};

// (min, max) rad per output slot, meanings as in the output table above.
using JointLimits = std::array<std::pair<double, double>, kHandJoints>;

// The joint angles (rad) for one glove record of calibrated sensor angles (rad, record order;
// `sensors` = 18 or 22 = sensor_angles_rad.size()). `limits`: clamp each slot to its
// (min, max), or nullptr for no clamping. Throws std::invalid_argument if `sensors` is not 18
// or 22 or differs from the span's size. No allocation.
JointAngles map_glove(std::span<const double> sensor_angles_rad, int sensors,
                      const MappingParams& params, const JointLimits* limits = nullptr);

// Reads the mapping's parameters of a component (defaults as in MappingParams):
//   dip_rule: linear | mean        (text)
//   dip_ratio: 0..1                (number, unit 1)
//   thumb_coupling                 (number, unit 1)
//   joint_gains: [22 numbers]      (unit 1, kGloveJointNames order)
//   joint_offsets_rad: [22 numbers] (unit rad, kGloveJointNames order)
// Throws SpecError at the parameter for an unknown rule, a ratio outside 0..1 or a list that
// does not hold 22 numbers.
MappingParams mapping_params(Config& cfg);

}  // namespace tactus::hand
