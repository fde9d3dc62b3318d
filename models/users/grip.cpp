#include "models/users/grip.h"

#include <algorithm>
#include <cmath>

#include "models/devices/postures.h"

namespace tactus::users {
namespace {

// kGloveJointNames order: the digit of each joint (see grip.h), -1 for the wrist.
constexpr std::array<int, devices::kHandJoints> kDigitOf = {0, 0, 0, 0, 1, 1, 1, 2, 2, 2,  1,
                                                            3, 3, 3, 3, 4, 4, 4, 4, 4, -1, -1};

// The lateral pinch (key grip): the index curled, the thumb adducted onto its radial side.
constexpr devices::JointAngles kLateral = {0.2, 0.45, 0.3,  0.0, 0.9,  1.2, 0.7,  1.2, 1.4, 0.8, 0,
                                           1.3, 1.45, 0.85, 0,   1.35, 1.5, 0.85, 0,   0.3, 0,   0};

const devices::JointAngles& open_posture() {
  return devices::find_posture("open")->rad;
}

GraspType all_digits(std::string name, const devices::JointAngles& end) {
  GraspType t{std::move(name), end, {true, true, true, true, true}};
  t.end[20] = t.end[21] = 0;  // the wrist joints stay 0
  return t;
}

}  // namespace

std::optional<GraspType> find_grasp_type(std::string_view name) {
  auto named = [](std::string_view posture) { return devices::find_posture(posture)->rad; };
  if (name == "power") return all_digits("power", named("fist"));
  if (name == "pinch") return GraspType{"pinch", named("pinch"), {true, true, false, false, false}};
  if (name == "tripod")
    return GraspType{"tripod", named("tripod"), {true, true, true, false, false}};
  if (name == "lateral") return GraspType{"lateral", kLateral, {true, true, false, false, false}};
  if (const devices::Posture* p = devices::find_posture(name))
    return all_digits(std::string(name), p->rad);
  return std::nullopt;
}

std::string grasp_type_names() {
  return "power, pinch, tripod, lateral or a posture (" + devices::posture_names() + ")";
}

std::array<double, hand::HandModel::kJoints> model_angles(const hand::HandModel& model,
                                                          const devices::JointAngles& q) {
  std::array<double, hand::HandModel::kJoints> out{};
  for (int i = 0; i < hand::HandModel::kJoints; ++i) out[i] = q[model.joints()[i].glove];
  return out;
}

int digit_of_joint(int joint) {
  return kDigitOf[static_cast<size_t>(joint)];
}

devices::JointAngles path_posture(const GraspType& type, const std::array<double, kDigits>& s) {
  const devices::JointAngles& open = open_posture();
  devices::JointAngles q{};
  for (int j = 0; j < devices::kHandJoints; ++j) {
    const int f = kDigitOf[static_cast<size_t>(j)];
    if (f >= 0) q[j] = open[j] + std::clamp(s[f], 0.0, 1.0) * (type.end[j] - open[j]);
  }
  return q;
}

double path_step(const GraspType& type, int digit, double rad) {
  const devices::JointAngles& open = open_posture();
  double span = 0;
  for (int j = 0; j < devices::kHandJoints; ++j)
    if (kDigitOf[static_cast<size_t>(j)] == digit)
      span = std::max(span, std::abs(type.end[j] - open[j]));
  return span > 1e-9 ? rad / span : 1;
}

GripGeometry::GripGeometry(const hand::HandDimensions& dims, const GraspType& type) {
  hand::HandModel model(dims);
  model.set_state({});
  const Pose palm = model.palm_frame();
  const double half_thickness = model.proxies()[0].size[1];
  palm_face_ = to_eigen(palm.p_m) + to_eigen(palm.q) * Eigen::Vector3d(0, -half_thickness, 0);
  for (int k = 0; k < kSamples; ++k) {
    const double s = static_cast<double>(k) / (kSamples - 1);
    model.set_state(model_angles(model, path_posture(type, {s, s, s, s, s})));
    std::array<Eigen::Vector3d, kDigits> tip;
    for (int f = 0; f < kDigits; ++f) tip[f] = to_eigen(model.fingertip(f));
    aperture_.push_back((tip[1] - tip[0]).norm());
    centre_.push_back(0.5 * (tip[0] + tip[1]));
    const Eigen::Vector3d o = tip[1] - tip[0];
    opposition_.push_back(o.normalized());
  }
}

double GripGeometry::aperture_m(double s) const {
  return sample_path(aperture_, s);
}

double least_s_at_most(const std::vector<double>& v, double value) {
  const double n = static_cast<double>(v.size() - 1);
  for (size_t k = 0; k + 1 < v.size(); ++k) {
    const double a0 = v[k], a1 = v[k + 1];
    if (a0 <= value) return static_cast<double>(k) / n;
    if (a1 <= value) return (static_cast<double>(k) + (a0 - value) / (a0 - a1)) / n;
  }
  return 1;
}

double GripGeometry::s_for_aperture(double a) const {
  return least_s_at_most(aperture_, a);
}

Eigen::Vector3d GripGeometry::centre_H(double s) const {
  return sample_path(centre_, s);
}

Eigen::Vector3d GripGeometry::opposition_H(double s) const {
  return sample_path(opposition_, s).normalized();
}

}  // namespace tactus::users
