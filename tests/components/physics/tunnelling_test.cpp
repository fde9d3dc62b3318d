// Fast bodies against a thin wall (components/physics/ccd.h, docs/scenes.md "Fast bodies"): a
// ball 2 cm across thrown at 10-80 m/s at a 1 cm wall at the paper's 5 ms step, at several
// angles, hit points and phases of the step, never passes it and rebounds with the wall's
// restitution; a ball that misses is untouched; the run is deterministic and checkpointable.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "components/physics/ode_world.h"
#include "components/physics/scene.h"
#include "tests/support/physics_support.h"

namespace tactus {
namespace {

using physics::OdeWorld;

constexpr double kStep_s = 0.005;
constexpr double kRadius_m = 0.01;     // the ball: 2 cm across
constexpr double kHalfWall_m = 0.005;  // the wall: 1 cm thick, its faces at x = ±5 mm
constexpr double kRestitution = 0.5;
constexpr double kReboundTolerance = 1e-3;  // relative, on the normal rebound speed (3e-5 seen)

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string vec(const Vec3& v) {
  return "[" + number(v[0]) + ", " + number(v[1]) + ", " + number(v[2]) + "]";
}

// The wall spans y and z in [-0.5, 0.5] m; gravity pulls along -z, along the wall.
// `body` is the thrown body's shape and pose keys; `extra` more scene text.
std::string wall_scene(const Vec3& p_m, const Vec3& v_m_s,
                       const std::string& body = "shape: sphere, radius_m: " + number(kRadius_m),
                       const std::string& extra = "") {
  return "materials:\n  - {name: wall, restitution: " + number(kRestitution) +
         "}\nstatic:\n  - {name: wall, shape: box, size_m: [" + number(2 * kHalfWall_m) +
         ", 1, 1], material: wall}\nbodies:\n  - {name: ball, " + body +
         ", mass_kg: 0.005, p_m: " + vec(p_m) + ", v_m_s: " + vec(v_m_s) + "}\n" + extra;
}

struct Flight {
  double max_x_m = -INFINITY;  // the ball centre's furthest advance towards and past the wall
  physics::BodyState end;
  size_t swept_steps = 0;
  std::vector<physics::BodyState> states;
};

Flight fly(const std::string& scene_text, bool ccd, int steps) {
  const physics::Scene scene = physics::parse_scene(scene_text, "wall.yaml", {});
  physics::WorldParams params;
  params.ccd = ccd;
  OdeWorld world(scene, params);
  Flight f;
  for (int k = 0; k < steps; ++k) {
    world.step(kStep_s, static_cast<unsigned long>(k));
    f.states.push_back(world.state(0));
    f.max_x_m = std::max(f.max_x_m, f.states.back().p_m[0]);
    f.swept_steps += world.swept();
  }
  f.end = f.states.back();
  return f;
}

// A throw at `speed` and `angle_deg` from the wall's normal (in the x-y plane) whose centre
// would touch the wall's near face at height y_hit, starting 0.2 m plus `phase` of a step's
// travel away: the phase moves the impact through the step. Flies to 0.1 s after the impact.
struct Throw {
  double speed_m_s, angle_deg, y_hit_m, phase;
  Vec3 start_m() const {
    const double a = angle_deg * std::numbers::pi / 180, d = 0.2 + phase * speed_m_s * kStep_s;
    return {-kHalfWall_m - kRadius_m - d * std::cos(a), y_hit_m - d * std::sin(a), 0};
  }
  Vec3 v_m_s() const {
    const double a = angle_deg * std::numbers::pi / 180;
    return {speed_m_s * std::cos(a), speed_m_s * std::sin(a), 0};
  }
  int steps() const {
    const double d = 0.2 + phase * speed_m_s * kStep_s;
    return static_cast<int>(std::ceil(d / v_m_s()[0] / kStep_s)) + 20;
  }
  std::string text() const {
    return number(speed_m_s) + " m/s at " + number(angle_deg) + " deg, y " + number(y_hit_m) +
           " m, phase " + number(phase);
  }
};

std::vector<Throw> throws() {
  std::vector<Throw> out;
  for (double speed : {10.0, 20.0, 40.0, 80.0})
    for (double angle : {0.0, 30.0, 60.0})
      for (double y : {0.0, 0.3})
        for (double phase : {0.0, 0.25, 0.5, 0.77}) out.push_back({speed, angle, y, phase});
  return out;
}

TEST(Tunnelling, AFastBallNeverPassesAThinWallAndReboundsWithItsRestitution) {
  for (const Throw& t : throws()) {
    SCOPED_TRACE(t.text());
    const Flight f = fly(wall_scene(t.start_m(), t.v_m_s()), true, t.steps());
    // The ball goes no deeper than 0.1 r (the sweep aims at 0.05 r; 0.05 r seen).
    EXPECT_LT(f.max_x_m, -kHalfWall_m - 0.9 * kRadius_m);
    // Phase 0 puts the touch at a step's end: no sweep needed, the lucky alignment.
    if (t.phase > 0) {
      EXPECT_GE(f.swept_steps, 1u);
    }
    // ODE's bounce: the normal speed leaves at e times the incoming one.
    const double expected = -kRestitution * t.v_m_s()[0];
    EXPECT_NEAR(f.end.v_m_s[0], expected, kReboundTolerance * std::abs(expected));
  }
}

TEST(Tunnelling, WithoutTheSweepTheSameThrowsPassTheWall) {
  // The scenes are hard: with `ccd: false` most of these balls end up behind the wall (80
  // of the 96 seen).
  int passed = 0;
  for (const Throw& t : throws())
    passed += fly(wall_scene(t.start_m(), t.v_m_s()), false, t.steps()).end.p_m[0] > kHalfWall_m;
  EXPECT_GE(passed, static_cast<int>(throws().size()) * 3 / 4);
}

TEST(Tunnelling, ABallThatMissesTheWallIsUnaffected) {
  // Past the wall's edge by 1 mm, beside it and above it, inside the sweep's bounding box.
  for (const Vec3& p : {Vec3{-0.3, 0.5 + kRadius_m + 0.001, 0}, Vec3{-0.3, 0, 0.52}}) {
    SCOPED_TRACE(vec(p));
    const Flight on = fly(wall_scene(p, {40, 0, 0}), true, 20),
                 off = fly(wall_scene(p, {40, 0, 0}), false, 20);
    EXPECT_EQ(on.swept_steps, 0u);
    ASSERT_EQ(on.states.size(), off.states.size());
    for (size_t k = 0; k < on.states.size(); ++k) {
      EXPECT_EQ(on.states[k].p_m, off.states[k].p_m) << "step " << k;
      EXPECT_EQ(on.states[k].v_m_s, off.states[k].v_m_s) << "step " << k;
    }
    EXPECT_GT(on.end.p_m[0], 0.3);  // it flew on past the wall
  }
}

TEST(Tunnelling, ABallRollingFastOnTheGroundIsNotHeldBack) {
  // 5 m/s on the ground, dropped from 1 mm and from 2 cm: it would land less than r / 2 deep
  // (0.63 m/s × 5 ms = 3.1 mm at most), so its contact handles it, bit for bit as without ccd.
  for (double drop_m : {0.001, 0.02}) {
    SCOPED_TRACE(drop_m);
    const std::string ground = "  - {name: ground, shape: plane, normal: [0, 0, 1]}\n";
    const std::string scene =
        "static:\n" + ground +
        "bodies:\n  - {name: ball, shape: sphere, radius_m: " + number(kRadius_m) +
        ", mass_kg: 0.005, p_m: [0, 0, " + number(kRadius_m + drop_m) + "], v_m_s: [5, 0, 0]}\n";
    const Flight on = fly(scene, true, 100), off = fly(scene, false, 100);
    EXPECT_EQ(on.swept_steps, 0u);
    EXPECT_EQ(on.end.p_m, off.end.p_m);
  }
}

TEST(Tunnelling, ABoxIsSweptWithItsSmallestRadius) {
  // A 2 cm cube at 40 m/s, face on and turned 45 deg about z (its edge 4.1 mm nearer the wall
  // than the swept sphere of 1 cm): it stops at the near face and comes back.
  for (const std::string& turn : {std::string("0"), std::string("45")}) {
    SCOPED_TRACE(turn);
    const Flight f =
        fly(wall_scene({-0.3, 0, 0}, {40, 0, 0},
                       "shape: box, size_m: [0.02, 0.02, 0.02], rpy_deg: [0, 0, " + turn + "]"),
            true, 30);
    EXPECT_LT(f.max_x_m, -kHalfWall_m - 0.9 * kRadius_m);
    EXPECT_LT(f.end.v_m_s[0], 0);
  }
}

TEST(Tunnelling, AWallTheBallDoesNotCollideWithIsNotSweptAgainst) {
  const Flight f =
      fly(wall_scene({-0.3, 0, 0}, {40, 0, 0}, "shape: sphere, radius_m: " + number(kRadius_m),
                     "no_collide:\n  - [ball, wall]\n"),
          true, 20);
  EXPECT_EQ(f.swept_steps, 0u);
  EXPECT_GT(f.end.p_m[0], 3);  // straight through
}

TEST(Tunnelling, TheComponentRunIsDeterministicAndResumesFromACheckpoint) {
  const Throw t{40, 30, 0.1, 0.5};
  const std::string scene = wall_scene(t.start_m(), t.v_m_s());
  const auto a = test::run_scene(scene, "0.1 s", "ball"),
             b = test::run_scene(scene, "0.1 s", "ball");
  EXPECT_EQ(a.result.digest, b.result.digest);
  EXPECT_LT(a.states.back().second.v_m_s[0], 0);  // it bounced
  EXPECT_TRUE(a.result.events.empty());           // a ball is not at risk, however it spins
  // The ball is stopped in the step to 10 ms and bounces in the next: a checkpoint before,
  // between and after resumes to the same digest (the sweep keeps nothing across steps).
  const std::string yaml =
      "run: {duration: 0.1 s}\ninstances:\n  - {name: world, impl: "
      "physics.ode, params: {scene: " +
      test::write("scene.yaml", scene) + "}}\n";
  for (int64_t split_ms : {5, 10, 15})
    EXPECT_EQ(test::resumed_run(yaml, Time{split_ms * 1'000'000}).digest, a.result.digest)
        << split_ms << " ms";
}

TEST(Tunnelling, WithCcdTheRiskEventNamesASpinningThinBody) {
  // A 10 × 10 × 0.4 cm plate spinning at 20 rad/s: its reach changes at up to
  // 20 × (70.7 - 2) mm/s = 1.37 m/s, 6.9 mm per step, more than its 2 mm half-thickness.
  System sys = test::scene_system(
      "bodies:\n  - {name: plate, shape: box, size_m: [0.1, 0.1, 0.004], mass_kg: 0.05, "
      "w_rad_s: [20, 0, 0]}\ngravity_m_s2: [0, 0, 0]\n",
      "0.1 s");
  const auto r = test::run_system(sys);
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].type, "tunnelling_risk");
  EXPECT_EQ(r.events[0].t.ns, 0);
}

TEST(Tunnelling, UnderSubstepsTheRiskIsJudgedOverTheInnerStep) {
  // The same plate at 4 substeps: 6.9 mm / 4 = 1.7 mm of reach per inner step, under its 2 mm
  // half-thickness, so no event; at 3 substeps 2.3 mm, one event.
  const std::string plate =
      "bodies:\n  - {name: plate, shape: box, size_m: [0.1, 0.1, 0.004], mass_kg: 0.05, "
      "w_rad_s: [20, 0, 0]}\ngravity_m_s2: [0, 0, 0]\n";
  System four = test::scene_system(plate, "0.1 s", ", substeps: 4");
  EXPECT_TRUE(test::run_system(four).events.empty());
  System three = test::scene_system(plate, "0.1 s", ", substeps: 3");
  EXPECT_EQ(test::run_system(three).events.size(), 1u);
}

}  // namespace
}  // namespace tactus
