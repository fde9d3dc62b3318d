// The glove-to-joint mapping: placement, DIP estimation, abductions, gains, coupling, limits,
// and its parameters.
#include "components/hand/joint_mapping.h"

#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "components/kernel/error.h"
#include "components/kernel/registry.h"

namespace tactus::hand {
namespace {

// Slots of kGloveJointNames used below.
enum Slot {
  kThumbRoll = 0,
  kThumbAbd = 3,
  kIndexMcp = 4,
  kIndexPip = 5,
  kIndexDip = 6,
  kMiddleMcp = 7,
  kMiddlePip = 8,
  kMiddleDip = 9,
  kMiddleAbd = 10,
  kRingMcp = 11,
  kRingPip = 12,
  kRingDip = 13,
  kRingAbd = 14,
  kLittleMcp = 15,
  kLittlePip = 16,
  kLittleDip = 17,
  kLittleAbd = 18,
  kWristYaw = 21
};

// 22 distinct readings, 0.01 · (i + 1) rad.
std::vector<double> ramp22() {
  std::vector<double> s(22);
  for (int i = 0; i < 22; ++i) s[i] = 0.01 * (i + 1);
  return s;
}

TEST(JointMapping, TwentyTwoSensorsMapOneToOneExceptTheLittleAbduction) {
  const std::vector<double> s = ramp22();
  const JointAngles a = map_glove(s, 22, MappingParams{});
  for (int j = 0; j < 22; ++j)
    if (j != kLittleAbd) {
      EXPECT_DOUBLE_EQ(a[j], s[j]) << devices::kGloveJointNames[j];
    }
  // The little finger's abduction is relative to the ring's: 0.15 + 0.19.
  EXPECT_DOUBLE_EQ(a[kLittleAbd], 0.34);
}

TEST(JointMapping, RelativeAbductionsBecomeAbsoluteFromTheMiddleFinger) {
  std::vector<double> s(22, 0.0);
  s[kThumbAbd] = 0.4;    // thumb–index
  s[kMiddleAbd] = 0.10;  // middle–index
  s[kRingAbd] = 0.05;    // ring–middle
  s[kLittleAbd] = 0.20;  // little–ring
  const JointAngles a = map_glove(s, 22, MappingParams{});
  EXPECT_DOUBLE_EQ(a[kThumbAbd], 0.4);    // thumb CMC abduction, taken directly
  EXPECT_DOUBLE_EQ(a[kMiddleAbd], 0.10);  // index abduction
  EXPECT_DOUBLE_EQ(a[kRingAbd], 0.05);    // ring abduction
  EXPECT_DOUBLE_EQ(a[kLittleAbd], 0.25);  // little abduction = 0.05 + 0.20
  // Fingers pressed together past straight (negative spreads) add the same way.
  s[kRingAbd] = -0.1;
  s[kLittleAbd] = -0.05;
  EXPECT_DOUBLE_EQ(map_glove(s, 22, MappingParams{})[kLittleAbd], -0.15);
}

// An 18-sensor record: thumb 0.1..0.4, index MCP/PIP 0.6/0.9, middle 0.3/0.6, middle–index
// 0.05, ring 0.9/1.2, ring–middle 0.02, little 1.5/0.3, little–ring 0.04, palm arch 0.2,
// wrist 0.3/−0.1.
const std::vector<double> k18 = {0.1, 0.2, 0.3,  0.4, 0.6, 0.9,  0.3, 0.6, 0.05,
                                 0.9, 1.2, 0.02, 1.5, 0.3, 0.04, 0.2, 0.3, -0.1};

TEST(JointMapping, EighteenSensorsFillTheirSlotsInRecordOrder) {
  const JointAngles a = map_glove(k18, 18, MappingParams{});
  for (size_t i = 0; i < 18; ++i) {
    const int j = devices::kGlove18Sensors[i];
    if (j != kLittleAbd) {
      EXPECT_DOUBLE_EQ(a[j], k18[i]) << devices::kGloveJointNames[j];
    }
  }
  EXPECT_DOUBLE_EQ(a[kLittleAbd], 0.06);  // 0.02 + 0.04
  EXPECT_DOUBLE_EQ(a[kWristYaw], -0.1);
}

TEST(JointMapping, EighteenSensorsEstimateDipAsTwoThirdsOfPip) {
  const JointAngles a = map_glove(k18, 18, MappingParams{});
  EXPECT_DOUBLE_EQ(a[kIndexDip], 0.6);   // 2/3 · 0.9
  EXPECT_DOUBLE_EQ(a[kMiddleDip], 0.4);  // 2/3 · 0.6
  EXPECT_DOUBLE_EQ(a[kRingDip], 0.8);    // 2/3 · 1.2
  EXPECT_DOUBLE_EQ(a[kLittleDip], 0.2);  // 2/3 · 0.3
  MappingParams p;
  p.dip_ratio = 0.5;
  EXPECT_DOUBLE_EQ(map_glove(k18, 18, p)[kRingDip], 0.6);  // 0.5 · 1.2
}

TEST(JointMapping, EighteenSensorsEstimateDipAsTheMeanOfMcpAndPip) {
  MappingParams p;
  p.dip_rule = DipRule::kMeanMcpPip;
  const JointAngles a = map_glove(k18, 18, p);
  EXPECT_DOUBLE_EQ(a[kIndexDip], 0.75);   // (0.6 + 0.9) / 2
  EXPECT_DOUBLE_EQ(a[kMiddleDip], 0.45);  // (0.3 + 0.6) / 2
  EXPECT_DOUBLE_EQ(a[kRingDip], 1.05);    // (0.9 + 1.2) / 2
  EXPECT_DOUBLE_EQ(a[kLittleDip], 0.9);   // (1.5 + 0.3) / 2
}

TEST(JointMapping, TwentyTwoSensorsIgnoreTheDipRule) {
  MappingParams p;
  p.dip_rule = DipRule::kMeanMcpPip;
  EXPECT_DOUBLE_EQ(map_glove(ramp22(), 22, p)[kIndexDip], 0.07);
}

TEST(JointMapping, GainsAndOffsetsApplyPerSlotBeforeTheAbductionSum) {
  MappingParams p;
  p.gain[kIndexMcp] = 2.0;
  p.offset_rad[kIndexMcp] = 0.1;
  p.gain[kRingAbd] = 3.0;
  p.offset_rad[kLittleAbd] = -0.01;
  const std::vector<double> s = ramp22();
  const JointAngles a = map_glove(s, 22, p);
  EXPECT_DOUBLE_EQ(a[kIndexMcp], 2.0 * 0.05 + 0.1);
  EXPECT_DOUBLE_EQ(a[kRingAbd], 3.0 * 0.15);
  EXPECT_DOUBLE_EQ(a[kLittleAbd], 3.0 * 0.15 + (0.19 - 0.01));
  EXPECT_DOUBLE_EQ(a[kIndexPip], 0.06);
}

TEST(JointMapping, EighteenSensorDipsGoThroughTheirOwnGain) {
  MappingParams p;
  p.gain[kIndexDip] = 0.5;
  p.offset_rad[kIndexDip] = 0.05;
  EXPECT_DOUBLE_EQ(map_glove(k18, 18, p)[kIndexDip], 0.5 * (2.0 / 3.0 * 0.9) + 0.05);
}

TEST(JointMapping, ThumbCouplingAddsAbductionToRoll) {
  MappingParams p;
  p.thumb_coupling = 0.5;
  p.gain[kThumbAbd] = 2.0;
  std::vector<double> s(22, 0.0);
  s[kThumbRoll] = 0.2;
  s[kThumbAbd] = 0.1;
  const JointAngles a = map_glove(s, 22, p);
  EXPECT_DOUBLE_EQ(a[kThumbAbd], 0.2);
  EXPECT_DOUBLE_EQ(a[kThumbRoll], 0.2 + 0.5 * 0.2);  // the mapped abduction couples
}

TEST(JointMapping, LimitsClampEachSlot) {
  JointLimits lim;
  lim.fill({-1.0, 1.0});
  lim[kIndexMcp] = {0.0, 0.03};
  lim[kLittleAbd] = {-0.2, 0.3};
  const std::vector<double> s = ramp22();
  const JointAngles a = map_glove(s, 22, MappingParams{}, &lim);
  EXPECT_DOUBLE_EQ(a[kIndexMcp], 0.03);
  EXPECT_DOUBLE_EQ(a[kLittleAbd], 0.3);  // the absolute 0.34 is clamped, not the sensor
  EXPECT_DOUBLE_EQ(a[kIndexPip], 0.06);
}

TEST(JointMapping, RejectsAWrongSensorCount) {
  const std::vector<double> s(20, 0.0);
  EXPECT_THROW(map_glove(s, 20, MappingParams{}), std::invalid_argument);
  EXPECT_THROW(map_glove(s, 22, MappingParams{}), std::invalid_argument);
}

// mapping_params() on a Config of the YAML text (null: all defaults); "" if it succeeds,
// else the SpecError message.
std::string params_error(const char* yaml, MappingParams* out = nullptr) {
  const Registry reg;
  const YAML::Node node = YAML::Load(yaml);
  Config cfg{"hand", 0, &node, SourceLoc{"m.yaml"}, "", reg};
  try {
    const MappingParams p = mapping_params(cfg);
    if (out) *out = p;
  } catch (const SpecError& e) {
    return e.what();
  }
  return "";
}

TEST(JointMapping, ParamsDefaultsAreDocumented) {
  MappingParams p;
  p.dip_ratio = 0;
  ASSERT_EQ(params_error("{}", &p), "");
  EXPECT_EQ(p.dip_rule, DipRule::kLinear);
  EXPECT_DOUBLE_EQ(p.dip_ratio, 2.0 / 3.0);
  EXPECT_EQ(p.thumb_coupling, 0.0);
  for (int j = 0; j < 22; ++j) {
    EXPECT_EQ(p.gain[j], 1.0);
    EXPECT_EQ(p.offset_rad[j], 0.0);
  }
  const Registry reg;
  Config cfg{"hand", 0, nullptr, SourceLoc{"m.yaml"}, "", reg};
  mapping_params(cfg);
  std::vector<std::string> names;
  for (const ParamSpec& s : cfg.declared()) {
    names.push_back(s.name);
    EXPECT_FALSE(s.help.empty()) << s.name;
  }
  EXPECT_EQ(names, (std::vector<std::string>{"dip_rule", "dip_ratio", "thumb_coupling",
                                             "joint_gains", "joint_offsets_rad"}));
}

TEST(JointMapping, ParamsAreRead) {
  MappingParams p;
  ASSERT_EQ(params_error("{dip_rule: mean, dip_ratio: 0.75, thumb_coupling: 0.25, "
                         "joint_gains: [1, 2, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, "
                         "1, 1, 1, 3], joint_offsets_rad: [0.1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, "
                         "0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -0.2]}",
                         &p),
            "");
  EXPECT_EQ(p.dip_rule, DipRule::kMeanMcpPip);
  EXPECT_EQ(p.dip_ratio, 0.75);
  EXPECT_EQ(p.thumb_coupling, 0.25);
  EXPECT_EQ(p.gain[1], 2.0);
  EXPECT_EQ(p.gain[21], 3.0);
  EXPECT_EQ(p.offset_rad[0], 0.1);
  EXPECT_EQ(p.offset_rad[21], -0.2);
}

TEST(JointMapping, BadParamsAreRejectedAtTheirPlace) {
  EXPECT_EQ(params_error("{dip_rule: foo}"),
            "m.yaml:1:12: instance 'hand', parameter 'dip_rule': expected linear or mean, got "
            "'foo'");
  EXPECT_EQ(params_error("{dip_ratio: 1.5}"),
            "m.yaml:1:13: instance 'hand', parameter 'dip_ratio': expected a number in [0, 1], "
            "got 1.5 — 18-sensor gloves, dip_rule linear: DIP angle per rad of PIP");
  EXPECT_EQ(params_error("{joint_gains: [1, 2, 3]}"),
            "m.yaml:1:15: instance 'hand', parameter 'joint_gains': expected 22 numbers, one "
            "per joint in glove order (thumb_roll .. wrist_yaw), got 3");
  EXPECT_EQ(params_error("{joint_offsets_rad: 0.1}"),
            "m.yaml:1:21: instance 'hand', parameter 'joint_offsets_rad': expected a list of "
            "numbers, got '0.1'");
}

}  // namespace
}  // namespace tactus::hand
