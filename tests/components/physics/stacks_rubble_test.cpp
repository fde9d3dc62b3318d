// Rubble (docs/scenes.md, "Stacks"): a stack with a body that moved faster than 0.25 m/s in
// the last 2 s takes one step with friction anchors, not the stack's inner steps. Its cost, in
// OdeWorld::joint_steps (the joints of the awake bodies summed over every ODE step: a
// deterministic unit, not the wall clock), against the world without the stack rule
// (stack_substeps 1). The standing towers and walls keep their drift bounds: stacks_test.cpp.
#include <cstdint>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "components/physics/ode_world.h"
#include "components/physics/scene.h"
#include "tests/support/physics_support.h"

namespace tactus {
namespace {

// joint_steps after `seconds` at 5 ms with stack_substeps `stack_substeps` (sleeping on, as
// by default).
uint64_t work(const std::string& scene_text, int stack_substeps, double seconds) {
  const physics::Scene scene = physics::parse_scene(scene_text, "rubble.yaml", {});
  physics::WorldParams params;
  params.stack_substeps = stack_substeps;
  physics::OdeWorld world(scene, params);
  for (int k = 0; k < static_cast<int>(seconds / 0.005); ++k)
    world.step(0.005, static_cast<unsigned long>(k));
  return world.joint_steps();
}

// The defaults' work over the old world's, printed as `label`.
double cost_factor(const std::string& label, const std::string& scene, double seconds) {
  const double with = static_cast<double>(work(scene, 4, seconds));
  const double without = static_cast<double>(work(scene, 1, seconds));
  std::printf("  %s: %.0f joint steps at the defaults, %.0f without the rule (%.2fx)\n",
              label.c_str(), with, without, with / without);
  return with / without;
}

TEST(StacksRubble, AWallKnockedDownByABallCostsAtMostATenthMoreThanWithoutTheRule) {
  // The 4-row wall (22 bricks) hit by a 5 kg ball at 8 m/s, 3 s: 0.86x (the anchored rubble
  // comes to rest and sleeps sooner). Standing, before the hit, it is a stack of 2 inner steps
  // (the wall alone for 0.2 s: 2.36x).
  const std::string scene = test::wall_scene(4) +
                            "  - {name: ball, shape: sphere, radius_m: 0.1, mass_kg: 5, "
                            "p_m: [-1, 0, 0.25], v_m_s: [8, 0, 1]}\n";
  EXPECT_LT(cost_factor("wall hit by a ball", scene, 3.0), 1.1);
  EXPECT_GT(cost_factor("the wall standing, 0.2 s", test::wall_scene(4), 0.2), 2.0);
}

TEST(StacksRubble, BricksDroppedInAHeapCostAtMostATenthMoreThanWithoutTheRule) {
  // 12 bricks dropped from 0.3 to 1.4 m, each 0.1 m above the last and turned 20 degrees
  // further, onto a heap, 3 s: 0.71x.
  std::string scene = "static:\n  - {name: ground, shape: plane, normal: [0, 0, 1]}\nbodies:\n";
  for (int k = 0; k < 12; ++k)
    scene += "  - {name: b" + std::to_string(k) +
             ", shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, p_m: [" +
             std::to_string(0.02 * (k % 3)) + ", 0, " + std::to_string(0.3 + 0.1 * k) +
             "], rpy_deg: [0, 0, " + std::to_string(20 * k) + "]}\n";
  EXPECT_LT(cost_factor("bricks dropped in a heap", scene, 3.0), 1.1);
}

}  // namespace
}  // namespace tactus
