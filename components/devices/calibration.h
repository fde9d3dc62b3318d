// Glove calibration: raw sensor bytes <-> joint angles, one linear map per sensor.
//
// Sensor i of an 18- or 22-sensor glove measures joint sensor_joints()[i] (kGloveJointNames
// order, kGlove18Sensors for 18). Its map is
//
//   angle_rad = sign · gain_rad_per_count · (raw − offset_counts)
//
// where sign is −1 for the abduction sensors (thumb_abd, middle_abd, ring_abd, little_abd) and
// wrist_yaw of a left-hand glove and +1 otherwise (docs/devices.md, "Sensor order and signs");
// gain and offset are the sensor's own, the same for either hand. The inverse, counts(), rounds
// to the nearest count and clamps to 1..255 (0 is the record terminator on the wire).
//
// Calibration file (YAML; every key but `sensors` optional):
//
//   sensors: 18            # 18 | 22: the glove's sensor count
//   hand: right            # right | left (default right)
//   map:                   # per sensor, by joint name; a sensor not listed keeps its default
//     thumb_roll: {points: [[46, 0.3], [164, -0.5]]}   # two (raw, angle_rad) points
//     index_mcp: {gain_rad_per_count: 0.0095, offset_counts: 48}
//
// A sensor's entry is either {gain_rad_per_count, offset_counts} or {points: [[raw, angle_rad],
// [raw, angle_rad]]} (two distinct raws; the line through them). Points and gain describe the
// map before the hand's sign. Errors name file:line:column. save() writes the gain form for
// every sensor, which reads back to the same doubles.
//
// Default calibration, by sensor kind (gain, offset → the angles that raw 1 and 255 reach):
//   flexion (MCP, PIP, DIP, thumb MCP/IP)  0.010 rad/count, 50   → −0.49 .. 2.05 rad
//   abduction (thumb_abd, finger abd)      0.005 rad/count, 60   → −0.30 .. 0.98 rad
//   thumb roll                             0.008 rad/count, 50   → −0.39 .. 1.64 rad
//   palm arch                              0.004 rad/count, 40   → −0.16 .. 0.86 rad
//   wrist (pitch, yaw)                     0.0125 rad/count, 128 → −1.59 .. 1.59 rad
// Each covers its kind's joint_range() with margin; offset 50 and ~0.4–0.6 °/count follow the
// VTi placeholders and GraspIt's typical slopes (0.006–0.027 rad/count) (docs/devices.md,
// "Sensor order and signs").
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "components/devices/types.h"
#include "components/kernel/config.h"

namespace tactus::devices {

enum class Hand { kRight, kLeft };
enum class SensorKind { kFlexion, kAbduction, kThumbRoll, kPalmArch, kWrist };

SensorKind sensor_kind(int joint);
// Index of a joint in kGloveJointNames, or −1.
int joint_index(std::string_view name);
// "did you mean 'index_mcp'?" or the list of joint names, for messages about `unknown`.
std::string joint_hint(std::string_view unknown);

// A joint's documented anatomical range (rad, right hand; positive = flexion, spread apart,
// thumb rotated across the palm, palm arched, wrist flexed, wrist in ulnar deviation):
//   thumb_roll −0.17..1.40  thumb_mcp 0..0.90  thumb_ip −0.17..1.40  thumb_abd 0..0.90
//   finger MCP −0.35..1.57  PIP 0..1.75  DIP 0..1.22 (VESS: MPJ 90°, PIJ 100°, DIJ 70°)
//   middle_abd, ring_abd −0.17..0.52, little_abd −0.17..0.79 (VESS 30/30/45°; relative to the
//   neighbour towards the thumb)  palm_arch 0..0.70  wrist_pitch −1.22..1.40 (70° extension,
//   80° flexion)  wrist_yaw −0.35..0.52 (20° radial, 30° ulnar deviation)
struct JointRange {
  double min_rad, max_rad;
};
JointRange joint_range(int joint);

// One sensor's map before the hand's sign.
struct SensorMap {
  double gain_rad_per_count;
  double offset_counts;
};

class GloveCalibration {
 public:
  // The documented default for `sensors` (18 or 22) and `hand`.
  GloveCalibration(int sensors, Hand hand);
  // Reads a calibration file. Throws SpecError with file:line:column.
  static GloveCalibration load(const std::string& path);
  // Parses calibration text as if it were the file `file_name`.
  static GloveCalibration parse(const std::string& text, const std::string& file_name);
  // Maps each sensor's recorded min..max counts onto its joint's joint_range() (before the
  // hand's sign); sensors = min_counts.size(). Throws SpecError for a sensor that never moved.
  static GloveCalibration from_range(Hand hand, std::span<const uint8_t> min_counts,
                                     std::span<const uint8_t> max_counts);

  // Writes the file format above (gain form), whole or not at all (OutputFile): SpecError if it
  // cannot be created, RunError naming it if a write fails (a full disk).
  void save(const std::string& path) const;
  std::string to_yaml() const;

  int sensors() const { return static_cast<int>(joints_.size()); }
  Hand hand() const { return hand_; }
  // The joint index of each sensor, in record order.
  const std::vector<int>& sensor_joints() const { return joints_; }
  const SensorMap& map(int sensor) const { return maps_[sensor]; }
  // +1, or −1 for a left glove's abduction and wrist-yaw sensors.
  double sign(int sensor) const;

  double angle(int sensor, double raw) const;
  // One raw count per sensor, record order.
  std::vector<double> angles(std::span<const uint8_t> raw) const;
  // The exact inverse of angle(): the (fractional) raw value that reads `angle_rad`.
  double raw(int sensor, double angle_rad) const;
  // raw() rounded to the nearest count and clamped to 1..255.
  uint8_t counts(int sensor, double angle_rad) const;
  // The counts of every sensor for a hand posture.
  std::vector<uint8_t> counts(const JointAngles& hand_rad) const;

 private:
  Hand hand_;
  std::vector<int> joints_;
  std::vector<SensorMap> maps_;
};

// A glove's `calibration` (file) and `hand` (without a file; default `hand`) parameters: the
// file's calibration, or the default one for `sensors` and the hand. A file for another sensor
// count fails at `calibration`, saying that `glove` (e.g. "the glove on /dev/ttyUSB0") has
// `sensors`.
GloveCalibration calibration_param(Config& cfg, int sensors, const std::string& glove,
                                   Hand hand = Hand::kRight);

// Rounds a fractional raw value to the nearest count, clamped to 1..255.
uint8_t quantise_counts(double raw);

}  // namespace tactus::devices
