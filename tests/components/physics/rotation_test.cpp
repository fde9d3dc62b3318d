// A box tumbling about its intermediate axis (no gravity, no contacts) against the closed form:
// with no torque the angular momentum L = R I Rᵀ ω is constant in W, and the box flips over
// (the intermediate axis is unstable). Box 0.1 × 0.2 × 0.3 m, 1 kg, ω = (0.05, 5, 0.05) rad/s
// about its axes (y is the intermediate one), 3 s at the 5 ms exchange step.
// Measured (docs/performance.md, "Physics accuracy (issue 19)"): with keep_angular_momentum
// (the default; components/physics/spin.h) L is kept to rounding at 1 substep; with ODE's
// update alone (keep_angular_momentum: false) the largest relative error of |L| over 3 s is
// 1.09 % with substeps 1, 0.57 % with 2, 0.29 % with 4, 0.15 % with 8.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ode/ode.h>

#include "components/physics/ode_world.h"
#include "components/physics/scene.h"
#include "tests/support/physics_support.h"

namespace tactus {
namespace {

using physics::BodyState;

constexpr std::array<double, 3> kSize_m{0.1, 0.2, 0.3};
constexpr double kMass_kg = 1;

using Mat3 = std::array<std::array<double, 3>, 3>;

Mat3 rotation(const std::array<double, 4>& q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
           {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
           {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
}

// L in W: R I Rᵀ ω with the box's principal inertia m (b² + c²) / 12, ...
std::array<double, 3> momentum(const BodyState& s) {
  const Mat3 R = rotation(s.q);
  std::array<double, 3> wb{}, L{};
  for (size_t k = 0; k < 3; ++k)
    for (size_t a = 0; a < 3; ++a) wb[k] += R[a][k] * s.w_rad_s[a];
  for (size_t k = 0; k < 3; ++k) {
    const double b = kSize_m[(k + 1) % 3], c = kSize_m[(k + 2) % 3];
    wb[k] *= kMass_kg * (b * b + c * c) / 12;
  }
  for (size_t a = 0; a < 3; ++a)
    for (size_t k = 0; k < 3; ++k) L[a] += R[a][k] * wb[k];
  return L;
}

double norm(const std::array<double, 3>& v) {
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

struct Tumble {
  double worst_magnitude = 0;  // max | |L| / |L0| - 1 |
  double worst_vector = 0;     // max |L - L0| / |L0|
  double lowest_R_yy = 1;      // the body's y axis against W's: < 0 once it has flipped
};

Tumble tumble(int substeps, const std::string& params = "") {
  const auto run =
      test::run_scene(R"(
gravity_m_s2: [0, 0, 0]
bodies:
  - {name: box, shape: box, size_m: [0.1, 0.2, 0.3], mass_kg: 1, p_m: [0, 0, 1],
     w_rad_s: [0.05, 5, 0.05]}
)",
                      "3 s", "box", "", ", substeps: " + std::to_string(substeps) + params);
  EXPECT_EQ(run.states.size(), 600u);
  BodyState start;
  start.p_m = {0, 0, 1};
  start.w_rad_s = {0.05, 5, 0.05};
  const auto L0 = momentum(start);
  Tumble out;
  for (const auto& [t, s] : run.states) {
    const auto L = momentum(s);
    out.worst_magnitude = std::max(out.worst_magnitude, std::fabs(norm(L) / norm(L0) - 1));
    const std::array<double, 3> d{L[0] - L0[0], L[1] - L0[1], L[2] - L0[2]};
    out.worst_vector = std::max(out.worst_vector, norm(d) / norm(L0));
    out.lowest_R_yy = std::min(out.lowest_R_yy, rotation(s.q)[1][1]);
  }
  return out;
}

TEST(Rotation, TheDefaultsKeepTheMomentumOfATumblingBoxAtTheExchangeStep) {
  // Issue 19's goal is |L| within 0.5 % over 3 s; the default keeps it to rounding.
  const Tumble r = tumble(1);
  EXPECT_LT(r.lowest_R_yy, -0.9);  // it flipped: ω follows L through the orientation
  EXPECT_LT(r.worst_magnitude, 1e-9);
  EXPECT_LT(r.worst_vector, 1e-9);
}

TEST(Rotation, OdesUpdateAloneNeedsFourSubsteps) {
  // Pins the measurement the docs report (1.09 %, 0.57 %, 0.29 %), within 0.05 points.
  const std::string alone = ", keep_angular_momentum: false";
  EXPECT_NEAR(tumble(1, alone).worst_magnitude, 0.0109, 0.0005);
  EXPECT_NEAR(tumble(2, alone).worst_magnitude, 0.0057, 0.0005);
  const Tumble four = tumble(4, alone);
  EXPECT_LT(four.lowest_R_yy, -0.9);
  EXPECT_LT(four.worst_magnitude, 0.005);
  EXPECT_LT(four.worst_vector, 0.005);
}

TEST(Rotation, WithoutOdesGyroscopicTermTheMagnitudeHoldsButTheBoxNeverFlips) {
  // ODE 0.16 has the switch per body (dBodySetGyroscopicMode, on by default; the world has
  // none). Off, ω stays constant in W, so Rᵀ ω and |L| are constant, but the box spins about
  // a fixed axis instead of tumbling and L turns in W: wrong, and not offered as an option.
  dInitODE2(0);  // counted: harmless if the solver's world initialised ODE already
  dAllocateODEDataForThread(dAllocateMaskAll);
  dWorldID world = dWorldCreate();
  dWorldSetGravity(world, 0, 0, 0);
  dBodyID box = dBodyCreate(world);
  dMass m;
  dMassSetBoxTotal(&m, kMass_kg, kSize_m[0], kSize_m[1], kSize_m[2]);
  dBodySetMass(box, &m);
  dBodySetAngularVel(box, 0.05, 5, 0.05);
  dBodySetGyroscopicMode(box, 0);
  BodyState s;
  s.w_rad_s = {0.05, 5, 0.05};
  const auto L0 = momentum(s);
  double lowest_R_yy = 1, worst_magnitude = 0;
  for (int k = 0; k < 600; ++k) {
    dWorldQuickStep(world, 0.005);
    const dReal* q = dBodyGetQuaternion(box);
    const dReal* w = dBodyGetAngularVel(box);
    s.q = {q[0], q[1], q[2], q[3]};
    s.w_rad_s = {w[0], w[1], w[2]};
    worst_magnitude = std::max(worst_magnitude, std::fabs(norm(momentum(s)) / norm(L0) - 1));
    lowest_R_yy = std::min(lowest_R_yy, rotation(s.q)[1][1]);
  }
  dWorldDestroy(world);
  EXPECT_LT(worst_magnitude, 1e-9);
  EXPECT_GT(lowest_R_yy, 0.99);
}

// The final states of every body after 200 steps at 5 ms, with and without the keeper; `torque`
// is added to body 0 before every step (as a coupling's wrench is).
std::vector<BodyState> spun(const std::string& bodies, bool keep, std::array<double, 3> torque) {
  const physics::Scene scene =
      physics::parse_scene("gravity_m_s2: [0, 0, 0]\nbodies:\n" + bodies, "spin.yaml", {});
  physics::WorldParams params;
  params.sleep_steps = 0;
  params.keep_angular_momentum = keep;
  physics::OdeWorld world(scene, params);
  for (int k = 0; k < 200; ++k) {
    world.add_wrench(0, {{0, 0, 0}, torque});
    world.step(0.005, 0);
  }
  std::vector<BodyState> out;
  for (size_t i = 0; i < world.body_count(); ++i) out.push_back(world.state(i));
  return out;
}

void expect_same_bits(const std::vector<BodyState>& a, const std::vector<BodyState>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].q, b[i].q) << i;
    EXPECT_EQ(a[i].w_rad_s, b[i].w_rad_s) << i;
  }
}

TEST(Rotation, IsotropicBodiesAreLeftToOde) {
  // L ∥ ω for a cube or a sphere: nothing to correct, so not even the rounding changes (the
  // paper's balls and the grasp schedule's cube keep their digests).
  const std::string bodies =
      "  - {name: cube, shape: box, size_m: [0.05, 0.05, 0.05], mass_kg: 0.2,"
      " w_rad_s: [3, -7, 11]}\n"
      "  - {name: ball, shape: sphere, radius_m: 0.04, mass_kg: 0.15, p_m: [1, 0, 0],"
      " w_rad_s: [-5, 2, 9]}\n";
  expect_same_bits(spun(bodies, true, {}), spun(bodies, false, {}));
}

TEST(Rotation, ABodyDrivenByATorqueIsLeftToOde) {
  // A held object's coupling drives it with a torque: the change of L is the wrench's, so the
  // keeper must not hold L (nor touch the box when the torque is zero but it spins freely:
  // there it does hold L, the other test).
  const std::string box =
      "  - {name: box, shape: box, size_m: [0.1, 0.2, 0.3], mass_kg: 1, w_rad_s: [0.05, 5, "
      "0.05]}\n";
  const auto kept = spun(box, true, {0.01, -0.02, 0.005});
  expect_same_bits(kept, spun(box, false, {0.01, -0.02, 0.005}));
  EXPECT_NE(kept[0].w_rad_s, spun(box, true, {})[0].w_rad_s);  // the torque did act
}

}  // namespace
}  // namespace tactus
