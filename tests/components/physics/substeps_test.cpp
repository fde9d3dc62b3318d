// physics.ode's `substeps: N` (docs/scenes.md, "Substeps"): N inner steps of step / N per
// exchange, wrenches every inner step, kinematic targets interpolated, contacts merged deepest
// per pair, and checkpoints.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "components/physics/substeps.h"
#include "tests/support/physics_support.h"

namespace tactus {
namespace {

using physics::BodyState;
using physics::Contact;
using test::kG;

TEST(Substeps, FreeFallIsSemiImplicitEulerAtTheInnerStep) {
  // n exchanges of N inner steps of h / N: z = z0 + v0 t - g (h/N)² m (m + 1) / 2, m = N n.
  const auto run = test::run_scene(R"(
bodies:
  - {name: ball, shape: sphere, radius_m: 0.1, mass_kg: 1, p_m: [0, 0, 100], v_m_s: [0, 0, 4]}
)",
                                   "1 s", "ball", "", ", substeps: 4");
  ASSERT_EQ(run.states.size(), 200u);
  const double h = 0.005 / 4;
  for (size_t n = 0; n < run.states.size(); ++n) {
    const double m = 4.0 * static_cast<double>(n), t = run.states[n].first.to_seconds();
    // Rounding of repeated addition over 800 inner steps stays below 1e-9 m.
    EXPECT_NEAR(run.states[n].second.p_m[2], 100 + 4 * t - kG * h * h * m * (m + 1) / 2, 1e-9);
  }
}

TEST(Substeps, AWrenchActsInEveryInnerStep) {
  // 2 N on 1 kg without gravity, set from the timeline: v = 2 t exactly at each exchange
  // (once per exchange would give t / 2 with four inner steps).
  const auto run = test::run_scene(R"(
gravity_m_s2: [0, 0, 0]
bodies:
  - {name: ball, shape: sphere, radius_m: 0.1, mass_kg: 1, p_m: [0, 0, 1]}
)",
                                   "0.5 s", "ball",
                                   "timeline:\n  - {at: 0 s, set: world.ball_wrench, value: [2, "
                                   "0, 0, 0, 0, 0]}\n",
                                   ", substeps: 4");
  ASSERT_FALSE(run.states.empty());
  for (const auto& [t, s] : run.states) EXPECT_NEAR(s.v_m_s[0], 2 * t.to_seconds(), 1e-12);
}

TEST(Substeps, TargetsInterpolateLinearlyAndBySlerpReachingTheTargetExactly) {
  BodyState from, to;
  from.p_m = {0, 0, 0};
  to.p_m = {1, 2, -4};
  const double s = std::sin(std::numbers::pi / 4), c = std::cos(std::numbers::pi / 4);
  to.q = {-c, 0, 0, -s};  // 90 deg about z, given with the sign that takes the long way round
  to.v_m_s = {3, 0, 0};
  const BodyState half = physics::interpolate(from, to, 0.5);
  EXPECT_EQ(half.p_m, (std::array<double, 3>{0.5, 1, -2}));
  const double c8 = std::cos(std::numbers::pi / 8), s8 = std::sin(std::numbers::pi / 8);
  EXPECT_NEAR(half.q[0], c8, 1e-15);  // 45 deg about z by the short arc
  EXPECT_NEAR(half.q[3], s8, 1e-15);
  EXPECT_EQ(half.v_m_s, to.v_m_s);
  const BodyState end = physics::interpolate(from, to, 1.0);
  EXPECT_EQ(end.p_m, to.p_m);
  EXPECT_EQ(end.q, to.q);
}

TEST(Substeps, InnerSeedsStartFromTheExchangesSeed) {
  EXPECT_EQ(physics::inner_seed(12345, 0), 12345u);
  EXPECT_EQ(physics::inner_seed(12345, 1), 12345u + 2654435769u);
  EXPECT_EQ(physics::inner_seed(0xffffffffUL, 2), (0xffffffffULL + 2 * 2654435769ULL) & 0xffffffff);
}

Contact contact(int b1, int b2, double x, double depth) {
  Contact c;
  c.body1 = b1, c.body2 = b2, c.p_m = {x, 0, 0}, c.depth_m = depth;
  return c;
}

TEST(Substeps, ContactsKeepPerPairTheInnerStepWithTheDeepestContact) {
  // Pair (0,1) is deeper later, (0,2) earlier (a tie keeps the earlier), (1,2) only later.
  std::vector<Contact> acc = {contact(0, 1, 0, 0.001), contact(0, 1, 1, 0.002),
                              contact(0, 2, 0, 0.003), contact(3, 4, 0, 0.001)};
  const std::vector<Contact> later = {contact(0, 1, 2, 0.004), contact(0, 2, 5, 0.003),
                                      contact(1, 2, 0, 0.001)};
  physics::merge_deepest(acc, later);
  ASSERT_EQ(acc.size(), 4u);
  EXPECT_EQ(acc[0].p_m[0], 2);  // (0,1) from the later step, its one contact
  EXPECT_EQ(acc[1].p_m[0], 0);  // (0,2) kept from the earlier on the tie
  EXPECT_EQ(acc[1].body2, 2);
  EXPECT_EQ(acc[2].body1, 1);  // (1,2), in canonical place before (3,4)
  EXPECT_EQ(acc[3].body1, 3);
}

TEST(Substeps, ACheckpointResumesToTheSameDigest) {
  // The wall, a thrown ball and the spring-loaded lift at three substeps, cut at 1 s.
  const std::string scene_file = test::write("scene.yaml", test::wall_ball_lift_scene());
  const std::string yaml =
      "run: {duration: 2 s, seed: 4}\ninstances:\n  - {name: world, impl: "
      "physics.ode, params: {scene: " +
      scene_file + ", substeps: 3}}\n";
  System whole = test::make_system(yaml);
  const auto full = test::run_system(whole);
  const std::string plain =
      "run: {duration: 2 s, seed: 4}\ninstances:\n  - {name: world, impl: "
      "physics.ode, params: {scene: " +
      scene_file + "}}\n";
  System one = test::make_system(plain);
  EXPECT_NE(test::run_system(one).digest, full.digest);  // the substeps do change the run
  EXPECT_EQ(test::resumed_run(yaml, Time{1'000'000'000}).digest, full.digest);
}

TEST(Substeps, ZeroIsRefusedNamingTheParameter) {
  const std::string scene = test::write("scene.yaml", "bodies: []\n");
  const std::string error = test::spec_error(
      "run: {duration: 1 s}\ninstances:\n  - {name: world, impl: physics.ode, "
      "params: {scene: " +
      scene + ", substeps: 0}}\n");
  // The column depends on the length of the temporary scene path.
  EXPECT_EQ(error.substr(0, 12), "test.yaml:3:");
  const std::string rest =
      ": instance 'world', parameter 'substeps': must be at least 1, got 0 — inner steps of "
      "step / substeps per exchange (docs/scenes.md, \"Substeps\")";
  ASSERT_GE(error.size(), rest.size());
  EXPECT_EQ(error.substr(error.size() - rest.size()), rest);
}

}  // namespace
}  // namespace tactus
