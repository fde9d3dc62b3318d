// Glove calibration: the linear maps, their inverse, the file format and its errors.
#include "components/devices/calibration.h"

#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "components/kernel/error.h"
#include "tests/support/run_helpers.h"

namespace tactus::devices {
namespace {

std::string parse_error(const std::string& text) {
  try {
    GloveCalibration::parse(text, "cal.yaml");
  } catch (const SpecError& e) {
    return e.what();
  }
  return "";
}

TEST(Calibration, RoundTripAngleToCountsToAngleIsWithinHalfAGain) {
  for (const int sensors : {18, 22})
    for (const Hand hand : {Hand::kRight, Hand::kLeft}) {
      const GloveCalibration cal(sensors, hand);
      ASSERT_EQ(cal.sensors(), sensors);
      for (int i = 0; i < sensors; ++i) {
        const int j = cal.sensor_joints()[i];
        const JointRange r = joint_range(j);
        const double half = std::fabs(cal.map(i).gain_rad_per_count) / 2;
        for (int step = 0; step <= 100; ++step) {
          const double a = r.min_rad + (r.max_rad - r.min_rad) * step / 100.0;
          const double back = cal.angle(i, cal.counts(i, cal.sign(i) * a));
          ASSERT_NEAR(back, cal.sign(i) * a, half + 1e-12) << kGloveJointNames[j] << " " << a;
        }
      }
    }
}

TEST(Calibration, DefaultsCoverEveryJointRangeInsideOneTo255) {
  const GloveCalibration cal(22, Hand::kRight);
  for (int i = 0; i < 22; ++i) {
    const JointRange r = joint_range(i);
    EXPECT_GT(cal.raw(i, r.min_rad), 1.0) << kGloveJointNames[i];
    EXPECT_LT(cal.raw(i, r.max_rad), 255.0) << kGloveJointNames[i];
    // A useful resolution: every range spans at least 60 counts.
    EXPECT_GT(cal.raw(i, r.max_rad) - cal.raw(i, r.min_rad), 60) << kGloveJointNames[i];
  }
  EXPECT_EQ(cal.counts(4, 0.0), 50);  // flexion: offset 50
  EXPECT_EQ(cal.counts(4, 10.0), 255);
  EXPECT_EQ(cal.counts(4, -10.0), 1);
}

TEST(Calibration, TwoPointFormMatchesTheBriefsExample) {
  // asr's sensor 0: +0.3 rad at raw 46, −0.5 rad at raw 164. Raw 105 lies halfway, so by hand:
  // 0.3 + (105 − 46)/(164 − 46) · (−0.5 − 0.3) = 0.3 − 0.4 = −0.1 rad.
  const auto cal = GloveCalibration::parse(R"(sensors: 18
map:
  thumb_roll: {points: [[46, 0.3], [164, -0.5]]}
)",
                                           "cal.yaml");
  EXPECT_NEAR(cal.angle(0, 105), -0.1, 1e-15);
  EXPECT_NEAR(cal.angle(0, 46), 0.3, 1e-15);
  EXPECT_NEAR(cal.angle(0, 164), -0.5, 1e-15);
  EXPECT_NEAR(cal.map(0).gain_rad_per_count, -0.8 / 118, 1e-18);
  EXPECT_EQ(cal.counts(0, -0.1), 105);
  // The other sensors keep their defaults.
  EXPECT_EQ(cal.map(1).gain_rad_per_count, 0.010);
  EXPECT_EQ(cal.map(1).offset_counts, 50);
}

TEST(Calibration, LeftHandNegatesAbductionAndWristYawOnly) {
  const GloveCalibration right(22, Hand::kRight), left(22, Hand::kLeft);
  for (int i = 0; i < 22; ++i) {
    const bool flipped = i == 3 || i == 10 || i == 14 || i == 18 || i == 21;
    EXPECT_EQ(left.sign(i), flipped ? -1.0 : 1.0) << kGloveJointNames[i];
    EXPECT_EQ(left.angle(i, 200), (flipped ? -1 : 1) * right.angle(i, 200));
  }
  // The same file for the left hand: the sign applies after the file's map.
  const auto cal = GloveCalibration::parse(
      "sensors: 18\nhand: left\nmap: {middle_abd: {gain_rad_per_count: 0.004, offset_counts: 70}}",
      "cal.yaml");
  EXPECT_EQ(cal.hand(), Hand::kLeft);
  EXPECT_NEAR(cal.angle(8, 120), -0.2, 1e-15);  // sensor 8 of 18 is middle_abd
  EXPECT_EQ(cal.counts(8, -0.2), 120);
}

TEST(Calibration, EighteenSensorsSkipTheDips) {
  const GloveCalibration cal(18, Hand::kRight);
  ASSERT_EQ(cal.sensor_joints().size(), 18u);
  for (int i = 0; i < 18; ++i) EXPECT_EQ(cal.sensor_joints()[i], kGlove18Sensors[i]);
  JointAngles hand{};
  hand[6] = 1.0;  // index DIP: not measured
  hand[5] = 0.5;  // index PIP: sensor 5
  const auto counts = cal.counts(hand);
  ASSERT_EQ(counts.size(), 18u);
  EXPECT_EQ(counts[5], 100);
  EXPECT_EQ(counts[6], 50);  // middle MCP at 0
}

TEST(Calibration, SaveWritesTheSameFormatAndReadsBackExactly) {
  auto cal = GloveCalibration::parse(R"(sensors: 22
hand: left
map:
  thumb_roll: {points: [[46, 0.3], [164, -0.5]]}
  index_dip: {gain_rad_per_count: 0.0071, offset_counts: 33.5}
)",
                                     "cal.yaml");
  const std::string path = test::temp_path("glove.yaml");
  cal.save(path);
  const auto back = GloveCalibration::load(path);
  EXPECT_EQ(back.hand(), Hand::kLeft);
  ASSERT_EQ(back.sensors(), 22);
  for (int i = 0; i < 22; ++i) {
    EXPECT_EQ(back.map(i).gain_rad_per_count, cal.map(i).gain_rad_per_count) << i;
    EXPECT_EQ(back.map(i).offset_counts, cal.map(i).offset_counts) << i;
  }
}

