// schedules/users/throw_sim.yaml for development user 10001, whose ball flew 0.3 m long before
// the devices ran at their own rates and the coupling's window was 20 ms (docs/experiments.md,
// "The throw (fifth session; development seeds)"): the release hands the ball the simulated
// hand's velocity at its centre, the ball then flies as a ballistic body, and it leaves at
// about the planned 4 m/s and lands on the target.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <Eigen/Core>

#include "components/grasp/types.h"
#include "components/kernel/elaborate.h"
#include "components/kernel/overrides.h"
#include "components/kernel/schedule.h"
#include "components/physics/types.h"
#include "tests/support/device_support.h"

namespace tactus::test {
namespace {

Eigen::Vector3d vec(const std::array<double, 3>& a) {
  return {a[0], a[1], a[2]};
}

TEST(ThrowSim, TheBallLeavesWithTheHandsVelocityAtItsCentreAndLandsOnTheTarget) {
  const std::string trace = temp_path("throw_sim.trace");
  System sys = elaborate(load_schedule(source_path("schedules/users/throw_sim.yaml"),
                                       {parse_override("run.seed=10001")}),
                         test_registry());
  const RunResult r = run_system(sys, trace);
  const TraceData d = read_trace(trace);
  const Series& held = d.ports.at("grasp.ball");
  const Series& target = d.ports.at("couple_ball.target");
  const Series& ball = d.ports.at("world.ball");

  // The release: the first activation at which the classifier no longer holds the ball; the
  // coupling's target then carries the hand's velocity at the ball's centre (coupling.h).
  size_t k = 1;
  while (k < held.t.size() && !(held.at<grasp::ObjectGrasp>(k - 1).held == 1 &&
                                held.at<grasp::ObjectGrasp>(k).held == 0))
    ++k;
  ASSERT_LT(k, held.t.size());
  const Time t_release = held.t[k];
  const Eigen::Vector3d v_hand =
      vec(target.at<physics::BodyState>(first_at(target, t_release)).v_m_s);
  // The ball after the release wrench: the world's next output.
  size_t b = first_at(ball, t_release);
  while (ball.t[b] <= t_release) ++b;
  const physics::BodyState s0 = ball.at<physics::BodyState>(b);
  const Eigen::Vector3d p0 = vec(s0.p_m), v0 = vec(s0.v_m_s);
  EXPECT_LT((v0 - v_hand).norm(), 0.01 * v_hand.norm())
      << v0.transpose() << " / " << v_hand.transpose();

  // The planned 4 m/s within 5 % (4.66 m/s before).
  EXPECT_NEAR(v0.norm(), 4.0, 0.2);

  // Ballistic flight under ODE's semi-implicit Euler steps (h = 5 ms, the world's step: the
  // velocity first, then the position): after n steps, t = n h, the centre is at
  // p0 + v0 t + g t (t + h) / 2, g t h / 2 (1 cm here) below the exact parabola. It reaches
  // z = 0.06 m (the ball's radius above the target's top) at t_land; the last traced state
  // above that height, carried on to it the same way, lies within 2 mm of that point.
  const double g = 9.81, h = 0.005, z_land = 0.02 + 0.04;
  const auto fall_s = [&](double vz, double dz) {  // z0 + vz t − g (t² + h t) / 2 = z_land
    const double b = vz - 0.5 * g * h;
    return (b + std::sqrt(b * b + 2 * g * dz)) / g;
  };
  const auto carried = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& v, double t) {
    return Eigen::Vector3d(p + v * t + Eigen::Vector3d(0, 0, -0.5 * g * t * (t + h)));
  };
  const Eigen::Vector3d landing = carried(p0, v0, fall_s(v0.z(), p0.z() - z_land));
  size_t j = b;
  while (j + 1 < ball.t.size() && ball.at<physics::BodyState>(j + 1).p_m[2] > z_land) ++j;
  const physics::BodyState above = ball.at<physics::BodyState>(j);
  const Eigen::Vector3d seen =
      carried(vec(above.p_m), vec(above.v_m_s), fall_s(above.v_m_s[2], above.p_m[2] - z_land));
  EXPECT_LT((seen - landing).norm(), 0.002) << seen.transpose() << " / " << landing.transpose();

  // On the target (x 1.95 ± 0.15, y ± 0.15): the user's throw succeeded.
  EXPECT_NEAR(landing.x(), 1.95, 0.15);
  EXPECT_NEAR(landing.y(), 0.0, 0.15);
  int thrown = 0;
  for (const Event& e : r.events)
    if (e.source == "user" && e.type == "throw") {
      ++thrown;
      EXPECT_EQ(event_field(e, "outcome"), 0);
      EXPECT_NEAR(event_field(e, "x_m"), landing.x(), 0.05);
    }
  EXPECT_EQ(thrown, 1);
}

}  // namespace
}  // namespace tactus::test
