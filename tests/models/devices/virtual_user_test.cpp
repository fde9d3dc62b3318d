// The scripted virtual user: minimum-jerk profile, slerp, inheritance, errors, the component.
#include "models/devices/virtual_user.h"

#include <cmath>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "components/devices/calibration.h"
#include "models/devices/postures.h"
#include "tests/support/run_helpers.h"

namespace tactus::devices {
namespace {

Time sec(double s) {
  return Time{static_cast<int64_t>(std::llround(s * 1e9))};
}

Script script(const std::string& yaml) {
  return Script::parse(YAML::Load(yaml), "k.yaml");
}

// The angle between two orientations (rad).
// The rotation of roll, pitch, yaw (rad).
Quat rpy(double roll_rad, double pitch_rad, double yaw_rad) {
  return to_quat(quat_from_euler({roll_rad, pitch_rad, yaw_rad}, kRollPitchYaw));
}

double angle_between(const Quat& a, const Quat& b) {
  const double d = std::fabs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
  return 2 * std::acos(std::min(1.0, d));
}

TEST(MinJerk, HasItsValuesAtZeroHalfAndOne) {
  EXPECT_EQ(min_jerk(0), 0);
  EXPECT_EQ(min_jerk(0.5), 0.5);
  EXPECT_EQ(min_jerk(1), 1);
  EXPECT_EQ(min_jerk(-1), 0);
  EXPECT_EQ(min_jerk(2), 1);
}

TEST(MinJerk, ScriptStartsAndEndsWithZeroVelocityAndAcceleration) {
  // index_mcp goes 0 -> 1 rad over 1 s. Analytic: v = 30τ² − 60τ³ + 30τ⁴ (peak 1.875 rad/s at
  // τ = 1/2), a = 60τ − 180τ² + 120τ³ (peak 10/√3 ≈ 5.77 rad/s²). One-sided differences at the
  // ends: v ≈ 10h² (1e-5 for h = 1 ms), a ≈ 60h (0.06): both vanish with h, a linearly.
  const Script s = script("[{at: 0 s, posture: flat}, {at: 1 s, joints: {index_mcp: 1}}]");
  auto x = [&](double t) { return s.at(sec(t)).hand_rad[4]; };
  EXPECT_EQ(x(0), 0);
  EXPECT_NEAR(x(0.5), 0.5, 1e-15);
  EXPECT_EQ(x(1), 1);
  for (const double h : {1e-3, 5e-4}) {
    const double v0 = (x(h) - x(0)) / h, v1 = (x(1) - x(1 - h)) / h;
    const double a0 = (x(2 * h) - 2 * x(h) + x(0)) / (h * h);
    const double a1 = (x(1) - 2 * x(1 - h) + x(1 - 2 * h)) / (h * h);
    EXPECT_LT(std::fabs(v0), 11 * h * h) << h;
    EXPECT_LT(std::fabs(v1), 11 * h * h) << h;
    EXPECT_NEAR(a0, 60 * h, 0.01 * 60 * h) << h;
    EXPECT_NEAR(a1, -60 * h, 0.01 * 60 * h) << h;
  }
  const double h = 1e-4;  // central difference in the middle: O(h²) error
  EXPECT_NEAR((x(0.5 + h) - x(0.5 - h)) / (2 * h), 1.875, 1e-6);
}

TEST(Slerp, TakesTheShorterArc) {
  const Quat a = rpy(0, 0, 3.0), b = rpy(0, 0, -3.0);
  // 3 rad and −3 rad about z are 2π − 6 ≈ 0.283 rad apart the short way (through π).
  EXPECT_NEAR(angle_between(a, b), 2 * std::numbers::pi - 6, 1e-12);
  const Quat mid = slerp(a, b, 0.5);
  EXPECT_NEAR(angle_between(mid, rpy(0, 0, std::numbers::pi)), 0, 1e-7);
  EXPECT_NEAR(angle_between(a, mid), std::numbers::pi - 3, 1e-7);
  // q and −q are the same rotation: no motion at all.
  const Quat q = rpy(0.3, -0.2, 1.0);
  const Quat neg{-q[0], -q[1], -q[2], -q[3]};
  EXPECT_NEAR(angle_between(slerp(q, neg, 0.5), q), 0, 1e-7);
  // Along the arc the angle grows as s: a quarter of the way is a quarter of the angle.
  const Quat c = rpy(1.2, 0, 0);
  EXPECT_NEAR(angle_between(Quat{1, 0, 0, 0}, slerp({1, 0, 0, 0}, c, 0.25)), 0.3, 1e-12);
}

TEST(Script, OrientationFollowsTheMinimumJerkProfile) {
  const Script s = script("[{at: 0 s}, {at: 2 s, wrist: {rpy_rad: [0, 0, 1.0]}}]");
  for (const double t : {0.0, 0.3, 1.0, 1.7, 2.0}) {
    const Quat q = s.at(sec(t)).wrist.q;
    EXPECT_NEAR(angle_between(q, rpy(0, 0, min_jerk(t / 2))), 0, 1e-7) << t;
  }
}

TEST(Script, InheritsWhatAKeyframeDoesNotGiveAndHoldsOutsideTheKeyframes) {
  const Script s = script(R"([
    {at: 1 s},
    {at: 2 s, posture: fist},
    {at: 3 s, joints: {index_mcp: 0.2}},
    {at: 4 s, wrist: {p_m: [0.1, 0.2, -0.3]}},
    {at: 5 s, wrist: {q: [0, 0, 0, 2]}}])");
  const JointAngles& open = find_posture("open")->rad;
  const JointAngles& fist = find_posture("fist")->rad;
  // Before the first keyframe: the first one, which inherits open at the default wrist.
  for (const double t : {0.0, 1.0}) {
    const UserState u = s.at(sec(t));
    EXPECT_EQ(u.hand_rad, open);
    EXPECT_EQ(u.wrist.p_m, kDefaultWrist_m);
    EXPECT_EQ(u.wrist.q, (Quat{1, 0, 0, 0}));
  }
  EXPECT_EQ(s.at(sec(2)).hand_rad, fist);
  JointAngles fist_but_index = fist;
  fist_but_index[4] = 0.2;
  EXPECT_EQ(s.at(sec(3)).hand_rad, fist_but_index);
  EXPECT_EQ(s.at(sec(3)).wrist.p_m, kDefaultWrist_m);
  const UserState at4 = s.at(sec(4));
  EXPECT_EQ(at4.hand_rad, fist_but_index);
  EXPECT_EQ(at4.wrist.p_m, (std::array<double, 3>{0.1, 0.2, -0.3}));
  EXPECT_EQ(at4.wrist.q, (Quat{1, 0, 0, 0}));
  // The last keyframe: q normalised, position inherited, held afterwards.
  for (const double t : {5.0, 60.0}) {
    const UserState u = s.at(sec(t));
    EXPECT_EQ(u.wrist.q, (Quat{0, 0, 0, 1}));
    EXPECT_EQ(u.wrist.p_m, at4.wrist.p_m);
  }
  // Halfway from 1 s to 2 s: open + (fist − open)/2.
  const UserState mid = s.at(sec(1.5));
  for (int j = 0; j < kHandJoints; ++j)
    EXPECT_NEAR(mid.hand_rad[j], (open[j] + fist[j]) / 2, 1e-15) << kGloveJointNames[j];
}

TEST(Script, NoKeyframesHoldsOpen) {
  const UserState u = Script().at(sec(3));
  EXPECT_EQ(u.hand_rad, find_posture("open")->rad);
  EXPECT_EQ(u.wrist.p_m, kDefaultWrist_m);
}

std::string user_error(const std::string& keyframes) {
  return test::spec_error(R"(run: {duration: 1 s}
instances:
  - name: user
    impl: user.scripted
    rate: 100 Hz
    params:
      keyframes:
)" + keyframes);
}

TEST(Script, ErrorsNameTheirPlace) {
  EXPECT_EQ(user_error("        - {at: 0 s, posture: fst}\n"),
            "test.yaml:8:30: unknown posture 'fst'; known postures: flat, open, relaxed, power, "
            "fist, pinch, tripod, point");
  EXPECT_EQ(user_error("        - {at: 0 s, joints: {index_mpc: 1}}\n"),
            "test.yaml:8:30: unknown joint 'index_mpc'; did you mean 'index_mcp'?");
  EXPECT_EQ(user_error("        - {at: 1 s}\n        - {at: 1 s}\n"),
            "test.yaml:9:16: keyframe 2: at 1 s is not after the previous keyframe's 1 s; times "
            "must strictly increase");
  EXPECT_EQ(user_error("        - {at: 0 s, joints: {index_mcp: 90}}\n"),
            "test.yaml:8:41: index_mcp: 90 rad is outside its range -0.35 .. 1.57 rad (angles "
            "are in radians)");
  EXPECT_EQ(user_error("        - {at: 2}\n"),
            "test.yaml:8:16: keyframe 1 at: expected a duration such as '10 s', '5 ms', '250 us' "
            "or '100 ns', got '2'");
  EXPECT_EQ(user_error("        - {posture: fist}\n"),
            "test.yaml:8:11: keyframe 1: missing key 'at' (a time such as 1.5 s)");
  EXPECT_EQ(user_error("        - {at: 0 s, wrist: {p: [0, 0, 0]}}\n"),
            "test.yaml:8:29: unknown key 'p' in keyframe 1 wrist; expected one of: p_m, "
            "rpy_rad, q");
  EXPECT_EQ(user_error("        - {at: 0 s, pose: fist}\n"),
            "test.yaml:8:21: unknown key 'pose' in keyframe 1; expected one of: at, posture, "
            "joints, wrist");
}

TEST(ScriptedUser, PlaysTheScriptAndReadsAScriptFile) {
  const std::string file = test::temp_path("script.yaml");
  {
    std::ofstream out(file);
    out << "keyframes:\n  - {at: 0 s, posture: open}\n  - {at: 0.5 s, posture: power, wrist: "
           "{p_m: [0.3, 0.1, -0.2], rpy_rad: [0.1, 0.2, 0.3]}}\n";
  }
  const Script expected = Script::load(file);
  System sys = test::make_system(R"(run: {duration: 1 s}
instances:
  - {name: user, impl: user.scripted, rate: 90 Hz, params: {script: )" +
                                 file + "}}\n");
  const Component& c = *sys.instances[0].component;
  Executor ex(sys, {"", "test", nullptr});
  ex.initialize();
  const Rate r = Rate::hz(90);
  for (int64_t k = 0; k < 90; k += 7) {
    const Time t = r.activation(k);
    ex.run_until(t + Duration{1});
    const UserState want = expected.at(t);
    const auto& wrist = *static_cast<const Pose*>(c.find_output("wrist")->committed());
    const auto& hand = *static_cast<const JointAngles*>(c.find_output("hand_rad")->committed());
    EXPECT_EQ(hand, want.hand_rad) << k;
    EXPECT_EQ(wrist.p_m, want.wrist.p_m) << k;
    EXPECT_EQ(wrist.q, want.wrist.q) << k;
  }
  EXPECT_EQ(
      test::spec_error(R"(run: {duration: 1 s}
instances:
  - {name: user, impl: user.scripted, rate: 90 Hz, params: {script: a.yaml, keyframes: []}}
)"),
      "test.yaml:3:69: instance 'user', parameter 'script': give keyframes or script, not both");
}

TEST(Postures, LieInsideTheDocumentedJointRanges) {
  for (const Posture& p : postures())
    for (int j = 0; j < kHandJoints; ++j) {
      const JointRange r = joint_range(j);
      EXPECT_GE(p.rad[j], r.min_rad) << p.name << " " << kGloveJointNames[j];
      EXPECT_LE(p.rad[j], r.max_rad) << p.name << " " << kGloveJointNames[j];
    }
  EXPECT_EQ(find_posture("nope"), nullptr);
  EXPECT_EQ(find_posture("flat")->rad, JointAngles{});
}

}  // namespace
}  // namespace tactus::devices
