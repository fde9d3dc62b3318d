#include "components/devices/calibration.h"

#include <algorithm>
#include <cmath>

#include "components/kernel/input_file.h"
#include "components/kernel/output_file.h"
#include "components/kernel/suggest.h"
#include "components/kernel/value.h"
#include "components/kernel/yaml_util.h"

namespace tactus::devices {
namespace {

bool is_abduction(int joint) {
  return joint == 3 || joint == 10 || joint == 14 || joint == 18;
}

SensorMap default_map(SensorKind kind) {
  switch (kind) {
    case SensorKind::kFlexion:
      return {0.010, 50};
    case SensorKind::kAbduction:
      return {0.005, 60};
    case SensorKind::kThumbRoll:
      return {0.008, 50};
    case SensorKind::kPalmArch:
      return {0.004, 40};
    case SensorKind::kWrist:
      return {0.0125, 128};
  }
  return {0.010, 50};
}

std::vector<int> joints_for(int sensors) {
  if (sensors == 18) return {kGlove18Sensors.begin(), kGlove18Sensors.end()};
  std::vector<int> all(kHandJoints);
  for (int j = 0; j < kHandJoints; ++j) all[j] = j;
  return all;
}

// The map through two (raw, angle) points.
SensorMap through(const std::string& file, const YAML::Node& points, const std::string& what) {
  if (!points.IsSequence() || points.size() != 2)
    throw SpecError(loc_of(file, points),
                    what + ": expected two points [[raw, angle_rad], [raw, angle_rad]], got " +
                        yaml_kind(points));
  const auto p0 = yaml_numbers_n<2>(file, points[0], what + " point 1");
  const auto p1 = yaml_numbers_n<2>(file, points[1], what + " point 2");
  if (p0[0] == p1[0])
    throw SpecError(loc_of(file, points[1]), what + ": the two points have the same raw value " +
                                                 format_number(p0[0]) + "; give two distinct raws");
  const double gain = (p1[1] - p0[1]) / (p1[0] - p0[0]);
  if (gain == 0)
    throw SpecError(loc_of(file, points[1]),
                    what + ": the two points have the same angle; the sensor would read nothing");
  return {gain, p0[0] - p0[1] / gain};
}

SensorMap parse_sensor(const std::string& file, const YAML::Node& n, const std::string& what) {
  yaml_check_keys(file, n, what, {"gain_rad_per_count", "offset_counts", "points"});
  if (n["points"]) {
    if (n["gain_rad_per_count"] || n["offset_counts"])
      throw SpecError(loc_of(file, n), what +
                                           ": give either points or gain_rad_per_count and "
                                           "offset_counts, not both");
    return through(file, n["points"], what);
  }
  const double gain = yaml_number(
      file, yaml_need(file, n, what, "gain_rad_per_count", "rad per count"), what + " gain");
  if (gain == 0)
    throw SpecError(loc_of(file, n["gain_rad_per_count"]),
                    what + ": gain_rad_per_count must not be 0");
  const double offset = yaml_number(
      file, yaml_need(file, n, what, "offset_counts", "raw count at 0 rad"), what + " offset");
  return {gain, offset};
}

}  // namespace

SensorKind sensor_kind(int joint) {
  if (joint == 0) return SensorKind::kThumbRoll;
  if (is_abduction(joint)) return SensorKind::kAbduction;
  if (joint == 19) return SensorKind::kPalmArch;
  if (joint >= 20) return SensorKind::kWrist;
  return SensorKind::kFlexion;
}

int joint_index(std::string_view name) {
  for (int j = 0; j < kHandJoints; ++j)
    if (kGloveJointNames[j] == name) return j;
  return -1;
}

std::string joint_hint(std::string_view unknown) {
  const std::string best = closest_name(unknown, kGloveJointNames);
  if (!best.empty()) return "did you mean '" + best + "'?";
  std::string list;
  for (const auto name : kGloveJointNames) list += (list.empty() ? "" : ", ") + std::string(name);
  return "known joints: " + list;
}

JointRange joint_range(int joint) {
  switch (joint) {
    case 0:
      return {-0.17, 1.40};
    case 1:
      return {0.0, 0.90};
    case 2:
      return {-0.17, 1.40};
    case 3:
      return {0.0, 0.90};
    case 10:
    case 14:
      return {-0.17, 0.52};
    case 18:
      return {-0.17, 0.79};
    case 19:
      return {0.0, 0.70};
    case 20:
      return {-1.22, 1.40};
    case 21:
      return {-0.35, 0.52};
  }
  // Fingers: MCP, PIP, DIP at 4/5/6, 7/8/9, 11/12/13, 15/16/17.
  const int slot = joint < 10 ? (joint - 4) % 3 : (joint - 11) % 4;
  if (slot == 0) return {-0.35, 1.57};
  if (slot == 1) return {0.0, 1.75};
  return {0.0, 1.22};
}

GloveCalibration::GloveCalibration(int sensors, Hand hand)
    : hand_(hand), joints_(joints_for(sensors)) {
  for (const int j : joints_) maps_.push_back(default_map(sensor_kind(j)));
}

GloveCalibration GloveCalibration::load(const std::string& path) {
  return parse(read_input_file(path, "the glove calibration file", kMaxTextInputBytes), path);
}

GloveCalibration GloveCalibration::parse(const std::string& text, const std::string& file) {
  const YAML::Node root = yaml_load(text, file);
  const std::string where = "glove calibration";
  yaml_check_keys(file, root, where, {"sensors", "hand", "map"});
  const YAML::Node n_sensors = yaml_need(file, root, where, "sensors", "18 or 22");
  const int64_t sensors = yaml_integer(file, n_sensors, "sensors");
  if (sensors != 18 && sensors != 22)
    throw SpecError(loc_of(file, n_sensors),
                    "sensors: expected 18 or 22, got " + std::to_string(sensors));
  Hand hand = Hand::kRight;
  if (const YAML::Node n = root["hand"]) {
    const std::string h = yaml_text(file, n, "hand");
    if (h != "right" && h != "left")
      throw SpecError(loc_of(file, n), "hand: expected right or left, got '" + h + "'");
    hand = h == "left" ? Hand::kLeft : Hand::kRight;
  }
  GloveCalibration cal(static_cast<int>(sensors), hand);
  const YAML::Node map = root["map"];
  if (!map) return cal;
  if (!map.IsMap())
    throw SpecError(loc_of(file, map),
                    "map: expected a map from sensor names to their maps, got " + yaml_kind(map));
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string name = it->first.Scalar();
    const int joint = joint_index(name);
    if (joint < 0)
      throw SpecError(loc_of(file, it->first),
                      "unknown sensor '" + name + "'; " + joint_hint(name));
    const auto& js = cal.joints_;
    const auto pos = std::find(js.begin(), js.end(), joint);
    if (pos == js.end())
      throw SpecError(loc_of(file, it->first), "sensor '" + name +
                                                   "' does not exist on an 18-sensor glove (no DIP "
                                                   "sensors); remove it or set sensors: 22");
    cal.maps_[pos - js.begin()] = parse_sensor(file, it->second, "sensor " + name);
  }
  return cal;
}

