// The paper's ballistic-motion and spring-damper experiments end to end, with the simulated
// devices (tests/cli/variants_test.sh runs the other two variants): what their `expect:`
// cannot say.
//   schedules/paper/throw.yaml: each ball is grasped and then released by the open-hand rule,
//     leaves with the hand's velocity at its centre within 1 %, bounces on the ground with the
//     rubber's restitution, and the wall stands until it is hit and then loses bricks.
//   schedules/paper/tray.yaml, tray_sharp.yaml: carried gently, the red box stays where it was
//     on the tray (in the tray's own frame); carried sharply, it slides over the tray's edge
//     and falls; the gentle run resumes bit for bit from a checkpoint taken while carrying.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "components/devices/types.h"
#include "components/grasp/types.h"
#include "components/physics/types.h"
#include "tests/support/device_support.h"

namespace tactus::test {
namespace {

using Vec3 = std::array<double, 3>;

const TracedRun& throw_run() {
  static const TracedRun r = run_traced("schedules/paper/throw.yaml", "throw.trace");
  return r;
}
const TracedRun& tray_run() {
  static const TracedRun r = run_traced("schedules/paper/tray.yaml", "tray.trace");
  return r;
}
const TracedRun& tray_sharp_run() {
  static const TracedRun r = run_traced("schedules/paper/tray_sharp.yaml", "tray_sharp.trace");
  return r;
}

Time seconds(double s) {
  return Time{static_cast<int64_t>(std::llround(s * 1e9))};
}

Vec3 minus(const Vec3& a, const Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
double norm(const Vec3& a) {
  return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

// R(q)^T v: the world vector v in the frame of orientation q (w, x, y, z).
Vec3 in_frame(const std::array<double, 4>& q, const Vec3& v) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const std::array<std::array<double, 3>, 3> r = {{
      {1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
      {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
      {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)},
  }};
  return {r[0][0] * v[0] + r[1][0] * v[1] + r[2][0] * v[2],
          r[0][1] * v[0] + r[1][1] * v[1] + r[2][1] * v[2],
          r[0][2] * v[0] + r[1][2] * v[1] + r[2][2] * v[2]};
}

std::vector<Event> grasp_events(const RunResult& r) {
  std::vector<Event> out;
  for (const Event& e : r.events)
    if (e.source == "grasp" && (e.type == "grasp" || e.type == "release")) out.push_back(e);
  return out;
}

std::string ball_port(double object) {
  return "world.ball" + std::to_string(static_cast<int>(object) + 1);
}

TEST(PaperThrow, EveryExpectationHolds) {
  for (const ExpectResult& e : throw_run().result.expects)
    EXPECT_TRUE(e.passed) << e.name << ": " << e.detail;
}

// ball1, ball2, ball3 in turn (scene indices 0, 1, 2), each released by the open-hand rule
// (opened = 1) rather than by closure lost while carrying, and none grasped twice. Each is
// held with a margin: force closed with epsilon > 0.01 at every activation of its carry (the
// 0.5 s the expectations call "carried back"). The grasp event's own epsilon is that of one
// activation while the fingers still close, and dips there: ball2's was 0.0074 at the file's
// seed, with 0.094 the least of its carry.
TEST(PaperThrow, EachBallIsGraspedThenReleasedByOpeningTheHand) {
  const TracedRun& r = throw_run();
  const std::vector<Event> ev = grasp_events(r.result);
  ASSERT_EQ(ev.size(), 6u);
  const double carry_from_s[] = {1.5, 4.2, 6.9};
  for (size_t k = 0; k < ev.size(); ++k) {
    EXPECT_EQ(ev[k].type, k % 2 == 0 ? "grasp" : "release") << "event " << k;
    EXPECT_EQ(event_field(ev[k], "object"), static_cast<double>(k / 2)) << "event " << k;
    if (ev[k].type == "release") {
      EXPECT_EQ(event_field(ev[k], "opened"), 1.0) << "event " << k;
    }
  }
  for (int b = 0; b < 3; ++b) {
    const std::string port = "grasp.ball" + std::to_string(b + 1);
    const Series& s = r.trace.ports.at(port);
    int samples = 0;
    for (size_t i = first_at(s, seconds(carry_from_s[b]));
         i < s.t.size() && s.t[i] <= seconds(carry_from_s[b] + 0.5); ++i, ++samples) {
      const auto g = s.at<grasp::ObjectGrasp>(i);
      EXPECT_EQ(g.force_closure, 1) << port << " at " << format_time(s.t[i]);
      EXPECT_GT(g.epsilon, 0.01) << port << " at " << format_time(s.t[i])
                                 << ": a grasp needs a margin";
    }
    EXPECT_EQ(samples, 101) << port;  // 200 Hz over 0.5 s, both ends
  }
}

// At the release instant t_r the coupling applies, for one 5 ms step, the wrench that leaves
// the ball with the hand's velocity at its centre, v_h = v_wrist + w x (p_ball - p_wrist). The
// ball's state at t_r + 5 ms must carry it within 1 % of |v_h|: the release wrench cancels
// gravity over that step, and the hand's bodies, still touching the ball, stay unpushed.
TEST(PaperThrow, AReleasedBallLeavesWithTheHandsVelocityAtItsCentre) {
  const TracedRun& r = throw_run();
  int checked = 0;
  for (const Event& e : grasp_events(r.result)) {
    if (e.type != "release") continue;
    const std::string ball = ball_port(event_field(e, "object"));
    const Release x = release_at(r.trace, ball, e.t);
    const Vec3& expected = x.v_hand_m_s;
    const double speed = norm(expected);
    EXPECT_GT(speed, 2.0) << ball << ": a throw that reaches the wall";
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(x.after.v_m_s[k], expected[k], 0.01 * speed) << ball << " v[" << k << "]";
    ++checked;
  }
  EXPECT_EQ(checked, 3);
}

// A bounce: between two physics steps the ball, its centre within 5 mm of its radius (0.04 m)
// above the ground, turns from falling faster than 0.3 m/s to rising. Rubber on wood bounces
// with restitution 0.5 (the larger of the two materials', docs/scenes.md): each rebound speed
// is half the impact speed, within 0.05.
TEST(PaperThrow, EveryBallBouncesOnTheGround) {
  const TracedRun& r = throw_run();
  constexpr double kRadius_m = 0.04;
  for (const Event& e : grasp_events(r.result)) {
    if (e.type != "release") continue;
    const std::string ball = ball_port(event_field(e, "object"));
    const Series& s = r.trace.ports.at(ball);
    int bounces = 0;
    for (size_t k = first_at(s, e.t) + 1; k < s.t.size(); ++k) {
      const auto a = s.at<physics::BodyState>(k - 1), b = s.at<physics::BodyState>(k);
      if (a.v_m_s[2] < -0.3 && b.v_m_s[2] > 0 && b.p_m[2] < kRadius_m + 0.005) {
        ++bounces;
        EXPECT_NEAR(-b.v_m_s[2] / a.v_m_s[2], 0.5, 0.05) << ball << " at " << s.t[k].ns << " ns";
      }
    }
    EXPECT_GE(bounces, 1) << ball;
  }
}

// The wall (at least 20 boxes) stands until the first ball can reach it, 2.25 s: every brick
// within 2 mm of where it started (asleep it creeps less than 1 mm in 10 s, docs/scenes.md).
// After the three throws at least one brick per throw has been knocked more than its own
// thickness (0.05 m) from its place.
TEST(PaperThrow, TheWallStandsUntilHitThenLosesBricks) {
  const TracedRun& r = throw_run();
  int bricks = 0, knocked = 0;
  for (const auto& [name, s] : r.trace.ports) {
    if (name.rfind("world.brick", 0) != 0) continue;
    ++bricks;
    const Vec3 start = s.at<physics::BodyState>(0).p_m;
    const Vec3 before_hit = s.at<physics::BodyState>(first_at(s, seconds(2.25))).p_m;
    const Vec3 end = s.at<physics::BodyState>(s.t.size() - 1).p_m;
    EXPECT_LT(norm(minus(before_hit, start)), 0.002) << name;
    if (norm(minus(end, start)) > 0.05) ++knocked;
  }
  EXPECT_GE(bricks, 20);
  EXPECT_GE(knocked, 3) << "of " << bricks << " bricks";
}

TEST(PaperTray, EveryExpectationHolds) {
  for (const TracedRun* run : {&tray_run(), &tray_sharp_run()})
    for (const ExpectResult& e : run->result.expects)
      EXPECT_TRUE(e.passed) << e.name << ": " << e.detail;
}

// The red box's centre in the tray's frame (tray centre, tray axes) at sample k.
Vec3 box_on_tray(const TracedRun& r, size_t k) {
  const auto tray = r.trace.ports.at("world.tray").at<physics::BodyState>(k);
  const auto box = r.trace.ports.at("world.box").at<physics::BodyState>(k);
  return in_frame(tray.q, minus(box.p_m, tray.p_m));
}

// Carried gently (peak 0.64 m/s^2, under a quarter of mu g), the box sticks: from the lift
// (2.1 s) to the end it stays within 2 cm of where it sat on the tray (the creep of a resting
// contact that cannot fall asleep, a few mm per second, over 2.4 s) and on the tray's top,
// its centre half the tray's and half its own height (0.025 + 0.025 m) above the tray's
// centre within 2 mm.
TEST(PaperTray, CarriedGentlyTheBoxStaysWhereItSat) {
  const TracedRun& r = tray_run();
  const Series& s = r.trace.ports.at("world.box");
  const size_t lifted = first_at(s, seconds(2.1));
  const Vec3 sat = box_on_tray(r, lifted);
  double worst = 0;
  for (size_t k = lifted; k < s.t.size(); ++k) {
    const Vec3 now = box_on_tray(r, k);
    worst = std::max(worst, norm(minus(now, sat)));
    EXPECT_NEAR(now[2], 0.05, 0.002) << "at " << s.t[k].ns << " ns";
  }
  EXPECT_LT(worst, 0.02);
}

// Carried sharply (peak 16 m/s^2, more than five times mu g), the box slides: its centre
// moves more than 5.75 cm over the tray (from the tray's centre to its -x edge, half of
// 0.115 m) and ends below the tray's bottom, having fallen off.
TEST(PaperTray, CarriedSharplyTheBoxSlidesOffTheTray) {
  const TracedRun& r = tray_sharp_run();
  const Series& s = r.trace.ports.at("world.box");
  const Vec3 sat = box_on_tray(r, first_at(s, seconds(2.1)));
  double farthest = 0;
  for (size_t k = first_at(s, seconds(2.1)); k < s.t.size(); ++k) {
    const Vec3 d = minus(box_on_tray(r, k), sat);
    farthest = std::max(farthest, std::hypot(d[0], d[1]));
  }
  EXPECT_GT(farthest, 0.0575);
  EXPECT_LT(box_on_tray(r, s.t.size() - 1)[2], -0.05) << "the box ends below the tray";
}

// A checkpoint at 3 s (the tray held and carried, the box riding on it) resumed to the end
// gives the whole run's digest.
TEST(PaperTray, ResumesBitForBitWhileCarrying) {
  const std::string file = source_path("schedules/paper/tray.yaml");
  const std::string text = file_text(file);
  const RunResult resumed = resumed_run([&] { return make_system(text, file); }, seconds(3.0));
  EXPECT_EQ(resumed.digest, tray_run().result.digest);
}

}  // namespace
}  // namespace tactus::test
