// Helpers for the contact-solver tests: scene files in the test's temporary folder, runs of
// one physics.ode instance read back from the trace, and the brick wall.
#pragma once

#include <cmath>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "components/kernel/trace.h"
#include "components/physics/types.h"
#include "tests/support/run_helpers.h"

namespace tactus::test {

using physics::BodyState;
constexpr double kG = 9.81;

inline std::string write(const std::string& name, const std::string& text) {
  const std::string path = temp_path(name);
  std::ofstream(path) << text;
  return path;
}

// Runs a one-instance schedule of physics.ode on `scene` for `duration` and returns every
// committed state of `body`, one per 5 ms step; `params` as for scene_system.
struct Run {
  std::vector<std::pair<Time, BodyState>> states;
  RunResult result;
};

// A schedule with one physics.ode instance "world" on `scene` (written to a file), extra
// parameters such as ", max_speed_m_s: 10", and `extra` schedule text (more instances, a
// timeline) after the instance.
inline System scene_system(const std::string& scene, const std::string& duration,
                           const std::string& params = "", const std::string& extra = "") {
  const std::string scene_file = write("scene.yaml", scene);
  return make_system("run: {duration: " + duration + "}\n" +
                     "instances:\n  - {name: world, impl: physics.ode, params: {scene: " +
                     scene_file + params + "}}\n" + extra);
}

inline Run run_scene(const std::string& scene, const std::string& duration, const std::string& body,
                     const std::string& extra = "", const std::string& params = "") {
  System sys = scene_system(scene, duration, params, extra);
  const std::string trace = temp_path("run.trace");
  Run out;
  out.result = run_system(sys, trace);
  TraceReader r(trace);
  const int port = r.header().find("world." + body);
  EXPECT_GE(port, 0) << body;
  TraceInstant in;
  while (r.next(in))
    for (const auto& [p, bytes] : in.values)
      if (static_cast<int>(p) == port) {
        ByteReader br(bytes);
        BodyState s;
        decode(br, s);
        out.states.emplace_back(in.t, s);
      }
  return out;
}

// A running-bond wall of `rows` rows, 20 × 10 × 10 cm bricks with half bricks closing the odd
// rows (10 rows: 55 boxes), on the ground.
inline std::string wall_scene(int rows = 10) {
  std::string s = "static:\n  - {name: ground, shape: plane, normal: [0, 0, 1]}\nbodies:\n";
  for (int r = 0; r < rows; ++r) {
    std::vector<std::pair<double, double>> pieces;  // centre x, width
    if (r % 2 == 0) {
      for (int c = 0; c < 5; ++c) pieces.push_back({0.2 * c, 0.2});
    } else {
      pieces.push_back({-0.05, 0.1});
      for (int c = 0; c < 4; ++c) pieces.push_back({0.1 + 0.2 * c, 0.2});
      pieces.push_back({0.85, 0.1});
    }
    for (size_t c = 0; c < pieces.size(); ++c)
      s += "  - {name: b" + std::to_string(r) + "_" + std::to_string(c) +
           ", shape: box, size_m: [" + std::to_string(pieces[c].second) +
           ", 0.1, 0.1], density_kg_m3: 500, p_m: [" + std::to_string(pieces[c].first) + ", 0, " +
           std::to_string(0.05 + 0.1 * r) + "]}\n";
  }
  return s;
}

// The wall, a 5 kg ball thrown at it and a lift (a platform on a vertical slider held by a
// preloaded spring), with `extra` body lines added after the platform: a scene whose contacts,
// joint, spring and sleeping all cross a checkpoint taken mid-run.
inline std::string wall_ball_lift_scene(const std::string& extra = "") {
  return wall_scene() +
         "  - {name: ball, shape: sphere, radius_m: 0.1, mass_kg: 5, p_m: [-2, 0, 0.3], "
         "v_m_s: [8, 0, 1]}\n"
         "  - {name: platform, shape: box, size_m: [0.5, 0.5, 0.05], mass_kg: 2, "
         "p_m: [3, 0, 0.5]}\n" +
         extra +
         "joints:\n  - {name: lift, type: slider, bodies: [platform, world], axis: [0, 0, 1]}\n"
         "springs:\n  - {body: platform, axis: [0, 0, 1], counterbalance_kg: 2, k_N_m: 500, "
         "x0_m: 0.5, c_N_s_m: 20}\n";
}

}  // namespace tactus::test
