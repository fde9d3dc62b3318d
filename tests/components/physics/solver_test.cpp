// The contact solver as a component: contact order, diagnostics, bad scenes, excluded pairs,
// models and meshes, determinism and checkpoints.
#include <cmath>
#include <map>
#include <numbers>

#include <gtest/gtest.h>

#include "components/physics/scene.h"
#include "models/scene/import.h"
#include "tests/support/physics_support.h"
#include "tools/app/registry.h"

namespace tactus {
namespace {

using physics::BodyState;
using test::kG;
using test::run_scene;
using test::wall_scene;
using test::write;

TEST(Determinism, PhysicsGivesTheSameDigestForTheSameSeed) {
  const std::string scene =
      wall_scene() + R"(  - {name: ball, shape: sphere, radius_m: 0.1, mass_kg: 5,
     p_m: [-2, 0, 0.3], v_m_s: [8, 0, 1]}
)";
  const auto a = run_scene(scene, "3 s", "ball"), b = run_scene(scene, "3 s", "ball");
  EXPECT_EQ(a.result.digest, b.result.digest);
  // The ball really hit the wall (otherwise equal digests prove little).
  EXPECT_LT(a.states.back().second.v_m_s[0], 6.0);
}

TEST(Contacts, AreReportedInCanonicalOrderWithUnitNormals) {
  System sys = test::scene_system(R"(
static:
  - {name: ground, shape: plane, normal: [0, 0, 1]}
bodies:
  - {name: a, shape: box, size_m: [0.2, 0.2, 0.2], mass_kg: 1, p_m: [0, 0, 0.1]}
  - {name: b, shape: sphere, radius_m: 0.1, mass_kg: 1, p_m: [0.5, 0, 0.1]}
)",
                                  "0.5 s");
  const std::string trace = test::temp_path("c.trace");
  test::run_system(sys, trace);
  TraceReader r(trace);
  const int port = r.header().find("world.contacts");
  TraceInstant in;
  size_t seen = 0;
  while (r.next(in))
    for (const auto& [p, bytes] : in.values) {
      if (static_cast<int>(p) != port) continue;
      ByteReader br(bytes);
      physics::ContactList list;
      decode(br, list);
      for (size_t i = 0; i < list.contacts.size(); ++i) {
        const auto& c = list.contacts[i];
        EXPECT_LT(c.body1, c.body2);
        EXPECT_NEAR(c.n[0] * c.n[0] + c.n[1] * c.n[1] + c.n[2] * c.n[2], 1.0, 1e-12);
        if (i > 0) {
          const auto& p = list.contacts[i - 1];
          EXPECT_TRUE(std::tie(p.body1, p.body2, p.p_m) <= std::tie(c.body1, c.body2, c.p_m));
        }
        ++seen;
      }
    }
  EXPECT_GT(seen, 100u);  // the box's corners and the sphere rest on the ground throughout
}

TEST(Contacts, ASphereCentredInsideACylinderGetsNoContactRatherThanANaNNormal) {
  // ODE's cylinder-sphere test returns a NaN normal when the sphere's centre lies on the
  // cylinder's axis inside it, which used to abort the step (ODE's quaternion check; found by
  // tests/fuzz/scene_fuzz). Such contacts are left out: the ball falls freely through the post,
  // to rounding (1e-9 m), and the run completes.
  const auto run = run_scene(R"(
static:
  - {name: post, shape: cylinder, radius_m: 0.015, length_m: 0.4, p_m: [0, 0, 0.2]}
bodies:
  - {name: ball, shape: sphere, radius_m: 0.04, mass_kg: 0.15, p_m: [0, 0, 0.3]}
)",
                             "0.1 s", "ball");
  ASSERT_EQ(run.states.size(), 20u);
  const double h = 0.005;
  for (size_t n = 0; n < run.states.size(); ++n) {
    const BodyState& s = run.states[n].second;
    const double k = static_cast<double>(n);
    EXPECT_EQ(s.p_m[0], 0.0);
    EXPECT_EQ(s.p_m[1], 0.0);
    EXPECT_NEAR(s.p_m[2], 0.3 - kG * h * h * k * (k + 1) / 2, 1e-9) << n;
  }
}

