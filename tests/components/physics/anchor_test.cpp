// Friction anchors (components/physics/anchor.h) against closed forms: a push that beats
// friction still slides a box as Coulomb friction says, a rolling ball is not braked, and a run
// with anchors resumes from a checkpoint to the same digest. Stacks: stacks_test.cpp.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "components/physics/ode_world.h"
#include "components/physics/scene.h"
#include "tests/support/physics_support.h"

namespace tactus {
namespace {

constexpr const char* kGround = "static:\n  - {name: ground, shape: plane, normal: [0, 0, 1]}\n";

// Body 0's state after `steps` steps at 5 ms; `force_N` pushes it along x before each step.
physics::BodyState after(const std::string& body, bool anchor, double force_N, int steps) {
  const physics::Scene scene =
      physics::parse_scene(std::string(kGround) + "bodies:\n" + body, "anchor.yaml", {});
  physics::WorldParams params;
  params.sleep_steps = 0;
  params.friction_anchor = anchor;
  physics::OdeWorld world(scene, params);
  for (int k = 0; k < steps; ++k) {
    if (force_N != 0) world.add_wrench(0, {{force_N, 0, 0}, {0, 0, 0}});
    world.step(0.005, 7);
  }
  return world.state(0);
}

TEST(FrictionAnchor, APushThatBeatsFrictionSlidesTheBoxAsCoulombSays) {
  // 1 kg box, mu 0.5 (the default material), 8 N: a = F/m − mu g = 3.095 m/s². ODE's
  // semi-implicit Euler step gives after n steps v = a h n and x = a h² n (n + 1) / 2:
  // 3.095 m/s and 1.5552 m at n = 200; within 0.1 %.
  const std::string box =
      "  - {name: box, shape: box, size_m: [0.1, 0.1, 0.1], mass_kg: 1, p_m: [0, 0, 0.05]}\n";
  const double a = 8.0 - 0.5 * test::kG, h = 0.005, n = 200;
  const physics::BodyState s = after(box, true, 8.0, 200);
  EXPECT_NEAR(s.v_m_s[0], a * h * n, 0.001 * a * h * n);
  EXPECT_NEAR(s.p_m[0], a * h * h * n * (n + 1) / 2, 0.001 * a * h * h * n * (n + 1) / 2);
}

TEST(FrictionAnchor, ABoxPushedBelowFrictionStaysPut) {
  // 4 N < mu m g = 4.905 N: static friction holds it. QuickStep lets it creep 2.5 µm in 1 s;
  // with the anchor 0.4 µm remain.
  const std::string box =
      "  - {name: box, shape: box, size_m: [0.1, 0.1, 0.1], mass_kg: 1, p_m: [0, 0, 0.05]}\n";
  const double with = std::fabs(after(box, true, 4.0, 200).p_m[0]);
  const double without = std::fabs(after(box, false, 4.0, 200).p_m[0]);
  std::printf("  pushed below friction, 1 s: %.3g m with anchors, %.3g m without\n", with, without);
  EXPECT_GT(without, 1e-6);
  EXPECT_LT(with, without / 5);
}

TEST(FrictionAnchor, ARollingBallIsNotBraked) {
  // A 5 cm ball rolling at 1 m/s (ω = v / r): no rolling resistance, so it keeps its speed;
  // anchors change it by less than 1e-4 m/s over 1 s.
  const std::string ball =
      "  - {name: ball, shape: sphere, radius_m: 0.05, mass_kg: 1, p_m: [0, 0, 0.05],"
      " v_m_s: [1, 0, 0], w_rad_s: [0, 20, 0]}\n";
  const physics::BodyState with = after(ball, true, 0, 200), without = after(ball, false, 0, 200);
  EXPECT_NEAR(without.v_m_s[0], 1.0, 1e-3);
  EXPECT_NEAR(with.v_m_s[0], without.v_m_s[0], 1e-4);
}

TEST(FrictionAnchor, ACheckpointResumesToTheSameDigest) {
  // The wall, a thrown ball and the spring-loaded lift, cut at 1 s: the anchors are state.
  const std::string scene_file = test::write("scene.yaml", test::wall_ball_lift_scene());
  const auto yaml = [&](const std::string& params) {
    return "run: {duration: 2 s, seed: 4}\ninstances:\n  - {name: world, impl: "
           "physics.ode, params: {scene: " +
           scene_file + params + "}}\n";
  };
  System whole = test::make_system(yaml(", friction_anchor: true"));
  const auto full = test::run_system(whole);
  System plain = test::make_system(yaml(""));
  EXPECT_NE(test::run_system(plain).digest, full.digest);  // the anchors do change the run
  EXPECT_EQ(test::resumed_run(yaml(", friction_anchor: true"), Time{1'000'000'000}).digest,
            full.digest);
}

}  // namespace
}  // namespace tactus
