#include "components/hand/joint_mapping.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace tactus::hand {
namespace {

// Slots of kGloveJointNames.
constexpr int kThumbRoll = 0, kThumbAbd = 3, kMiddleAbd = 10, kRingAbd = 14, kLittleAbd = 18;
// (MCP, PIP, DIP) slots of the four fingers.
constexpr std::array<std::array<int, 3>, 4> kFingerFlexion = {
    {{4, 5, 6}, {7, 8, 9}, {11, 12, 13}, {15, 16, 17}}};

std::array<double, kHandJoints> list_param(Config& cfg, std::string_view name, double def,
                                           std::string_view unit, std::string_view help) {
  const std::vector<double> v =
      cfg.numbers(name, std::vector<double>(kHandJoints, def), unit, help);
  if (v.size() != kHandJoints)
    cfg.fail(name,
             "expected 22 numbers, one per joint in glove order (thumb_roll .. wrist_yaw), got " +
                 std::to_string(v.size()));
  std::array<double, kHandJoints> a{};
  std::copy(v.begin(), v.end(), a.begin());
  return a;
}

}  // namespace

JointAngles map_glove(std::span<const double> sensor_angles_rad, int sensors,
                      const MappingParams& params, const JointLimits* limits) {
  if (sensors != 18 && sensors != kHandJoints)
    throw std::invalid_argument("map_glove: a glove has 18 or 22 sensors, not " +
                                std::to_string(sensors));
  if (sensor_angles_rad.size() != static_cast<size_t>(sensors))
    throw std::invalid_argument("map_glove: " + std::to_string(sensor_angles_rad.size()) +
                                " sensor angles for a " + std::to_string(sensors) +
                                "-sensor glove");
  JointAngles s{};
  if (sensors == kHandJoints) {
    std::copy(sensor_angles_rad.begin(), sensor_angles_rad.end(), s.begin());
  } else {
    for (size_t i = 0; i < devices::kGlove18Sensors.size(); ++i)
      s[devices::kGlove18Sensors[i]] = sensor_angles_rad[i];
    for (const auto& [mcp, pip, dip] : kFingerFlexion)
      s[dip] =
          params.dip_rule == DipRule::kLinear ? params.dip_ratio * s[pip] : 0.5 * (s[mcp] + s[pip]);
  }

  JointAngles a{};
  for (int j = 0; j < kHandJoints; ++j) a[j] = params.gain[j] * s[j] + params.offset_rad[j];
  a[kThumbRoll] += params.thumb_coupling * a[kThumbAbd];
  // a[kMiddleAbd] (middle–index) is already the index abduction, a[kRingAbd] the ring's.
  a[kLittleAbd] += a[kRingAbd];

  if (limits)
    for (int j = 0; j < kHandJoints; ++j)
      a[j] = std::clamp(a[j], (*limits)[j].first, (*limits)[j].second);
  return a;
}

MappingParams mapping_params(Config& cfg) {
  MappingParams p;
  const std::string rule = cfg.choice(
      "dip_rule", {"linear", "mean"}, "linear",
      "18-sensor gloves: how each finger's DIP angle is estimated: linear (dip_ratio · PIP) or "
      "mean ((MCP + PIP) / 2)");
  p.dip_rule = rule == "linear" ? DipRule::kLinear : DipRule::kMeanMcpPip;
  p.dip_ratio =
      cfg.number("dip_ratio", p.dip_ratio, "1",
                 "18-sensor gloves, dip_rule linear: DIP angle per rad of PIP", between(0, 1));
  p.thumb_coupling = cfg.number("thumb_coupling", p.thumb_coupling, "1",
                                "thumb roll (CMC rotation) added per rad of thumb abduction");
  p.gain = list_param(cfg, "joint_gains", 1.0, "1",
                      "per joint, glove order: joint = gain · sensor angle + offset");
  p.offset_rad = list_param(cfg, "joint_offsets_rad", 0.0, "rad",
                            "per joint, glove order: joint = gain · sensor angle + offset");
  return p;
}

}  // namespace tactus::hand