TEST(Diagnostics, ASpeedAboveTheLimitStopsTheRunNamingBodyAndTime) {
  System sys = test::scene_system(
      "bodies:\n  - {name: rocket, shape: sphere, radius_m: 0.1, mass_kg: 1, "
      "v_m_s: [0, 0, -9]}\n",
      "1 s", ", max_speed_m_s: 10");
  try {
    test::run_system(sys);
    FAIL() << "ran past the speed limit";
  } catch (const RunError& e) {
    // 9 m/s + 9.81 m/s² t passes 10 m/s during the 21st step (t = 0.105 s).
    const std::string m = e.what();
    const std::string head = "physics 'world': body 'rocket' moves at ";
    const std::string tail = " m/s at 0.105 s, above max_speed_m_s 10";
    ASSERT_EQ(m.substr(0, head.size()), head) << m;
    ASSERT_GT(m.size(), head.size() + tail.size());
    EXPECT_EQ(m.substr(m.size() - tail.size()), tail) << m;
    EXPECT_NEAR(std::stod(m.substr(head.size())), 9.0 + 9.81 * 0.105, 1e-9);
  }
}

TEST(Diagnostics, TunnellingRiskIsReportedOnce) {
  System sys = test::scene_system(
      "bodies:\n  - {name: pellet, shape: sphere, radius_m: 0.01, mass_kg: "
      "0.01, v_m_s: [3, 0, 0]}\ngravity_m_s2: [0, 0, 0]\n",
      "0.2 s", ", ccd: false");
  const auto r = test::run_system(sys);
  // 3 m/s × 5 ms = 15 mm per step, more than the 10 mm radius (without ccd, which would
  // sweep the centre's travel; tunnelling_test.cpp tests the event with it).
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].type, "tunnelling_risk");
  EXPECT_EQ(r.events[0].t.ns, 0);
}

