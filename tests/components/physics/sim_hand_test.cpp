// The simulated hand (physics/sim_hand.h) on its own: an OdeWorld with one scene hand made
// dynamic, jointed and driven toward targets computed from the hand model, one 5 ms step per
// target (the target given for the step's end, as hand.kinematics' proxies are reached at the
// end of the step that reads them). The wiring through physics.ode, checkpoints and replay:
// sim_hand_run_test.cpp.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "components/hand/hand_model.h"
#include "components/physics/ode_world.h"
#include "components/physics/sim_hand.h"
#include "tests/support/sim_hand_rig.h"

namespace tactus::test {
namespace {

double angle_between(const Quat& a, const Quat& b) {
  return to_eigen(a).angularDistance(to_eigen(b));
}

TEST(SimHand, StabilityRuleRejectsFrequenciesAboveItsBoundAndSaysTheFix) {
  EXPECT_NEAR(physics::max_stable_wh(1), 2 + 2 * std::sqrt(2.0), 1e-12);
  physics::SimHandParams p;
  std::string param;
  EXPECT_EQ(physics::stability_error(p, 0.005, 1, &param), "");
  p.damping_ratio = 1;
  p.finger_frequency_Hz = 200;  // w h = 6.28 > 4.83
  EXPECT_EQ(physics::stability_error(p, 0.005, 1, &param),
            "finger_frequency_Hz 200 is unstable at the inner step h = 5 ms (step / substeps): "
            "2 pi f h = 6.283185307179586 must stay below 2 zeta + 2 sqrt(zeta^2 + 1) = "
            "4.82842712474619 (hand_damping_ratio 1); lower finger_frequency_Hz below "
            "153.6936088524687, or set substeps to 2 or more");
  EXPECT_EQ(param, "finger_frequency_Hz");
  EXPECT_EQ(physics::stability_error(p, 0.005, 2, &param), "");  // h = 2.5 ms
}

// (a) Free space: the tracked hand moves 30 cm along a minimum-jerk path in 0.75 s, turning
// 40 degrees about W's z, while the index closes 60 degrees at its MCP. Bounds: the palm within
// 5 mm and 3 degrees of its target at every step, the index tip within 5 mm; nothing touches.
TEST(SimHand, FollowsATrackedHandAlongAMinimumJerkPathInFreeSpace) {
  Rig rig("");
  const double T = 0.75, turn = 40 * kPi / 180;
  const Eigen::Vector3d travel(0.3, 0.1, -0.1);
  double worst_p = 0, worst_a = 0, worst_tip = 0;
  for (int n = 1; n <= 200; ++n) {
    const double t = n * kStep_s, s = t / T;
    Pose X = Rig::start();
    X.p_m = to_vec3(to_eigen(X.p_m) + mj(s) * travel);
    X.q = to_quat(Eigen::Quaterniond(Eigen::AngleAxisd(turn * mj(s), Eigen::Vector3d::UnitZ())) *
                  Rig::orientation());
    std::array<double, 22> q{}, qdot{};
    q[hand::kIndexProximalFlex] = 60 * kPi / 180 * mj(s);
    qdot[hand::kIndexProximalFlex] = 60 * kPi / 180 * mj_rate(s) / T;
    const auto targets = rig.targets(q, X, mj_rate(s) / T * travel,
                                     turn * mj_rate(s) / T * Eigen::Vector3d::UnitZ(), qdot);
    rig.step(targets);
    const auto bodies = rig.sim->bodies();
    worst_p = std::max(worst_p, (to_eigen(bodies[0].p_m) - to_eigen(targets[0].p_m)).norm());
    worst_a = std::max(worst_a, angle_between(bodies[0].q, targets[0].q));
    worst_tip =
        std::max(worst_tip,
                 (to_eigen(bodies[kIndexDistal].p_m) - to_eigen(targets[kIndexDistal].p_m)).norm());
    EXPECT_EQ(rig.sim->stretch_m(targets, rig.world->contacts()), (std::array<double, 6>{}));
  }
  EXPECT_LT(worst_p, 0.005);
  EXPECT_LT(worst_a, 3 * kPi / 180);
  EXPECT_LT(worst_tip, 0.005);
  std::printf("worst palm %.3f mm, %.3f deg; index distal %.3f mm\n", worst_p * 1e3,
              worst_a * 180 / kPi, worst_tip * 1e3);
}

// (a) A step of the tracked hand by 1 cm: the palm settles without oscillation. Bounds:
// overshoot at most 2 % of the step, within 0.1 mm after 0.2 s, and the error, while above
// 1 um, changes sign at most once.
TEST(SimHand, SettlesAfterAStepWithoutOscillation) {
  Rig rig("");
  Pose X = Rig::start();
  X.p_m[2] += 0.01;
  const auto targets = rig.targets({}, X, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  double overshoot = 0, last = -1;
  int sign_changes = 0;
  for (int n = 1; n <= 100; ++n) {
    rig.step(targets);
    const double e = targets[0].p_m[2] - rig.sim->bodies()[0].p_m[2];
    overshoot = std::max(overshoot, -e);
    if (n > 1 && std::abs(e) > 1e-6 && (e > 0) != (last > 0)) ++sign_changes;
    if (std::abs(e) > 1e-6) last = e;
    if (n >= 80) {
      EXPECT_LT(std::abs(e), 1e-4) << n;
    }
  }
  EXPECT_LE(overshoot, 0.02 * 0.01);
  EXPECT_LE(sign_changes, 1);
  std::printf("overshoot %.4f mm, sign changes %d\n", overshoot * 1e3, sign_changes);
}

// A table whose top is 5 mm under the flat index, from x = 0.16 m on (the thumb, lower, ends
// before that).
constexpr double kTableTop_m = 0.5 - 0.0098 - 0.005;
std::string table() {
  return "static:\n  - {name: table, shape: box, size_m: [0.5, 0.5, 0.1], p_m: [0.41, 0, " +
         std::to_string(kTableTop_m - 0.05) + "]}\n";
}

// (b) The tracked index flexes at its MCP until its fingertip is 2 cm inside a table just
// below the flat fingers: the simulated fingertip stops at the surface (contact depth at most
// 2 mm) while the tracked one goes on, and the index's stretch is 0 before the touch, then
// rises with the commanded overshoot o (never falling by more than 0.5 mm while o grows) and
// ends within 25 % of it. No other region touches, so their stretch stays 0.
TEST(SimHand, AFingerPressedIntoATableStopsAtItsSurfaceAndItsStretchRises) {
  const double top = kTableTop_m;
  Rig rig(table());
  const Pose X = Rig::start();
  const auto overshoot = [&](double mcp) {
    std::array<double, 22> q{};
    q[hand::kIndexProximalFlex] = mcp;
    const auto t = rig.targets(q, X, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    return top - lowest_m(rig.scene, kIndexDistal, t[kIndexDistal]);
  };
  double mcp_max = 0;
  while (overshoot(mcp_max) < 0.02) mcp_max += 1e-4;
  const double T = 0.5;
  double deepest = 0, last_stretch = 0, last_o = 0, sim_low = 1;
  for (int n = 1; n <= 160; ++n) {
    const double s = n * kStep_s / T;
    std::array<double, 22> q{};
    q[hand::kIndexProximalFlex] = mcp_max * mj(s);
    const auto targets = rig.targets(q, X, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    rig.step(targets);
    const auto& contacts = rig.world->contacts();
    const double o = overshoot(q[hand::kIndexProximalFlex]);
    const auto stretch = rig.sim->stretch_m(targets, contacts);
    deepest = std::max(deepest, rig.sim->depth_m(contacts));
    sim_low = std::min(sim_low, lowest_m(rig.scene, kIndexDistal, rig.sim->bodies()[kIndexDistal]));
    for (size_t r = 0; r < 6; ++r)
      if (r != 1) {
        EXPECT_EQ(stretch[r], 0) << r << " at step " << n;
      }
    if (o < -0.001) {  // 1 mm clear: no contact yet
      EXPECT_EQ(stretch[1], 0) << n;
    }
    if (o > last_o && o > 0.002) {
      EXPECT_GE(stretch[1], last_stretch - 5e-4) << n;
    }
    last_stretch = stretch[1];
    last_o = o;
  }
  EXPECT_LE(deepest, 0.002);
  EXPECT_GE(sim_low, top - 0.002);
  EXPECT_NEAR(last_stretch, 0.02, 0.25 * 0.02);
  std::printf(
      "MCP %.4f rad; deepest %.3f mm, simulated tip lowest %.3f mm under the top, stretch %.3f "
      "mm\n",
      mcp_max, deepest * 1e3, (top - sim_low) * 1e3, last_stretch * 1e3);
}

// (c) The index slaps onto the table: its MCP flexes 1 rad in 0.1 s (the fingertip arrives at
// about 1.4 m/s, 7 mm per step). With the simulated hand's contacts (speculative within 4 mm,
// the hand's islands solved exactly: physics.ode's defaults for hand_mode simulated) the
// fingertip goes at most 0.25 mm deep (0.1 mm by design); with plain contacts and QuickStep
// more than 1 mm.
TEST(SimHand, AFastFingerStopsAtTheSurfaceWithSpeculativeContactsAndExactHandIslands) {
  physics::WorldParams hand_contacts;
  hand_contacts.hand_margin_m = physics::SimHandParams{}.contact_margin_m;
  hand_contacts.exact_hands = true;
  const auto deepest = [](const physics::WorldParams& wp) {
    Rig rig(physics::SimHandParams{}, table(), wp);
    double d = 0;
    for (int n = 1; n <= 60; ++n) {
      std::array<double, 22> q{};
      q[hand::kIndexProximalFlex] = mj(n * kStep_s / 0.1);
      rig.step(rig.targets(q, Rig::start(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()));
      d = std::max(d, rig.sim->depth_m(rig.world->contacts()));
    }
    return d;
  };
  const double with = deepest(hand_contacts), without = deepest({});
  EXPECT_GT(with, 0);  // it touches, and is felt
  EXPECT_LE(with, 2.5e-4);
  EXPECT_GT(without, 1e-3);
  std::printf("fast index: deepest %.3f mm with the hand's contacts, %.3f mm without\n", with * 1e3,
              without * 1e3);
}

// A throw's stroke (models/users/throw.h): the first half of a minimum-jerk move of 0.3 m that
// peaks at 4 m/s (88 m/s² at its largest), then 0.2 s at 4 m/s, along W's x. With the
// feed-forward of the target's acceleration the palm stays within 3 mm of its target (without
// it, m a / k = 2.2 cm behind at 10 Hz), and from 50 ms into the cruise on it moves at 4 m/s
// within 1 % (without it, 4 % faster while it makes up the lag).
TEST(SimHand, FollowsAThrowsStrokeWithoutLagOrExcessSpeed) {
  Rig rig("");
  const double D = 0.3, v = 4, T = 1.875 * D / v;  // the whole move's duration
  double worst_p = 0, worst_v = 0;
  for (int n = 1; n <= 64; ++n) {
    const double t = n * kStep_s;
    const double x = t < T / 2 ? D * mj(t / T) : D / 2 + v * (t - T / 2);
    const double vx = t < T / 2 ? D / T * mj_rate(t / T) : v;
    Pose X = Rig::start();
    X.p_m[0] += x;
    const auto targets = rig.targets({}, X, Eigen::Vector3d(vx, 0, 0), Eigen::Vector3d::Zero());
    rig.step(targets);
    const BodyState palm = rig.sim->bodies()[0];
    worst_p = std::max(worst_p, (to_eigen(palm.p_m) - to_eigen(targets[0].p_m)).norm());
    if (t >= T / 2 + 0.05) worst_v = std::max(worst_v, std::abs(palm.v_m_s[0] - v));
  }
  EXPECT_LT(worst_p, 0.003);
  EXPECT_LT(worst_v, 0.01 * v);
  std::printf("stroke: palm at most %.2f mm behind, cruise speed within %.3f m/s\n", worst_p * 1e3,
              worst_v);
}

// The hand at 4 m/s (2 cm per step, more than a phalanx's radius) runs into a wall and is
// driven 9 cm into it for 0.25 s: no body of the hand moves faster than 5 m/s. The continuous
// collision leaves the hand's bodies alone; when it swept them, the speed it cut was given back
// after each step past their joints and drives (5.8 m/s here; a thumb against a held ball
// reached 100 m/s in a throw).
TEST(SimHand, AHandDrivenFastIntoAWallStaysSlow) {
  physics::WorldParams wp;
  wp.hand_margin_m = physics::SimHandParams{}.contact_margin_m;
  wp.exact_hands = true;
  Rig rig(physics::SimHandParams{},
          "static:\n  - {name: wall, shape: box, size_m: [0.1, 0.5, 0.5], p_m: [0.35, 0, 0.5]}\n",
          wp);
  double fastest = 0;
  for (int n = 1; n <= 60; ++n) {
    Pose X = Rig::start();
    X.p_m[0] += std::min(4 * n * kStep_s, 0.2);
    const double vx = 4 * n * kStep_s < 0.2 ? 4 : 0;
    rig.step(rig.targets({}, X, Eigen::Vector3d(vx, 0, 0), Eigen::Vector3d::Zero()));
    for (const BodyState& b : rig.sim->bodies())
      fastest = std::max(fastest, to_eigen(b.v_m_s).norm());
  }
  EXPECT_LT(fastest, 5.0);
  EXPECT_GT(rig.sim->depth_m(rig.world->contacts()), 0);  // it is against the wall
  std::printf("wall: fastest hand body %.2f m/s\n", fastest);
}

}  // namespace
}  // namespace tactus::test
