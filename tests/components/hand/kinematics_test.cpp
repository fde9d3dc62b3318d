// hand.kinematics in a schedule: the simulated glove and tracker, worn by the scripted user,
// drive the hand; its joints, wrist frame and velocities are checked against what the user
// did, and its proxies' velocities against their motion.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Geometry>

#include "components/devices/calibration.h"
#include "components/hand/hand_model.h"
#include "components/hand/velocity.h"
#include "components/physics/types.h"
#include "tests/support/device_support.h"

namespace tactus::test {
namespace {

// The devices' wiring, shared by the schedules here.
const char* kWiring = R"(
connections:
  - user.hand_rad -> glove.hand_rad
  - user.wrist -> tracker.pose1
  - glove.angles_rad -> hand.angles_rad
  - glove.sample_time_ns -> hand.glove_time_ns
  - tracker.station1 -> hand.tracker
)";
// Noise-free devices at the tracker's 120 Hz slot lattice, so every activation sees a fresh
// tracker sample; the user turns and moves the wrist and closes the hand.
const std::string kSchedule = std::string(R"(
run: {duration: 1 s}
instances:
  - name: user
    impl: user.scripted
    rate: 120 Hz
    params:
      keyframes:
        - {at: 0 s, posture: open, wrist: {p_m: [0.30, 0.00, -0.15], rpy_rad: [0, 0, 0]}}
        - {at: 1 s, posture: power, wrist: {p_m: [0.40, 0.10, -0.10], rpy_rad: [0.3, -0.2, 0.5]}}
  - {name: glove, impl: glove.sim, rate: 120 Hz, params: {sensors: 22, noise_counts: 0, lag_s: 0}}
  - {name: tracker, impl: tracker.sim, rate: 120 Hz, params: {noise_m: 0, noise_rad: 0}}
  - {name: hand, impl: hand.kinematics, rate: 120 Hz, params: {sensors: 22}}
)") + kWiring;

// The schedule's trace, run once for all the tests below.
const TraceData& hand_run() {
  static const TraceData d = [] {
    const std::string trace = temp_path("hand.trace");
    System sys = make_system(kSchedule);
    run_system(sys, trace);
    return read_trace(trace);
  }();
  return d;
}

TEST(Kinematics, FollowsTheGloveAndTheTracker) {
  const TraceData& d = hand_run();
  const Series& user_hand = d.ports.at("user.hand_rad");
  const Series& user_wrist = d.ports.at("user.wrist");
  const Series& joints = d.ports.at("hand.joints_rad");
  const Series& wrist = d.ports.at("hand.wrist");
  const devices::GloveCalibration cal(22, devices::Hand::kRight);
  ASSERT_EQ(joints.t.size(), 120u);
  for (size_t k = 0; k < joints.t.size(); ++k) {
    const auto fed = user_hand.at<devices::JointAngles>(k);
    const auto got = joints.at<devices::JointAngles>(k);
    // Flexion joints pass through the glove to half a count (0.005 rad of the default map);
    // the abduction slots become absolute abductions and are checked by joint_mapping_test.
    for (int j : {0, 1, 2, 4, 5, 6, 7, 8, 9, 11, 12, 13, 15, 16, 17})
      EXPECT_NEAR(got[j], fed[j], 0.5 * cal.map(j).gain_rad_per_count + 1e-12) << k << " " << j;
    // Transmitter and mount at the identity: the wrist frame is the receiver's pose.
    const auto w = wrist.at<devices::Pose>(k), u = user_wrist.at<devices::Pose>(k);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(w.p_m[a], u.p_m[a], 1e-12);
    double dot = 0;
    for (int a = 0; a < 4; ++a) dot += w.q[a] * u.q[a];
    EXPECT_NEAR(std::abs(dot), 1.0, 1e-12);
  }
}

// Equation 6 against the rotation form on the user's own samples, and the linear velocity
// against the position difference (both are estimates over the same interval).
TEST(Kinematics, HandVelocitiesMatchTheWristMotion) {
  const TraceData& d = hand_run();
  const Series& user_wrist = d.ports.at("user.wrist");
  const Series& v = d.ports.at("hand.v_m_s");
  const Series& w = d.ports.at("hand.w_rad_s");
  const double dt = 1.0 / 120;
  for (size_t k = 1; k < v.t.size(); ++k) {
    const auto a = user_wrist.at<devices::Pose>(k - 1), b = user_wrist.at<devices::Pose>(k);
    const auto vel = v.at<std::array<double, 3>>(k);
    const double step_dt = (user_wrist.t[k] - user_wrist.t[k - 1]).to_seconds();
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(vel[i], (b.p_m[i] - a.p_m[i]) / step_dt, 1e-9) << k;
    const auto truth = hand::omega_from_quaternions(a.q, b.q, step_dt);
    const auto om = w.at<std::array<double, 3>>(k);
    // Both second order at the interval's midpoint; the angular rates here are < 2 rad/s.
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(om[i], truth[i], 1e-3 * (1 + dt)) << k << " " << i;
  }
}

// A proxy's reported velocity (hand twist plus the finger's own motion) agrees with the
// difference of its positions over the same interval. Both come from the glove samples'
// backward difference, which the glove's quantisation makes jumpy, so they are compared
// sample by sample (a fresh sample at every activation here): (p_k - p_k-1)/dt = v_k + O(dt)
// (second-order terms of the step).
TEST(Kinematics, ProxyVelocitiesMatchTheirMotion) {
  const TraceData& d = hand_run();
  const Series& s = d.ports.at("hand.proxies");
  // HandModel::proxies() order: palm 0, thumb_distal 3, index_distal 6.
  for (size_t proxy : {0, 3, 6}) {
    double worst = 0;
    for (size_t k = 2; k < s.t.size(); ++k) {
      const auto a = s.at<physics::HandProxies>(k - 1).bodies[proxy];
      const auto b = s.at<physics::HandProxies>(k).bodies[proxy];
      const double dt = (s.t[k] - s.t[k - 1]).to_seconds();
      for (int i = 0; i < 3; ++i)
        worst = std::max(worst, std::abs((b.p_m[i] - a.p_m[i]) / dt - b.v_m_s[i]));
    }
    // Speeds reach ~0.4 m/s; the step's second-order terms stay below 1 cm/s at 120 Hz.
    EXPECT_LT(worst, 1e-2) << proxy;
  }
}

}  // namespace
}  // namespace tactus::test