GloveCalibration GloveCalibration::from_range(Hand hand, std::span<const uint8_t> min_counts,
                                              std::span<const uint8_t> max_counts) {
  const size_t n = min_counts.size();
  if ((n != 18 && n != 22) || max_counts.size() != n)
    throw SpecError("glove calibration: expected 18 or 22 minima and as many maxima, got " +
                    std::to_string(n) + " and " + std::to_string(max_counts.size()));
  GloveCalibration cal(static_cast<int>(n), hand);
  for (size_t i = 0; i < n; ++i) {
    const int joint = cal.joints_[i];
    const std::string name(kGloveJointNames[joint]);
    if (max_counts[i] <= min_counts[i])
      throw SpecError("glove calibration: sensor " + name + " read " +
                      std::to_string(min_counts[i]) + ".." + std::to_string(max_counts[i]) +
                      " counts; open and close the hand fully while recording");
    const JointRange r = joint_range(joint);
    const double gain = (r.max_rad - r.min_rad) / (max_counts[i] - min_counts[i]);
    cal.maps_[i] = {gain, min_counts[i] - r.min_rad / gain};
  }
  return cal;
}

std::string GloveCalibration::to_yaml() const {
  std::string s =
      "# tactus glove calibration: angle_rad = sign * gain_rad_per_count * (raw - "
      "offset_counts)\n";
  s += "sensors: " + std::to_string(sensors()) + "\n";
  s += std::string("hand: ") + (hand_ == Hand::kLeft ? "left" : "right") + "\n";
  s += "map:\n";
  for (int i = 0; i < sensors(); ++i)
    s += "  " + std::string(kGloveJointNames[joints_[i]]) +
         ": {gain_rad_per_count: " + format_number(maps_[i].gain_rad_per_count) +
         ", offset_counts: " + format_number(maps_[i].offset_counts) + "}\n";
  return s;
}

