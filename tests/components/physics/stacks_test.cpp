// Towers of 0.1 m boxes (0.5 kg) standing on the ground for 10 s at the 5 ms exchange step with
// sleeping off (sleep_steps: 0): the top box's largest displacement from where it started.
// Closed form: it stays put. Also a 4-row brick wall (every brick). Measured tables:
// docs/performance.md, "Physics accuracy (issue 19)".
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/physics_support.h"

namespace tactus {
namespace {

// The top box's largest distance from its start over 10 s; `params` for physics.ode,
// `material` the default material's entry (or empty for the scene default).
double top_drift_m(int boxes, const std::string& params, const std::string& material = "",
                   int seed = 1) {
  std::string scene = material.empty() ? "" : "materials:\n  - " + material + "\n";
  scene += "static:\n  - {name: ground, shape: plane, normal: [0, 0, 1]}\nbodies:\n";
  for (int k = 0; k < boxes; ++k)
    scene += "  - {name: b" + std::to_string(k) +
             ", shape: box, size_m: [0.1, 0.1, 0.1], density_kg_m3: 500, p_m: [0, 0, " +
             std::to_string(0.05 + 0.1 * k) + "]}\n";
  // The seed rides in the run entry, {duration: 10 s, seed: N}: it reorders QuickStep's rows.
  const auto run =
      test::run_scene(scene, "10 s, seed: " + std::to_string(seed), "b" + std::to_string(boxes - 1),
                      "", ", sleep_steps: 0" + params);
  EXPECT_EQ(run.states.size(), 2000u);
  double worst = 0;
  const double z0 = 0.05 + 0.1 * (boxes - 1);
  for (const auto& [t, s] : run.states)
    worst = std::max(worst, std::hypot(s.p_m[0], s.p_m[1], s.p_m[2] - z0));
  return worst;
}

double worst_over_seeds_m(int boxes, const std::string& params, const std::string& material = "") {
  double worst = 0;
  for (int seed = 1; seed <= 3; ++seed)
    worst = std::max(worst, top_drift_m(boxes, params, material, seed));
  return worst;
}

// The largest displacement of any brick of a 4-row running-bond wall (22 bricks,
// test::wall_scene) from where it started, over 10 s with sleeping off.
double wall_drift_m(const std::string& params, int seed = 1) {
  System sys = test::scene_system(test::wall_scene(4), "10 s, seed: " + std::to_string(seed),
                                  ", sleep_steps: 0" + params);
  const std::string trace = test::temp_path("wall.trace");
  test::run_system(sys, trace);
  TraceReader r(trace);
  std::map<uint32_t, physics::BodyState> start;
  double worst = 0;
  TraceInstant in;
  while (r.next(in))
    for (const auto& [p, bytes] : in.values) {
      if (r.header().ports[p].type != "physics.BodyState") continue;
      ByteReader br(bytes);
      physics::BodyState s;
      decode(br, s);
      const auto& s0 = start.try_emplace(p, s).first->second;
      worst = std::max(
          worst, std::hypot(s.p_m[0] - s0.p_m[0], s.p_m[1] - s0.p_m[1], s.p_m[2] - s0.p_m[2]));
    }
  EXPECT_EQ(start.size(), 22u);
  return worst;
}

// The wall's drift with `params` (seed 1), printed as `label`.
double printed_wall_drift_m(const std::string& label, const std::string& params) {
  const double d = wall_drift_m(params);
  std::printf("  wall, %s: %.3f mm\n", label.c_str(), 1e3 * d);
  return d;
}

// Towers of 5 and 10 boxes within 1 mm for seeds 1-3 with `params`.
void expect_towers_within_a_millimetre(const std::string& params) {
  EXPECT_LT(worst_over_seeds_m(5, params), 1e-3);
  EXPECT_LT(worst_over_seeds_m(10, params), 1e-3);
}

TEST(Stacks, ABrickWallStandsWithinAMillimetreAtFourSubstepsOfAHundredIterations) {
  // Seed 1 (0.14 mm; seeds 1-3 measured in docs/performance.md): 30 s of the test's time.
  EXPECT_LT(printed_wall_drift_m("4 substeps x 100 iterations", ", iterations: 100, substeps: 4"),
            1e-3);
}

TEST(Stacks, TheDefaultsLetTheWallCreepBeyondAMillimetre) {
  // Measured, not wished (docs/performance.md): QuickStep's 20 iterations at 5 ms.
  EXPECT_GT(printed_wall_drift_m("defaults", ""), 1e-3);
}

TEST(Stacks, FourSubstepsOfAHundredIterationsHoldTowersOfFiveAndTenWithinAMillimetre) {
  // The cheapest combination measured that holds both towers under 1 mm for seeds 1-3
  // (0.15 mm and 0.84 mm at worst); 8 substeps of 50 iterations cost the same and give 0.34
  // and 0.95 mm.
  expect_towers_within_a_millimetre(", iterations: 100, substeps: 4");
}

TEST(Stacks, TheDefaultsAndFourSubstepsOfFiftyIterationsDoNot) {
  // Seed 1 only (the worst of seeds 1-3 is in the docs): the defaults creep by centimetres.
  EXPECT_GT(top_drift_m(10, ""), 0.01);
  EXPECT_GT(worst_over_seeds_m(10, ", iterations: 50, substeps: 4"), 1e-3);
}

TEST(Stacks, FrictionAnchorsHoldTheWallWithinAMillimetreAtOneSubstep) {
  // Seed 1 (0.67 mm at worst over seeds 1-3; 6.6 mm without anchors, above).
  EXPECT_LT(printed_wall_drift_m("friction anchors", ", friction_anchor: true"), 1e-3);
}

TEST(Stacks, FrictionAnchorsAndFourSubstepsHoldTowersOfFiveAndTenWithinAMillimetre) {
  // 0.08 and 0.45 mm at worst over seeds 1-3, at 5× the plain step's cost (docs/performance.md;
  // 3 substeps give 0.12 and 0.98 mm).
  expect_towers_within_a_millimetre(", friction_anchor: true, substeps: 4");
}

TEST(Stacks, FrictionAnchorsAloneDoNotHoldTheTenBoxTower) {
  // Seed 1: they take back the slips, not the compression of a column whose weight 20
  // QuickStep iterations do not carry down (10 mm at worst over seeds 1-3, 1.2 mm for 5 boxes).
  EXPECT_GT(top_drift_m(10, ", friction_anchor: true"), 1e-3);
}

}  // namespace
}  // namespace tactus
