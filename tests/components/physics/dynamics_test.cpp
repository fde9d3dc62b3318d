// The contact solver against closed-form answers. Each test states its tolerance and why.
#include <cmath>
#include <map>
#include <numbers>

#include <gtest/gtest.h>

#include "tests/support/physics_support.h"

namespace tactus {
namespace {

using physics::BodyState;
using test::kG;
using test::run_scene;
using test::wall_scene;
using test::write;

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

}  // namespace
}  // namespace tactus