namespace tactus::test {
namespace {

// Each proxy sits in its link frame as the model says: links[proxy.link] * X_link_proxy is the
// proxy's pose, at every activation (the two come out of the component by separate paths).
TEST(Kinematics, ProxiesSitInTheirLinkFrames) {
  const TraceData& d = hand_run();
  const Series& links = d.ports.at("hand.links");
  const Series& proxies = d.ports.at("hand.proxies");
  const hand::HandModel model;
  ASSERT_EQ(links.t.size(), proxies.t.size());
  for (size_t k = 0; k < links.t.size(); k += 7) {
    const auto L = links.at<std::vector<devices::Pose>>(k);
    const auto P = proxies.at<physics::HandProxies>(k);
    ASSERT_EQ(L.size(), 17u);
    ASSERT_EQ(P.bodies.size(), model.proxies().size());
    for (size_t i = 0; i < P.bodies.size(); ++i) {
      const auto& proxy = model.proxies()[i];
      const devices::Pose& X_WL = L[static_cast<size_t>(proxy.link)];
      const Eigen::Quaterniond q_WL(X_WL.q[0], X_WL.q[1], X_WL.q[2], X_WL.q[3]);
      const auto& X_LP = proxy.X_link_proxy;
      const Eigen::Vector3d p = to_eigen(X_WL.p_m) + q_WL * to_eigen(X_LP.p_m);
      const Eigen::Quaterniond q = q_WL * to_eigen(X_LP.q);
      for (int a = 0; a < 3; ++a) EXPECT_NEAR(P.bodies[i].p_m[a], p[a], 1e-12) << k << " " << i;
      EXPECT_NEAR(std::abs(q.normalized().dot(Eigen::Quaterniond(
                      P.bodies[i].q[0], P.bodies[i].q[1], P.bodies[i].q[2], P.bodies[i].q[3]))),
                  1.0, 1e-12)
          << k << " " << i;
    }
  }
}

}  // namespace
}  // namespace tactus::test

