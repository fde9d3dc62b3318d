#include "models/devices/virtual_user.h"

#include <algorithm>
#include <cmath>

#include "components/devices/calibration.h"
#include "components/kernel/input_file.h"
#include "components/kernel/value.h"
#include "components/kernel/yaml_util.h"
#include "models/devices/postures.h"

namespace tactus::devices {
namespace {

UserState start_state() {
  UserState s;
  s.wrist.p_m = kDefaultWrist_m;
  s.hand_rad = find_posture("open")->rad;
  return s;
}

void read_joints(const std::string& file, const YAML::Node& n, const std::string& what,
                 JointAngles& hand) {
  if (!n.IsMap())
    throw SpecError(loc_of(file, n),
                    what + ": expected a map of joint names to angles (rad), got " + yaml_kind(n));
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string name = it->first.Scalar();
    const int j = joint_index(name);
    if (j < 0)
      throw SpecError(loc_of(file, it->first), "unknown joint '" + name + "'; " + joint_hint(name));
    const double v = yaml_number(file, it->second, what + " " + name);
    const JointRange r = joint_range(j);
    if (v < r.min_rad || v > r.max_rad)
      throw SpecError(loc_of(file, it->second),
                      name + ": " + format_number(v) + " rad is outside its range " +
                          format_number(r.min_rad) + " .. " + format_number(r.max_rad) +
                          " rad (angles are in radians)");
    hand[j] = v;
  }
}

void read_wrist(const std::string& file, const YAML::Node& n, const std::string& what,
                Pose& wrist) {
  yaml_check_keys(file, n, what, {"p_m", "rpy_rad", "q"});
  if (n["p_m"]) wrist.p_m = yaml_numbers_n<3>(file, n["p_m"], what + " p_m");
  if (n["rpy_rad"] && n["q"])
    throw SpecError(loc_of(file, n["q"]), what + ": give rpy_rad or q, not both");
  if (n["rpy_rad"]) {
    const auto rpy = yaml_numbers_n<3>(file, n["rpy_rad"], what + " rpy_rad");
    wrist.q = to_quat(quat_from_euler(rpy, kRollPitchYaw));
  }
  if (n["q"]) {
    const auto q = yaml_numbers_n<4>(file, n["q"], what + " q");
    const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (norm < 1e-6)
      throw SpecError(loc_of(file, n["q"]), what +
                                                ": q is (nearly) zero; give a unit quaternion "
                                                "[w, x, y, z]");
    wrist.q = to_quat(to_eigen(q).normalized());
  }
}

}  // namespace

double min_jerk(double tau) {
  const double t = std::clamp(tau, 0.0, 1.0);
  return t * t * t * (10 + t * (-15 + 6 * t));
}

Script::Script() : keyframes_{{Time{0}, start_state()}} {}

Script::Script(std::vector<Keyframe> keyframes) : keyframes_(std::move(keyframes)) {
  if (keyframes_.empty()) keyframes_.push_back({Time{0}, start_state()});
  for (size_t i = 1; i < keyframes_.size(); ++i)
    if (keyframes_[i].at <= keyframes_[i - 1].at)
      throw SpecError("keyframe " + std::to_string(i + 1) + ": at " +
                      format_time(keyframes_[i].at) + " is not after the previous keyframe's " +
                      format_time(keyframes_[i - 1].at) + "; times must strictly increase");
}

