// The contact solver against closed-form answers. Each test states its tolerance and why.
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>

#include <gtest/gtest.h>

#include "kernel/trace.h"
#include "physics/scene.h"
#include "physics/types.h"
#include "scene/import.h"
#include "support/run_helpers.h"

namespace tactus {
namespace {

using physics::BodyState;
constexpr double kG = 9.81;

std::string write(const std::string& name, const std::string& text) {
  const std::string path = test::temp_path(name);
  std::ofstream(path) << text;
  return path;
}

// Runs a one-instance schedule of physics.ode on `scene` for `duration` and returns every
// committed state of `body`, one per 5 ms step.
struct Run {
  std::vector<std::pair<Time, BodyState>> states;
  test::RunResult result;
};

Run run_scene(const std::string& scene, const std::string& duration, const std::string& body,
              const std::string& extra = "") {
  const std::string scene_file = write("scene.yaml", scene);
  System sys = test::make_system("run: {duration: " + duration + "}\n" +
                                 "instances:\n  - {name: world, impl: physics.ode, params: "
                                 "{scene: " +
                                 scene_file + "}}\n" + extra);
  const std::string trace = test::temp_path("run.trace");
  Run out;
  out.result = test::run_system(sys, trace);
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

TEST(FreeFall, MatchesSemiImplicitEulerExactlyAndTheParabolaWithinItsBound) {
  // ODE integrates v += g h, then x += v h. After n steps: v = -g n h and
  // z = z0 - g h² n (n + 1) / 2, which is the parabola minus g h t / 2.
  const auto run = run_scene(R"(
bodies:
  - {name: ball, shape: sphere, radius_m: 0.1, mass_kg: 1, p_m: [0, 0, 100], v_m_s: [3, -2, 4]}
)",
                             "2 s", "ball");
  ASSERT_EQ(run.states.size(), 400u);
  const double h = 0.005;
  for (size_t n = 0; n < run.states.size(); ++n) {
    const auto& [t, s] = run.states[n];
    const double tn = t.to_seconds(), k = static_cast<double>(n);
    // Horizontal motion is exact up to rounding of repeated addition (1e-12 m).
    EXPECT_NEAR(s.p_m[0], 3.0 * tn, 1e-12);
    EXPECT_NEAR(s.p_m[1], -2.0 * tn, 1e-12);
    // The discrete closed form, to rounding (1e-9 m over 400 steps).
    EXPECT_NEAR(s.p_m[2], 100.0 + 4.0 * tn - kG * h * h * k * (k + 1) / 2, 1e-9) << n;
    EXPECT_NEAR(s.v_m_s[2], 4.0 - kG * h * k, 1e-9);
    // The continuous parabola, within the integrator's error g h t / 2 (+1e-9).
    const double exact = 100.0 + 4.0 * tn - 0.5 * kG * tn * tn;
    EXPECT_LE(std::fabs(s.p_m[2] - exact), 0.5 * kG * h * tn + 1e-9) << n;
  }
}

// Height of the first apex after the first bounce of a ball dropped from `drop_m`.
double first_rebound_apex(double e, double drop_m) {
  const auto run = run_scene(R"(
materials:
  - {name: rubber, mu: 0.5, restitution: )" +
                                 std::to_string(e) + R"(, bounce_threshold_m_s: 0.01,
     soft_erp: 0.2, soft_cfm: 1e-9}
static:
  - {name: ground, shape: plane, normal: [0, 0, 1], material: rubber}
bodies:
  - {name: ball, shape: sphere, radius_m: 0.05, mass_kg: 0.1, material: rubber,
     p_m: [0, 0, )" + std::to_string(drop_m + 0.05) +
                                 R"(]}
)",
                             "3 s", "ball");
  bool bounced = false;
  double apex = 0;
  for (size_t i = 1; i < run.states.size(); ++i) {
    const double vz = run.states[i].second.v_m_s[2], z = run.states[i].second.p_m[2] - 0.05;
    if (!bounced && vz > 0) bounced = true;
    if (bounced && vz < 0) break;
    if (bounced) apex = std::max(apex, z);
  }
  return apex;
}

TEST(Restitution, ReboundApexIsESquaredTimesTheDropHeight) {
  // Tolerance 3 % of the drop height: the contact is found up to one step (v h = 2.2 cm at
  // 4.4 m/s) after impact, and the apex is sampled every 5 ms (< 0.1 mm near the top).
  for (double e : {0.5, 0.8}) {
    const double apex = first_rebound_apex(e, 1.0);
    EXPECT_NEAR(apex, e * e * 1.0, 0.03) << "e = " << e;
  }
}

std::string incline_scene(double theta_deg, double mu) {
  // A static 10 m slab tilted about y by theta (its top surface through the origin, downhill
  // toward +x), and a 10 cm box resting on it 4 m up the slope, 0.1 mm above the surface.
  const double th = theta_deg * std::numbers::pi / 180.0;
  const double nx = std::sin(th), nz = std::cos(th);   // surface normal
  const double tx = std::cos(th), tz = -std::sin(th);  // downhill direction
  const double up = -4.0, lift = 0.0501;
  auto num = [](double v) { return std::to_string(v); };
  return "materials:\n  - {name: default, mu: " + num(mu) +
         ", soft_erp: 0.2, soft_cfm: 1e-8}\n"
         "static:\n  - {name: slab, shape: box, size_m: [10, 1, 0.2], rpy_deg: [0, " +
         num(theta_deg) + ", 0], p_m: [" + num(-0.1 * nx) + ", 0, " + num(-0.1 * nz) + "]}\n" +
         "bodies:\n  - {name: box, shape: box, size_m: [0.1, 0.1, 0.1], mass_kg: 1, rpy_deg: [0, " +
         num(theta_deg) + ", 0], p_m: [" + num(up * tx + lift * nx) + ", 0, " +
         num(up * tz + lift * nz) + "]}\n";
}

// Distance slid along the slope from t = 0.5 s (settled on the surface) to t = 2.5 s.
double slide_distance(double theta_deg, double mu) {
  const auto run = run_scene(incline_scene(theta_deg, mu), "2.51 s", "box");
  auto at = [&](double t_s) {
    for (const auto& [t, s] : run.states)
      if (std::fabs(t.to_seconds() - t_s) < 1e-9) return s;
    ADD_FAILURE() << "no state at " << t_s;
    return BodyState{};
  };
  const BodyState a = at(0.5), b = at(2.5);
  const double dx = b.p_m[0] - a.p_m[0], dz = b.p_m[2] - a.p_m[2];
  return std::sqrt(dx * dx + dz * dz);
}

TEST(Coulomb, ABoxHoldsBelowTheFrictionAngleAndSlidesAboveIt) {
  const double mu = 0.5;  // friction angle atan(0.5) = 26.57 degrees
  // "Slides iff tan θ > μ", checked on both sides of 26.57°: below, the box holds — it
  // creeps under 5 mm in 2 s (QuickStep's friction rows are not solved exactly) —, above it
  // slides more than 10 cm (the closed form gives 36 cm at 27.5°).
  for (double theta : {20.0, 26.0}) EXPECT_LT(slide_distance(theta, mu), 5e-3) << theta;
  EXPECT_GT(slide_distance(27.5, mu), 0.1);
  // The slide distance over 2 s against ½ g (sin θ − μ cos θ) t², within 3 %.
  for (double theta : {30.0, 35.0}) {
    const double th = theta * std::numbers::pi / 180.0;
    const double a = kG * (std::sin(th) - mu * std::cos(th));
    const auto run = run_scene(incline_scene(theta, mu), "2.01 s", "box");
    const BodyState& s0 = run.states.front().second;
    const BodyState* s2 = nullptr;
    for (const auto& [t, s] : run.states)
      if (t.ns == 2'000'000'000) s2 = &s;
    ASSERT_NE(s2, nullptr);
    const double dx = s2->p_m[0] - s0.p_m[0], dz = s2->p_m[2] - s0.p_m[2];
    const double d = std::sqrt(dx * dx + dz * dz), expected = 0.5 * a * 4.0;
    EXPECT_NEAR(d, expected, 0.03 * expected) << "theta = " << theta;
  }
}

const char* kLift = R"(
static:
  - {name: ground, shape: plane, normal: [0, 0, 1]}
bodies:
  - {name: platform, shape: box, size_m: [0.5, 0.5, 0.05], mass_kg: 2, p_m: [0, 0, 0.5]}
  - {name: cube, shape: box, size_m: [0.1, 0.1, 0.1], mass_kg: 1, p_m: [0, 0, 0.5751]}
joints:
  - {name: lift, type: slider, bodies: [platform, world], axis: [0, 0, 1]}
springs:
  - {body: platform, axis: [0, 0, 1], counterbalance_kg: 2, k_N_m: 500, x0_m: 0.5, c_N_s_m: 20}
)";

TEST(Lift, SinksByMgOverKUnderAMassAndReturnsWhenItIsLifted) {
  // At 3 s the cube is pushed up with 1.5 m g for 0.2 s, then held weightless (m g up), so it
  // leaves the platform for good.
  const auto run = run_scene(kLift, "6 s", "platform", R"(timeline:
  - {at: 3 s, set: world.cube_wrench, value: [0, 0, 14.715, 0, 0, 0]}
  - {at: 3.2 s, set: world.cube_wrench, value: [0, 0, 9.81, 0, 0, 0]}
)");
  auto z_at = [&](int64_t ms) {
    for (const auto& [t, s] : run.states)
      if (t.ns == ms * 1'000'000) return s.p_m[2];
    ADD_FAILURE() << "no state at " << ms << " ms";
    return 0.0;
  };
  const double sink = 0.5 - z_at(2995), expected = 1.0 * kG / 500.0;  // 19.62 mm
  EXPECT_NEAR(sink, expected, 0.02 * expected);                       // within 2 % of m g / k
  EXPECT_NEAR(z_at(5995), 0.5, 1e-3);  // back to the start within 1 mm
}

// A running-bond wall of 10 rows, 20 × 10 × 10 cm bricks with half bricks closing the odd
// rows (55 boxes), on the ground.
std::string wall_scene() {
  std::string s = "static:\n  - {name: ground, shape: plane, normal: [0, 0, 1]}\nbodies:\n";
  for (int r = 0; r < 10; ++r) {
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

TEST(Wall, FiftyFiveBoxesStandTenSecondsWithUnderAMillimetreOfDrift) {
  // Every brick, from its pose at 0.5 s (settled into its soft contacts, under 1.3 mm) to its
  // pose at 10 s, moves less than 1 mm. Resting bricks would creep centimetres at QuickStep's
  // 20 iterations (docs/scenes.md, Sleeping); the wall falls asleep instead.
  const std::string scene_file = write("scene.yaml", wall_scene());
  System sys = test::make_system(
      "run: {duration: 10 s}\ninstances:\n  - {name: world, impl: "
      "physics.ode, params: {scene: " +
      scene_file + "}}\n");
  const std::string trace = test::temp_path("wall.trace");
  test::run_system(sys, trace);
  TraceReader r(trace);
  std::map<uint32_t, std::pair<BodyState, BodyState>> first_last;
  TraceInstant in;
  while (r.next(in))
    for (const auto& [p, bytes] : in.values) {
      if (r.header().ports[p].type != "physics.BodyState") continue;
      ByteReader br(bytes);
      BodyState s;
      decode(br, s);
      if (in.t.ns < 500'000'000) continue;
      auto [it, fresh] = first_last.try_emplace(p, s, s);
      it->second.second = s;
    }
  ASSERT_EQ(first_last.size(), 55u);
  double worst = 0;
  for (const auto& [p, fl] : first_last) {
    double d2 = 0;
    for (int k = 0; k < 3; ++k)
      d2 += (fl.second.p_m[k] - fl.first.p_m[k]) * (fl.second.p_m[k] - fl.first.p_m[k]);
    worst = std::max(worst, std::sqrt(d2));
  }
  EXPECT_LT(worst, 1e-3);
}

TEST(Wall, SleepingBricksWakeWhenHit) {
  // The same wall, asleep by then, hit at 1.47 s by a 5 kg ball lobbed from 7 m: the brick it
  // strikes (row 5) must be knocked out of place.
  const auto run =
      run_scene(wall_scene() + R"(  - {name: ball, shape: sphere, radius_m: 0.1, mass_kg: 5,
     p_m: [-7, 0, 0.8], v_m_s: [4.7, 0, 7]}
)",
                "3 s", "b5_2");
  const BodyState& a = run.states.front().second;
  const BodyState& b = run.states.back().second;
  EXPECT_GT(std::fabs(b.p_m[0] - a.p_m[0]) + std::fabs(b.p_m[2] - a.p_m[2]), 0.05);
}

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
  const std::string scene_file = write("scene.yaml", R"(
static:
  - {name: ground, shape: plane, normal: [0, 0, 1]}
bodies:
  - {name: a, shape: box, size_m: [0.2, 0.2, 0.2], mass_kg: 1, p_m: [0, 0, 0.1]}
  - {name: b, shape: sphere, radius_m: 0.1, mass_kg: 1, p_m: [0.5, 0, 0.1]}
)");
  System sys = test::make_system(
      "run: {duration: 0.5 s}\ninstances:\n  - {name: world, impl: "
      "physics.ode, params: {scene: " +
      scene_file + "}}\n");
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

TEST(Diagnostics, ASpeedAboveTheLimitStopsTheRunNamingBodyAndTime) {
  const std::string scene_file =
      write("scene.yaml",
            "bodies:\n  - {name: rocket, shape: sphere, radius_m: 0.1, mass_kg: 1, "
            "v_m_s: [0, 0, -9]}\n");
  System sys = test::make_system(
      "run: {duration: 1 s}\ninstances:\n  - {name: world, impl: "
      "physics.ode, params: {scene: " +
      scene_file + ", max_speed_m_s: 10}}\n");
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
  const std::string scene_file =
      write("scene.yaml",
            "bodies:\n  - {name: pellet, shape: sphere, radius_m: 0.01, mass_kg: "
            "0.01, v_m_s: [3, 0, 0]}\ngravity_m_s2: [0, 0, 0]\n");
  System sys = test::make_system(
      "run: {duration: 0.2 s}\ninstances:\n  - {name: world, impl: "
      "physics.ode, params: {scene: " +
      scene_file + "}}\n");
  const auto r = test::run_system(sys);
  // 3 m/s × 5 ms = 15 mm per step, more than the 10 mm radius.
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
  const std::string scene_file = write(
      "scene.yaml",
      wall_scene() +
          R"(  - {name: ball, shape: sphere, radius_m: 0.1, mass_kg: 5, p_m: [-2, 0, 0.3], v_m_s: [8, 0, 1]}
  - {name: platform, shape: box, size_m: [0.5, 0.5, 0.05], mass_kg: 2, p_m: [3, 0, 0.5]}
  - {name: cube, shape: box, size_m: [0.1, 0.1, 0.1], mass_kg: 1, p_m: [3, 0, 0.6]}
joints:
  - {name: lift, type: slider, bodies: [platform, world], axis: [0, 0, 1]}
springs:
  - {body: platform, axis: [0, 0, 1], counterbalance_kg: 2, k_N_m: 500, x0_m: 0.5, c_N_s_m: 20}
)");
  const std::string yaml =
      "run: {duration: 2 s, seed: 4}\ninstances:\n  - {name: world, impl: "
      "physics.ode, params: {scene: " +
      scene_file + "}}\n";
  System whole = test::make_system(yaml);
  const auto full = test::run_system(whole);
  const std::string ck = test::temp_path("half.ckpt");
  {
    System sys = test::make_system(yaml);
    Executor ex(sys, {"", "test", nullptr});
    ex.initialize();
    ex.run_until(Time{1'000'000'000});
    ex.save_checkpoint(ck);
  }
  System sys = test::make_system(yaml);
  Executor ex(sys, {"", "test", nullptr});
  ex.initialize();
  ex.load_checkpoint(ck);
  ex.run_until(Time{2'000'000'000});
  EXPECT_EQ(ex.digest(), full.digest);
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

TEST(Joints, AHingedPendulumSwingsWithItsPhysicalPeriod) {
  // A 1 kg sphere (r = 2 cm) on a massless-rod hinge 0.5 m below the anchor, released at 5°.
  // T = 2π √(I / (m g L)) with I = m L² + (2/5) m r², × (1 + θ0²/16) for the amplitude:
  // 1.4196 s. Successive passes through the bottom in the same direction (x from − to +)
  // are one period apart; tolerance 1 % (semi-implicit Euler at 5 ms, passes found to a step).
  const double L = 0.5, r = 0.02, th0 = 5.0 * std::numbers::pi / 180.0;
  const auto run = run_scene(
      "bodies:\n  - {name: bob, shape: sphere, radius_m: 0.02, mass_kg: 1, p_m: [" +
          std::to_string(L * std::sin(th0)) + ", 0, " + std::to_string(-L * std::cos(th0)) +
          "]}\njoints:\n  - {name: pivot, type: hinge, bodies: [bob, world], "
          "anchor_m: [0, 0, 0], axis: [0, 1, 0]}\n",
      "3 s", "bob");
  std::vector<double> crossings;  // times where x changes sign from - to +
  for (size_t i = 1; i < run.states.size(); ++i)
    if (run.states[i - 1].second.p_m[0] < 0 && run.states[i].second.p_m[0] >= 0)
      crossings.push_back(run.states[i].first.to_seconds());
  ASSERT_GE(crossings.size(), 2u);
  const double I = L * L + 0.4 * r * r;
  const double T = 2 * std::numbers::pi * std::sqrt(I / (kG * L)) * (1 + th0 * th0 / 16);
  EXPECT_NEAR(crossings[1] - crossings[0], T, 0.01 * T);
}

TEST(Joints, ASliderStopsAtItsLimit) {
  // A box on a vertical slider with its lower stop 0.2 m below the start falls and rests there
  // (within 1 mm: the stop is a soft constraint).
  const auto run = run_scene(R"(
bodies:
  - {name: carriage, shape: box, size_m: [0.1, 0.1, 0.1], mass_kg: 1, p_m: [0, 0, 1]}
joints:
  - {name: rail, type: slider, bodies: [carriage, world], axis: [0, 0, 1], limits: [-0.2, 0.5]}
)",
                             "2 s", "carriage");
  EXPECT_NEAR(run.states.back().second.p_m[2], 0.8, 1e-3);
  for (const auto& [t, s] : run.states) EXPECT_NEAR(s.p_m[0], 0.0, 1e-9);  // stays on the rail
}

TEST(Kinematic, ABodyDrivenFromOutsidePushesADynamicOne) {
  // A kinematic paddle moves along +x at 1 m/s (its target from test.mover); it meets a
  // 0.2 kg box resting 0.3 m ahead after about 0.2 s and pushes it, so the box ends at least
  // 0.5 m further on, moving with the paddle; the paddle itself follows its target exactly.
  const auto run = run_scene(R"(
static:
  - {name: ground, shape: plane, normal: [0, 0, 1]}
bodies:
  - {name: paddle, shape: box, size_m: [0.05, 0.5, 0.2], kinematic: true, p_m: [0, 0, 0.1]}
  - {name: box, shape: box, size_m: [0.1, 0.1, 0.1], mass_kg: 0.2, p_m: [0.3, 0, 0.05]}
)",
                             "1 s", "box",
                             R"(  - {name: hand, impl: test.mover, rate: 200 Hz, params: {z_m: 0.1}}
connections: [hand.pose -> world.paddle_target]
)");
  const BodyState& end = run.states.back().second;
  EXPECT_GT(end.p_m[0], 0.8);
  EXPECT_NEAR(end.v_m_s[0], 1.0, 0.1);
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
  const physics::Scene parsed =
      physics::parse_scene(scene, "x.yaml", [](const std::string& p, double s) {
        return models::node_meshes(models::import_model(p, s));
      });
  ASSERT_EQ(parsed.bodies.size(), 3u);
  EXPECT_EQ(parsed.bodies[1].name, "room/" + parts[0].name);
  EXPECT_EQ(parsed.bodies[2].name, "room/" + parts[1].name);
}

TEST(Joints, AHingeSpringOscillatesWithPeriodTwoPiRootIOverK) {
  // No gravity; a 0.4 × 0.1 × 0.1 m, 2 kg box on a hinge through its centre about z, with a
  // torsional spring k = 0.5 N m/rad, released at 0.2 rad (as w = 0, angle from an initial
  // spin): I_zz = m (a² + b²) / 12 = 0.02833 kg m², T = 2π √(I/k) = 1.4957 s. Tolerance 1 %.
  const auto run = run_scene(R"(
gravity_m_s2: [0, 0, 0]
bodies:
  - {name: bar, shape: box, size_m: [0.4, 0.1, 0.1], mass_kg: 2, w_rad_s: [0, 0, 1]}
joints:
  - {name: pin, type: hinge, bodies: [bar, world], anchor_m: [0, 0, 0], axis: [0, 0, 1],
     spring: {k: 0.5}}
)",
                             "4 s", "bar");
  std::vector<double> ups;  // w_z from - to +: once per period
  for (size_t i = 1; i < run.states.size(); ++i)
    if (run.states[i - 1].second.w_rad_s[2] < 0 && run.states[i].second.w_rad_s[2] >= 0)
      ups.push_back(run.states[i].first.to_seconds());
  ASSERT_GE(ups.size(), 2u);
  const double I = 2.0 * (0.4 * 0.4 + 0.1 * 0.1) / 12.0;
  const double T = 2 * std::numbers::pi * std::sqrt(I / 0.5);
  EXPECT_NEAR(ups[1] - ups[0], T, 0.01 * T);
}

TEST(Diagnostics, AnEnergyJumpStopsTheRun) {
  // A 1 kN push from 0.1 s on a resting 1 kg ball adds (F h)² / (2 m) = 12.5 J in its first
  // step, above energy_jump_J = 10 (the speed limit is raised out of the way).
  const std::string scene_file =
      write("scene.yaml",
            "bodies:\n  - {name: ball, shape: sphere, radius_m: 0.1, mass_kg: 1}\n"
            "gravity_m_s2: [0, 0, 0]\n");
  System sys = test::make_system(
      "run: {duration: 1 s}\ninstances:\n  - {name: world, impl: physics.ode, params: {scene: " +
      scene_file +
      ", energy_jump_J: 10, max_speed_m_s: 1e9}}\ntimeline:\n  - {at: 0.1 s, set: "
      "world.ball_wrench, value: [1000, 0, 0, 0, 0, 0]}\n");
  try {
    test::run_system(sys);
    FAIL() << "the jump went unnoticed";
  } catch (const RunError& e) {
    EXPECT_EQ(std::string(e.what()),
              "physics 'world': kinetic energy rose by 12.5 J in the step to 0.105 s, above "
              "energy_jump_J 10");
  }
}

}  // namespace
}  // namespace tactus