TEST(Scenes, BadInputNamesThePlace) {
  auto error = [](const std::string& scene) {
    const std::string f = write("bad.yaml", scene);
    try {
      test::make_system(
          "run: {duration: 1 s}\ninstances:\n  - {name: w, impl: physics.ode, "
          "params: {scene: " +
          f + "}}\n");
    } catch (const SpecError& e) {
      std::string m = e.what();
      return m.substr(m.find("bad.yaml"));
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("bodies:\n  - {name: b, shape: sphere, radius: 1}\n"),
            "bad.yaml:2:30: unknown key 'radius' in a body; expected one of: name, shape, "
            "radius_m, size_m, length_m, mesh, mesh_scale, mass_kg, density_kg_m3, p_m, q, "
            "rpy_deg, v_m_s, w_rad_s, material, kinematic, region");
  EXPECT_EQ(error("bodies:\n  - {name: b, shape: blob}\n"),
            "bad.yaml:2:22: body 'b': unknown shape 'blob'; expected sphere, box, capsule, "
            "cylinder, mesh");
  EXPECT_EQ(error("bodies:\n  - {name: b, shape: sphere, radius_m: 1, material: ice}\n"),
            "bad.yaml:2:53: body 'b': unknown material 'ice'; materials are: default");
  EXPECT_EQ(error("bodies:\n  - {name: b, shape: box, size_m: [1, 2]}\n"),
            "bad.yaml:2:35: body 'b': size_m: expected a list of 3 numbers, got a list");
  EXPECT_EQ(error("bodies:\n  - {name: b, shape: sphere, radius_m: 1}\njoints:\n  - {name: j, "
                  "type: slider, bodies: [b, floor], axis: [0, 0, 1]}\n"),
            "bad.yaml:4:41: joint 'j': bodies: unknown body 'floor' (or `world`)");
}

TEST(Determinism, PhysicsCheckpointAtHalfTimeRestoresTheSameFinalDigest) {
  // The wall, a thrown ball and a lift (slider joint and spring); by the cut at 1 s some
  // bricks sleep, so contacts, the joint, the spring and the sleep state all cross it.
  const std::string scene_file =
      write("scene.yaml",
            test::wall_ball_lift_scene("  - {name: cube, shape: box, size_m: [0.1, 0.1, 0.1], "
                                       "mass_kg: 1, p_m: [3, 0, 0.6]}\n"));
  const std::string yaml =
      "run: {duration: 2 s, seed: 4}\ninstances:\n  - {name: world, impl: "
      "physics.ode, params: {scene: " +
      scene_file + "}}\n";
  System whole = test::make_system(yaml);
  const auto full = test::run_system(whole);
  EXPECT_EQ(test::resumed_run(yaml, Time{1'000'000'000}).digest, full.digest);
}

TEST(Bunny, TheTriangleMeshDroppedOnTheGroundComesToRestWithoutTunnellingOrExploding) {
  const auto run = run_scene(
      "static:\n  - {name: ground, shape: plane, normal: [0, 0, 1]}\n"
      "bodies:\n  - {name: bunny, shape: mesh, mesh: " +
          test::source_path("models/assets/bunny/bun_zipper_res3.ply") +
          ", density_kg_m3: 500, p_m: [0, 0, 0.5], rpy_deg: [90, 0, 0]}\n",
      "3 s", "bunny");
  // At rest after 2 s: above the ground (its COM is 5.4 cm up on its side) and within 1 mm
  // of where it settled; the mesh-plane contacts still jitter (seen: up to 1.7 cm/s), so the
  // speed bound is 5 cm/s. A tunnelling mesh would fall below z = 0; an exploding one fly.
  double lo = INFINITY, hi = -INFINITY, top_speed = 0;
  for (const auto& [t, s] : run.states) {
    if (t.ns < 2'000'000'000) continue;
    lo = std::min(lo, s.p_m[2]);
    hi = std::max(hi, s.p_m[2]);
    top_speed = std::max(top_speed, std::sqrt(s.v_m_s[0] * s.v_m_s[0] + s.v_m_s[1] * s.v_m_s[1] +
                                              s.v_m_s[2] * s.v_m_s[2]));
  }
  EXPECT_GT(lo, 0.03);
  EXPECT_LT(hi - lo, 1e-3);
  EXPECT_LT(top_speed, 0.05);
}

const char* kStack = R"(
static:
  - {name: ground, shape: plane, normal: [0, 0, 1]}
bodies:
  - {name: low, shape: box, size_m: [0.2, 0.2, 0.1], mass_kg: 1, p_m: [0, 0, 0.05]}
  - {name: high, shape: box, size_m: [0.1, 0.1, 0.1], mass_kg: 1, p_m: [0, 0, 0.3]}
)";

TEST(Collisions, APairCanBeExcludedInTheSceneOrThroughTheInput) {
  // With collisions on, `high` rests on `low` (centre at 0.15 m); excluded, it falls through
  // `low` and rests on the ground (0.05 m). Tolerance 2 mm (contact softness).
  EXPECT_NEAR(run_scene(kStack, "1 s", "high").states.back().second.p_m[2], 0.15, 2e-3);
  EXPECT_NEAR(run_scene(std::string(kStack) + "no_collide: [[low, high]]\n", "1 s", "high")
                  .states.back()
                  .second.p_m[2],
              0.05, 2e-3);
  // Through the input, from 0.5 s on: first it lands on `low`, then drops through it.
  const auto run = run_scene(kStack, "1.5 s", "high",
                             "  - {name: cmd, impl: test.pairs, rate: 200 Hz, params: {a: 0, b: 1, "
                             "from: 0.5 s}}\nconnections: [cmd.pairs -> world.collisions_off]\n");
  for (const auto& [t, s] : run.states) {
    if (t.ns == 495'000'000) {
      EXPECT_NEAR(s.p_m[2], 0.15, 2e-3);
    }
  }
  EXPECT_NEAR(run.states.back().second.p_m[2], 0.05, 2e-3);
}

TEST(Models, AStaticModelBecomesOneTrimeshPerNodeAndHoldsWhatFallsOnIt) {
  // glTF TwoBoxes (Debian assimp-testmodels): two box nodes. The scene turns each into a
  // static trimesh "room/<node path>"; a ball dropped over the first box's centre rests on
  // its top face (the highest z of that part): z = top + r, within 2 mm (contact softness).
  const std::string file = "/usr/share/assimp/models/glTF/TwoBoxes/TwoBoxes.gltf";
  const auto parts = models::node_meshes(models::import_model(file));
  ASSERT_EQ(parts.size(), 2u);
  double cx = 0, cy = 0, top = -INFINITY;
  for (const auto& v : parts[0].vertices) {
    cx += v[0] / static_cast<double>(parts[0].vertices.size());
    cy += v[1] / static_cast<double>(parts[0].vertices.size());
    top = std::max(top, v[2]);
  }
  const std::string scene = "static:\n  - {name: room, shape: model, mesh: " + file +
                            "}\nbodies:\n  - {name: ball, shape: sphere, radius_m: 0.05, "
                            "mass_kg: 0.1, p_m: [" +
                            std::to_string(cx) + ", " + std::to_string(cy) + ", " +
                            std::to_string(top + 0.3) + "]}\n";
  const auto run = run_scene(scene, "2 s", "ball");
  EXPECT_NEAR(run.states.back().second.p_m[2], top + 0.05, 2e-3);
  const physics::Scene parsed = physics::parse_scene(scene, "x.yaml", app::scene_loaders());
  ASSERT_EQ(parsed.bodies.size(), 3u);
  EXPECT_EQ(parsed.bodies[1].name, "room/" + parts[0].name);
  EXPECT_EQ(parsed.bodies[2].name, "room/" + parts[1].name);
}

TEST(Diagnostics, AnEnergyJumpStopsTheRun) {
  // A 1 kN push from 0.1 s on a resting 1 kg ball adds (F h)² / (2 m) = 12.5 J in its first
  // step, above energy_jump_J = 10 (the speed limit is raised out of the way).
  System sys = test::scene_system(
      "bodies:\n  - {name: ball, shape: sphere, radius_m: 0.1, mass_kg: 1}\n"
      "gravity_m_s2: [0, 0, 0]\n",
      "1 s", ", energy_jump_J: 10, max_speed_m_s: 1e9",
      "timeline:\n  - {at: 0.1 s, set: world.ball_wrench, value: [1000, 0, 0, 0, 0, 0]}\n");
  try {
    test::run_system(sys);
    FAIL() << "the jump went unnoticed";
  } catch (const RunError& e) {
    EXPECT_EQ(std::string(e.what()),
              "physics 'world': kinetic energy rose by 12.5 J in the step to 0.105 s, above "
              "energy_jump_J 10");
  }
}

TEST(Models, AnOpenStaticSurfaceNeedsNoVolume) {
  // A single 2 × 2 m quad (two triangles, no volume) as static geometry holds a ball dropped
  // on it: z = r within 2 mm. Only dynamic meshes need mass properties.
  const std::string ply = write("floor.ply",
                                "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\n"
                                "property float y\nproperty float z\nelement face 2\n"
                                "property list uchar int vertex_indices\nend_header\n"
                                "-1 -1 0\n1 -1 0\n1 1 0\n-1 1 0\n3 0 1 2\n3 0 2 3\n");
  const auto run = run_scene("static:\n  - {name: floor, shape: model, mesh: " + ply +
                                 "}\nbodies:\n  - {name: ball, shape: sphere, radius_m: 0.05, "
                                 "mass_kg: 0.1, p_m: [0, 0, 0.3]}\n",
                             "1.5 s", "ball");
  EXPECT_NEAR(run.states.back().second.p_m[2], 0.05, 2e-3);
}

}  // namespace
}  // namespace tactus
