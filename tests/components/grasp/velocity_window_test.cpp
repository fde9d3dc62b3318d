// grasp.coupling's velocity_window (hand_velocity.h): the least-squares hand velocity against
// hand.kinematics' differencing, at the FASTRAK's specification noise (tracker.sim's defaults
// noise_m 8e-4, noise_rad 0.0026, at 60 Hz).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>
#include <vector>

#include "components/geometry/spatial.h"
#include "components/grasp/hand_velocity.h"
#include "tests/support/device_support.h"

namespace tactus::test {
namespace {

// A still hand (tracker.sim's default pose, glove.sim's default posture) holding an object
// 3 cm below its palm from the start, for 10 s: the coupling's target velocity is pure noise,
// and it is what a release gives the object (coupling.h: to 1e-10). RMS over the activations
// after the first 200 ms (the longest window filled), in m/s and rad/s.
struct Noise {
  double v_m_s = 0, w_rad_s = 0;
};

Noise target_noise(int window_ms, int seed) {
  const std::string yaml =
      "run: {duration: 10 s, seed: " + std::to_string(seed) +
      "}\ninstances:\n"
      "  - {name: glove, impl: glove.sim, rate: 100 Hz}\n"
      "  - {name: tracker, impl: tracker.sim, rate: 60 Hz}\n"
      "  - {name: hand, impl: hand.kinematics, rate: 200 Hz, params: {sensors: 18}}\n"
      "  - name: couple\n    impl: grasp.coupling\n"
      "    params: {scene: " +
      source_path("schedules/users/scenes/cube_table.yaml") +
      ", object: cube, velocity_window: " + std::to_string(window_ms) +
      " ms}\n"
      "    defaults:\n      grasp: [1, 0, 0, 0, 0]\n"
      "      object: [0.36, 0, -0.22, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]\n"
      "connections:\n"
      "  - glove.angles_rad -> hand.angles_rad\n"
      "  - glove.sample_time_ns -> hand.glove_time_ns\n"
      "  - tracker.station1 -> hand.tracker\n"
      "  - hand.palm_frame -> couple.palm\n  - hand.wrist -> couple.wrist\n"
      "  - hand.v_m_s -> couple.v_m_s\n  - hand.w_rad_s -> couple.w_rad_s\n";
  const std::string trace = temp_path("window.trace");
  System sys = make_system(yaml, "window.yaml");
  run_system(sys, trace);
  const TraceData d = read_trace(trace);
  const Series& T = d.ports.at("couple.target");
  Noise n;
  size_t count = 0;
  for (size_t i = 0; i < T.t.size(); ++i) {
    if (T.t[i].to_seconds() < 0.2) continue;
    const physics::BodyState s = T.at<physics::BodyState>(i);
    n.v_m_s += to_eigen(s.v_m_s).squaredNorm();
    n.w_rad_s += to_eigen(s.w_rad_s).squaredNorm();
    ++count;
  }
  return {std::sqrt(n.v_m_s / count), std::sqrt(n.w_rad_s / count)};
}

// Over users 1..3 (10 s each, about 100 independent estimates per user at the 100 ms window's
// correlation time), the noise falls with the window, and the recommended 100 ms is below
// 0.025 m/s and 0.08 rad/s, and below a quarter of the differenced velocity's. Measured (RMS,
// seeds 1..5): 0 ms 0.125-0.129 m/s, 0.39-0.41 rad/s; 33 ms 0.075, 0.24; 50 ms 0.042-0.044,
// 0.135; 100 ms 0.017-0.018, 0.054-0.057 (docs/grasp.md).
TEST(VelocityWindow, TheLeastSquaresSlopeQuietsTheTrackersNoise) {
  for (int seed = 1; seed <= 3; ++seed) {
    const Noise raw = target_noise(0, seed), w33 = target_noise(33, seed),
                w50 = target_noise(50, seed), w100 = target_noise(100, seed);
    EXPECT_GT(raw.v_m_s, 0.1) << seed;  // differencing: about sqrt(3) sqrt(2) 0.8 mm 60 /s
    EXPECT_LT(w33.v_m_s, raw.v_m_s) << seed;
    EXPECT_LT(w50.v_m_s, w33.v_m_s) << seed;
    EXPECT_LT(w100.v_m_s, w50.v_m_s) << seed;
    EXPECT_LT(w100.v_m_s, 0.025) << seed;
    EXPECT_LT(w100.v_m_s, raw.v_m_s / 4) << seed;
    EXPECT_LT(w100.w_rad_s, 0.08) << seed;
    EXPECT_LT(w100.w_rad_s, raw.w_rad_s / 4) << seed;
  }
}

std::string window_error(const std::string& value) {
  return spec_error(
      "run: {duration: 1 s}\ninstances:\n  - name: couple\n    impl: grasp.coupling\n"
      "    params: {object: cube, velocity_window: " +
      value + ", scene: " + source_path("schedules/users/scenes/cube_table.yaml") + "}\n");
}

// "    params: {object: cube, velocity_window: " is 44 characters: the value is at column 45.
// A duration has a unit and is not negative.
TEST(VelocityWindow, BadWindowsNameTheirPlace) {
  for (const char* bad : {"-10 ms", "fast", "50"})
    EXPECT_EQ(
        window_error(bad),
        std::string("test.yaml:5:45: instance 'couple', parameter 'velocity_window': "
                    "expected a duration such as '10 s', '5 ms', '250 us' or '100 ns', got '") +
            bad + "'");
}

// The least-squares slope is exact for a constant twist (to 1e-12).
TEST(VelocityWindow, TheLeastSquaresVelocityIsExactForAConstantTwist) {
  const Eigen::Vector3d v(0.2, -0.1, 0.3), w(0.5, -1, 1.5);
  std::vector<devices::Pose> poses;
  const double h = 0.005;
  for (int k = 0; k < 11; ++k) {
    const Eigen::Quaterniond q(Eigen::AngleAxisd(w.norm() * k * h, w.normalized()));
    poses.push_back({to_vec3(Eigen::Vector3d(v * k * h)), {q.w(), q.x(), q.y(), q.z()}});
  }
  const grasp::HandVelocity got = grasp::least_squares_velocity(poses, h);
  EXPECT_LT((to_eigen(got.v_m_s) - v).norm(), 1e-12);
  EXPECT_LT((to_eigen(got.w_rad_s) - w).norm(), 1e-12);
}

}  // namespace
}  // namespace tactus::test