Script Script::parse(const YAML::Node& list, const std::string& file) {
  if (!list.IsSequence() || list.size() == 0)
    throw SpecError(loc_of(file, list),
                    "keyframes: expected a non-empty list of {at, posture, joints, wrist}, got " +
                        yaml_kind(list));
  std::vector<Keyframe> out;
  UserState state = start_state();
  for (size_t i = 0; i < list.size(); ++i) {
    const YAML::Node k = list[i];
    const std::string what = "keyframe " + std::to_string(i + 1);
    yaml_check_keys(file, k, what, {"at", "posture", "joints", "wrist"});
    const YAML::Node n_at = yaml_need(file, k, what, "at", "a time such as 1.5 s");
    Time at;
    try {
      at = Time{parse_duration(yaml_text(file, n_at, what + " at")).ns};
    } catch (const std::invalid_argument& e) {
      throw SpecError(loc_of(file, n_at), what + " at: " + e.what());
    }
    if (!out.empty() && at <= out.back().at)
      throw SpecError(loc_of(file, n_at),
                      what + ": at " + format_time(at) + " is not after the previous keyframe's " +
                          format_time(out.back().at) + "; times must strictly increase");
    if (const YAML::Node n = k["posture"]) {
      const std::string name = yaml_text(file, n, what + " posture");
      const Posture* p = find_posture(name);
      if (!p)
        throw SpecError(loc_of(file, n),
                        "unknown posture '" + name + "'; known postures: " + posture_names());
      state.hand_rad = p->rad;
    }
    if (const YAML::Node n = k["joints"]) read_joints(file, n, what + " joints", state.hand_rad);
    if (const YAML::Node n = k["wrist"]) read_wrist(file, n, what + " wrist", state.wrist);
    out.push_back({at, state});
  }
  return Script(std::move(out));
}

Script Script::load(const std::string& path) {
  const YAML::Node root =
      yaml_load(read_input_file(path, "the script file", kMaxTextInputBytes), path);
  yaml_check_keys(path, root, "script", {"keyframes"});
  return parse(yaml_need(path, root, "script", "keyframes", "the list of keyframes"), path);
}

UserState Script::at(Time t) const {
  if (t <= keyframes_.front().at) return keyframes_.front().state;
  if (t >= keyframes_.back().at) return keyframes_.back().state;
  const auto next = std::upper_bound(keyframes_.begin(), keyframes_.end(), t,
                                     [](Time x, const Keyframe& k) { return x < k.at; });
  const Keyframe& a = *(next - 1);
  const Keyframe& b = *next;
  const double s =
      min_jerk(static_cast<double>((t - a.at).ns) / static_cast<double>((b.at - a.at).ns));
  UserState u;
  for (int j = 0; j < kHandJoints; ++j)
    u.hand_rad[j] = a.state.hand_rad[j] + s * (b.state.hand_rad[j] - a.state.hand_rad[j]);
  for (int i = 0; i < 3; ++i)
    u.wrist.p_m[i] = a.state.wrist.p_m[i] + s * (b.state.wrist.p_m[i] - a.state.wrist.p_m[i]);
  u.wrist.q = slerp(a.state.wrist.q, b.state.wrist.q, s);
  return u;
}

namespace {

Script script_of(Config& cfg) {
  const YAML::Node* keyframes =
      cfg.tree("keyframes", "list",
               "keyframes {at, posture, joints, wrist} (see models/devices/virtual_user.h)");
  const std::string file =
      cfg.path("script", "", "YAML file whose top-level `keyframes:` holds the keyframes");
  if (keyframes && !file.empty()) cfg.fail("script", "give keyframes or script, not both");
  if (keyframes) return Script::parse(*keyframes, cfg.file());
  if (!file.empty()) return Script::load(file);
  return Script();
}

}  // namespace

ScriptedUser::ScriptedUser(Config& cfg)
    : Component(cfg),
      script_(script_of(cfg)),
      wrist_(this, {"wrist", "", "T", "the wrist in the transmitter frame"},
             script_.at(Time{0}).wrist),
      hand_rad_(this, {"hand_rad", "rad", "", "the 22 joint angles (kGloveJointNames order)"},
                script_.at(Time{0}).hand_rad) {}

void ScriptedUser::evaluate(Context& ctx) {
  const UserState s = script_.at(ctx.now());
  wrist_.set(s.wrist);
  hand_rad_.set(s.hand_rad);
}

}  // namespace tactus::devices