void GloveCalibration::save(const std::string& path) const {
  OutputFile out(path, OutputFile::Mode::kWhole, "glove calibration file");
  out.append(to_yaml());
  out.close();
}

double GloveCalibration::sign(int sensor) const {
  const int j = joints_[sensor];
  return hand_ == Hand::kLeft && (is_abduction(j) || j == 21) ? -1.0 : 1.0;
}

double GloveCalibration::angle(int sensor, double raw) const {
  const SensorMap& m = maps_[sensor];
  return sign(sensor) * m.gain_rad_per_count * (raw - m.offset_counts);
}

std::vector<double> GloveCalibration::angles(std::span<const uint8_t> raw) const {
  std::vector<double> out(raw.size());
  for (size_t i = 0; i < raw.size(); ++i) out[i] = angle(static_cast<int>(i), raw[i]);
  return out;
}

double GloveCalibration::raw(int sensor, double angle_rad) const {
  const SensorMap& m = maps_[sensor];
  return m.offset_counts + angle_rad / (sign(sensor) * m.gain_rad_per_count);
}

uint8_t GloveCalibration::counts(int sensor, double angle_rad) const {
  return quantise_counts(raw(sensor, angle_rad));
}

std::vector<uint8_t> GloveCalibration::counts(const JointAngles& hand_rad) const {
  std::vector<uint8_t> out(joints_.size());
  for (int i = 0; i < sensors(); ++i) out[i] = counts(i, hand_rad[joints_[i]]);
  return out;
}

uint8_t quantise_counts(double raw) {
  if (!(raw > 1.0)) return 1;  // also NaN
  if (raw >= 255.0) return 255;
  return static_cast<uint8_t>(std::lround(raw));
}

GloveCalibration calibration_param(Config& cfg, int sensors, const std::string& glove,
                                   Hand default_hand) {
  const std::string file =
      cfg.path("calibration", "", "calibration file (format: docs/devices.md); \"\": the default");
  const std::string hand =
      cfg.choice("hand", {"right", "left"}, default_hand == Hand::kLeft ? "left" : "right",
                 "right or left; used without a calibration");
  if (file.empty()) return GloveCalibration(sensors, hand == "left" ? Hand::kLeft : Hand::kRight);
  GloveCalibration cal = GloveCalibration::load(file);
  if (cal.sensors() != sensors)
    cfg.fail("calibration", file + " is for " + std::to_string(cal.sensors()) + " sensors but " +
                                glove + " has " + std::to_string(sensors));
  return cal;
}

}  // namespace tactus::devices
