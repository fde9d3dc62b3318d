// grasp.coupling's options (coupling.h): gravity_compensation (no sag), compound (a handle
// welded to a board: the compound's mass and inertia in the rule, the hold and the release)
// (velocity_window: velocity_window_test.cpp).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <string>

#include "components/geometry/spatial.h"
#include "components/kernel/value.h"
#include "tests/support/device_support.h"

namespace tactus::test {
namespace {

using physics::BodyState;

// A 6 cm, 0.2 kg box at (0, 0, 0.5); a tray: a 0.1 kg handle at (1, 0, 0.5) welded to a
// 0.4 kg board whose centre is 12 cm further along x; a door hinged to the world beside them
// (a joint to the world is not followed, and nothing joins it to the tray).
std::string scene_file() {
  const std::string path = temp_path("options_scene.yaml");
  std::ofstream(path) << R"(bodies:
  - {name: box, shape: box, size_m: [0.06, 0.06, 0.06], mass_kg: 0.2, p_m: [0, 0, 0.5]}
  - {name: handle, shape: box, size_m: [0.1, 0.03, 0.03], mass_kg: 0.1, p_m: [1, 0, 0.5]}
  - {name: board, shape: box, size_m: [0.14, 0.2, 0.01], mass_kg: 0.4, p_m: [1.12, 0, 0.5]}
  - {name: door, shape: box, size_m: [0.02, 0.02, 0.02], mass_kg: 1, p_m: [3, 0, 0.5]}
joints:
  - {name: weld, type: fixed, bodies: [handle, board]}
  - {name: door, type: hinge, bodies: [door, world], anchor_m: [3, 0, 0.4], axis: [0, 1, 0]}
static:
  - {name: ground, shape: plane, normal: [0, 0, 1], offset_m: -10}
)";
  return path;
}

// The world and a coupling holding `object` from the start, the palm fixed above it, the
// hand's velocity given by `v`, `w` (the inputs' defaults) and a timeline.
std::string schedule(const std::string& object, const std::string& params,
                     const std::string& v = "0, 0, 0", const std::string& w = "0, 0, 0",
                     const std::string& timeline = "") {
  const std::string scene = scene_file();
  const std::string x = object == "box" ? "0" : "1";
  return "run: {duration: 1 s}\ninstances:\n"
         "  - {name: world, impl: physics.ode, params: {scene: " +
         scene +
         ", sleep_steps: 0}}\n"
         "  - name: couple\n    impl: grasp.coupling\n    params: {scene: " +
         scene + ", object: " + object + params +
         "}\n"
         "    defaults:\n      grasp: [1, 0, 0, 0, 0]\n"
         "      palm: [" +
         x + ", 0, 0.58, 1, 0, 0, 0]\n      wrist: [" + x +
         ", -0.05, 0.6, 1, 0, 0, 0]\n"
         "      v_m_s: [" +
         v + "]\n      w_rad_s: [" + w +
         "]\n"
         "connections:\n  - world." +
         object + " -> couple.object\n  - couple.wrench -> world." + object + "_wrench\n" +
         (params.find("compound: true") != std::string::npos
              ? "  - couple.board_wrench -> world.board_wrench\n"
              : "") +
         timeline;
}

TraceData run_trace(const std::string& yaml, const std::string& name) {
  const std::string trace = temp_path(name);
  System sys = make_system(yaml, "options.yaml");
  run_system(sys, trace);
  return read_trace(trace);
}

// How far the held body hangs below its target after 1 s (m).
double sag_m(const std::string& object, const std::string& params) {
  const TraceData d = run_trace(schedule(object, params), "sag.trace");
  const size_t last = d.ports.at("world." + object).t.size() - 1;
  return d.ports.at("couple.target").at<BodyState>(last).p_m[2] -
         d.ports.at("world." + object).at<BodyState>(last).p_m[2];
}

// With gravity_compensation the box hangs at its place, to 1e-9 m (rounding of −m g / m
// against g; measured 0), in both forms; without, m g/k_T = 1.962 mm below.
TEST(CouplingOptions, GravityCompensationRemovesTheSag) {
  for (const char* integration : {"explicit", "implicit"}) {
    const std::string p = std::string(", integration: ") + integration;
    EXPECT_NEAR(sag_m("box", p), 0.2 * 9.81 / 1000, 1e-9) << integration;
    EXPECT_LT(std::abs(sag_m("box", p + ", gravity_compensation: true")), 1e-9) << integration;
  }
}

// The rule sees the compound: alone, the handle's smallest moment 1.5e-5 kg m² makes the
// default rotational gains unstable; with `compound` the message names M = 0.5 kg and the
// tray's inertia about the handle's centre.
TEST(CouplingOptions, TheStabilityRuleUsesTheCompoundsMassAndInertia) {
  const std::string alone = spec_error(schedule("handle", ""), "options.yaml");
  EXPECT_NE(alone.find("explicit integration is unstable for 'handle' (smallest principal "
                       "moment I = 1.5e-05 kg m^2)"),
            std::string::npos)
      << alone;
  EXPECT_EQ(spec_error(schedule("handle", ", compound: true"), "options.yaml"), "");
  const std::string heavy =
      spec_error(schedule("handle", ", compound: true, k_T_N_m: 80000"), "options.yaml");
  EXPECT_NE(heavy.find("unstable for 'handle' (m = 0.5 kg)"), std::string::npos) << heavy;
}

// With compound and gravity_compensation the tray hangs at its place (to 1e-6 m and 1e-4
// rad, measured 0 and 0: each body's weight is carried on its own wrench, the weld carries
// nothing; through the weld it was 8.6e-6 rad); compensating the handle's weight alone leaves
// the board's: the tray sags and turns away (measured 4 mm and 0.7 rad; bounds 1 mm, 0.1 rad).
TEST(CouplingOptions, TheCompoundsWeightIsCarried) {
  const auto hang = [](const std::string& params) {
    const TraceData d = run_trace(schedule("handle", params), "tray.trace");
    const Series& e = d.ports.at("couple.error");
    return e.at<std::array<double, 2>>(e.t.size() - 1);
  };
  const std::array<double, 2> both = hang(", compound: true, gravity_compensation: true");
  EXPECT_LT(both[0], 1e-6);
  EXPECT_LT(both[1], 1e-4);
  const std::array<double, 2> own = hang(", gravity_compensation: true, integration: implicit");
  EXPECT_GT(own[0], 1e-3);
  EXPECT_GT(own[1], 0.1);
}

// Released at 400 ms from a hand moving at v = (0.3, 0, 0.2) m/s, without turning and turning
// at ω = (0, 0, 1.5) rad/s about the wrist, the tray held level (gravity_compensation): one
// step later the handle and the board move with the hand's rigid motion at their own centres
// of mass within 1 % of their speed, and turn with ω to within 1 % of the speed over the
// board's 12 cm (measured 3.2e-5 and 4.7e-4: each body gets its own release wrench). Without
// the compensation the tray hangs 0.7 rad turned and swings at 3.5 rad/s when released: within
// 2 % (measured 1.1 %: the weld gives a little under that swing). Through the weld (the
// compound's wrench on the handle alone, the first version) it was 3.7 % off, 1.6 % with 1000
// QuickStep iterations. The handle's own mass (no compound) leaves the tray more than 10 % off.
TEST(CouplingOptions, AReleasedCompoundLeavesWithTheHandsVelocity) {
  const Eigen::Vector3d v(0.3, 0, 0.2), p_wrist(1, -0.05, 0.6);
  for (const Eigen::Vector3d& w : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, 1.5)}) {
    const auto worst = [&](const std::string& params) {
      const TraceData d = run_trace(
          schedule("handle", params + ", integration: implicit", "0.3, 0, 0.2",
                   "0, 0, " + format_number(w[2]),
                   "timeline:\n  - {at: 400 ms, set: couple.grasp, value: [0, 0, 0, 0, 0]}\n"),
          "tray_release.trace");
      double gap = 0;
      for (const char* body : {"world.handle", "world.board"}) {
        const Series& s = d.ports.at(body);
        const size_t r = 80;  // 400 ms
        const BodyState at = s.at<BodyState>(r), after = s.at<BodyState>(r + 1);
        const Eigen::Vector3d v_h = v + w.cross(to_eigen(at.p_m) - p_wrist);
        gap = std::max(gap, (to_eigen(after.v_m_s) - v_h).norm() / v_h.norm());
        gap = std::max(gap, (to_eigen(after.w_rad_s) - w).norm() * 0.12 / v_h.norm());
      }
      return gap;
    };
    EXPECT_LT(worst(", compound: true, gravity_compensation: true"), 0.01) << w.transpose();
    EXPECT_LT(worst(", compound: true"), 0.02) << w.transpose();
    EXPECT_GT(worst(""), 0.1) << w.transpose();
  }
}

}  // namespace
}  // namespace tactus::test