namespace tactus::test {
namespace {

// The hand's velocity against the path's: the scripted user moves the wrist 0.3 m along x in
// 1 s on a minimum-jerk path, its poses at user_Hz, seen by the tracker at tracker_Hz (its
// instance's rate; the FASTRAK updates at 120 Hz with one receiver) and read by the 200 Hz hand.
// Dated by their stamps, the hand's velocity is the path's at the midpoint of the last two
// samples when each sample sees the pose of its own instant. The largest error, and how many
// of the hand's outputs were checked.
struct VelocityCheck {
  double worst_m_s = 0;
  int checked = 0;
};
VelocityCheck tracked_velocity(int user_Hz, int tracker_Hz, const std::string& name) {
  const std::string trace = temp_path(name);
  System sys = make_system(std::string(R"(
run: {duration: 1 s}
instances:
  - name: user
    impl: user.scripted
    rate: )") + std::to_string(user_Hz) +
                           R"( Hz
    params:
      keyframes:
        - {at: 0 s, wrist: {p_m: [0.30, 0.00, -0.15]}}
        - {at: 1 s, wrist: {p_m: [0.60, 0.00, -0.15]}}
  - {name: glove, impl: glove.sim, rate: 100 Hz, params: {noise_counts: 0}}
  - {name: tracker, impl: tracker.sim, rate: )" +
                           std::to_string(tracker_Hz) +
                           R"( Hz, params: {noise_m: 0, noise_rad: 0}}
  - {name: hand, impl: hand.kinematics, rate: 200 Hz, params: {sensors: 18}}
)" + kWiring);
  run_system(sys, trace);
  const TraceData d = read_trace(trace);
  const Series& v = d.ports.at("hand.v_m_s");
  const Series& s = d.ports.at("tracker.station1");
  EXPECT_EQ(v.t.size(), 200u);
  VelocityCheck out;
  size_t j = 0;  // the tracker's latest activation at or before the hand's
  for (size_t k = 0; k < v.t.size(); ++k) {
    while (j + 1 < s.t.size() && s.t[j + 1] <= v.t[k]) ++j;
    if (j == 0 || s.t[j] > v.t[k]) continue;
    const int64_t a_ns = s.at<devices::TrackerSample>(j - 1).sample_time_ns;
    const int64_t b_ns = s.at<devices::TrackerSample>(j).sample_time_ns;
    const double tau = 0.5 * static_cast<double>(a_ns + b_ns) * 1e-9;
    const double truth = 0.3 * 30 * tau * tau * (1 - tau) * (1 - tau);  // 0.3 s'(τ)
    out.worst_m_s = std::max(out.worst_m_s, std::abs(v.at<std::array<double, 3>>(k)[0] - truth));
    ++out.checked;
  }
  return out;
}

// Poses at 600 Hz (a common multiple of the glove's 100 Hz and the tracker's rates, so every
// tracker sample sees the pose of its own instant): within 1 % of the peak speed with the
// tracker at 60 Hz (the user schedules) and at 120 Hz (throw_sim.yaml). Dated by the 200 Hz
// activations that first see them, the samples would be 15 or 20 ms apart instead of 16.7 ms:
// up to 20 % off.
TEST(Kinematics, VelocityIsDatedByTheTrackerSamples) {
  const double peak_m_s = 1.875 * 0.3;  // s'(1/2) = 15/8
  for (const int tracker_Hz : {60, 120}) {
    const VelocityCheck c =
        tracked_velocity(600, tracker_Hz, "hand_rates_" + std::to_string(tracker_Hz) + ".trace");
    EXPECT_LT(c.worst_m_s, 0.01 * peak_m_s) << tracker_Hz;
    EXPECT_GT(c.checked, 190) << tracker_Hz;
  }
}

// Poses at 100 Hz seen at 60 Hz: a sample holds a pose up to 10 ms old, so successive samples
// cover one or two of the user's steps and the velocity beats (between 2.4 and 4.8 m/s in a
// 4 m/s stroke: docs/experiments.md, "The throw (sixth session)").
TEST(Kinematics, PosesAt100HzSeenAt60HzBeat) {
  const double peak_m_s = 1.875 * 0.3;
  EXPECT_GT(tracked_velocity(100, 60, "hand_beat.trace").worst_m_s, 0.2 * peak_m_s);
}

}  // namespace
}  // namespace tactus::test