TEST(Calibration, FromRangeMapsMinMaxOntoTheJointRanges) {
  std::vector<uint8_t> lo(18), hi(18);
  for (int i = 0; i < 18; ++i) lo[i] = static_cast<uint8_t>(20 + i), hi[i] = 200;
  const auto cal = GloveCalibration::from_range(Hand::kRight, lo, hi);
  for (int i = 0; i < 18; ++i) {
    const JointRange r = joint_range(cal.sensor_joints()[i]);
    EXPECT_NEAR(cal.angle(i, lo[i]), r.min_rad, 1e-12) << i;
    EXPECT_NEAR(cal.angle(i, hi[i]), r.max_rad, 1e-12) << i;
  }
  lo[4] = hi[4] = 90;
  try {
    GloveCalibration::from_range(Hand::kRight, lo, hi);
    FAIL() << "accepted a sensor that never moved";
  } catch (const SpecError& e) {
    EXPECT_EQ(std::string(e.what()),
              "glove calibration: sensor index_mcp read 90..90 counts; open and close the hand "
              "fully while recording");
  }
}

TEST(Calibration, FileErrorsNameTheirPlace) {
  EXPECT_EQ(parse_error("hand: right\n"),
            "cal.yaml:1:1: glove calibration: missing key 'sensors' (18 or 22)");
  EXPECT_EQ(parse_error("sensors: 20\n"), "cal.yaml:1:10: sensors: expected 18 or 22, got 20");
  EXPECT_EQ(parse_error("sensors: 18\nhand: middle\n"),
            "cal.yaml:2:7: hand: expected right or left, got 'middle'");
  EXPECT_EQ(parse_error("sensors: 18\nmap:\n  index_mpc: {gain_rad_per_count: 0.01, "
                        "offset_counts: 40}\n"),
            "cal.yaml:3:3: unknown sensor 'index_mpc'; did you mean 'index_mcp'?");
  EXPECT_EQ(parse_error("sensors: 18\nmap:\n  index_dip: {gain_rad_per_count: 0.01, "
                        "offset_counts: 40}\n"),
            "cal.yaml:3:3: sensor 'index_dip' does not exist on an 18-sensor glove (no DIP "
            "sensors); remove it or set sensors: 22");
  EXPECT_EQ(parse_error("sensors: 18\nmap:\n  index_mcp: {points: [[40, 0], [40, 1]]}\n"),
            "cal.yaml:3:33: sensor index_mcp: the two points have the same raw value 40; give "
            "two distinct raws");
  EXPECT_EQ(parse_error("sensors: 18\nmap:\n  index_mcp: {gain_rad_per_count: 0.01}\n"),
            "cal.yaml:3:14: sensor index_mcp: missing key 'offset_counts' (raw count at 0 rad)");
  EXPECT_EQ(parse_error("sensors: 18\nmap:\n  index_mcp: {gain: 0.01}\n"),
            "cal.yaml:3:15: unknown key 'gain' in sensor index_mcp; expected one of: "
            "gain_rad_per_count, offset_counts, points");
  EXPECT_EQ(parse_error("sensors: 18\nmap:\n  index_mcp: {points: [[40, 0], [90, 1]], "
                        "offset_counts: 3}\n"),
            "cal.yaml:3:14: sensor index_mcp: give either points or gain_rad_per_count and "
            "offset_counts, not both");
  EXPECT_EQ(parse_error("sensors: 18\nsensor: 3\n"),
            "cal.yaml:2:1: unknown key 'sensor' in glove calibration; expected one of: sensors, "
            "hand, map");
  try {
    GloveCalibration::load("/nonexistent/glove.yaml");
    FAIL();
  } catch (const SpecError& e) {
    EXPECT_EQ(std::string(e.what()),
              "/nonexistent/glove.yaml: cannot open the glove calibration file: No such file or "
              "directory");
  }
}

TEST(Calibration, JointNamesSuggest) {
  EXPECT_EQ(joint_index("wrist_yaw"), 21);
  EXPECT_EQ(joint_index("wrist"), -1);
  EXPECT_EQ(joint_hint("ring_dp"), "did you mean 'ring_dip'?");
  EXPECT_EQ(joint_hint("elbow_flexion").rfind("known joints: thumb_roll, thumb_mcp", 0), 0u);
}

}  // namespace
}  // namespace tactus::devices
