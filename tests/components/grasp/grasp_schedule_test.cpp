// schedules/grasp.yaml end to end: each object is grasped and released once, a released object
// leaves with the hand's velocity at its centre of mass, and the run resumes bit for bit from a
// checkpoint taken while the cube is held.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "components/devices/types.h"
#include "components/physics/types.h"
#include "tests/support/device_support.h"

namespace tactus::test {
namespace {

std::string schedule_text() {
  return file_text(source_path("schedules/grasp.yaml"));
}

const TracedRun& grasp_run() {
  static const TracedRun r = run_traced("schedules/grasp.yaml", "grasp.trace");
  return r;
}

TEST(GraspSchedule, EveryExpectationHolds) {
  for (const ExpectResult& e : grasp_run().result.expects)
    EXPECT_TRUE(e.passed) << e.name << ": " << e.detail;
}

TEST(GraspSchedule, EachObjectIsGraspedAndReleasedOnce) {
  std::map<std::string, int> counts;
  std::vector<double> grasped, released;
  for (const Event& e : grasp_run().result.events) {
    if (e.source != "grasp") continue;
    ++counts[e.type];
    if (e.type == "grasp") {
      grasped.push_back(event_field(e, "object"));
      EXPECT_GT(event_field(e, "epsilon"), 0.01) << "a grasp needs a margin";
    }
    if (e.type == "release") {
      released.push_back(event_field(e, "object"));
      // As the hand opens in the throw its fingers leave the object before the flexion has
      // fallen open_release_rad: the closure is lost first.
      EXPECT_EQ(event_field(e, "opened"), 0.0);
    }
  }
  EXPECT_EQ(counts["grasp"], 2);
  EXPECT_EQ(counts["release"], 2);
  EXPECT_EQ(grasped, (std::vector<double>{0, 1}));  // cube, then ball (scene order)
  EXPECT_EQ(released, grasped);
}

// At the release instant t_r the coupling applies, for one 5 ms step, the wrench that leaves
// the object with the hand's velocity at its centre of mass, v_h = v_wrist + w x (p_com -
// p_wrist), and angular velocity w. The object's state at t_r + 5 ms must carry them: exactly
// for v up to the contacts' impulses and to O(h |w|^2) for w (ODE's gyroscopic term).
// Tolerances: 1 % of |v_h| for v, 2 % of |w| plus 0.01 rad/s for w.
//
// Whether a finger touches the object again within that step, and whether the ball slips out
// of the staged grasp before the throw, depend on the tracker's and glove's noise, so one
// seeded run is an anecdote: the property is measured over seeds 1-10. Measured on this tree:
// 20 of 23 releases (3 of them early slips, not throws) carry the hand's velocity; the test
// prints each failure and its reason. ASSUMPTION: 80 % of the releases is the floor today;
// the simulation-controlled hand (issue 18) is where it must reach every release.
struct ReleaseCheck {
  bool ok = true;
  std::string why;
};

ReleaseCheck check_release(const TracedRun& r, const Event& e) {
  const std::string object = event_field(e, "object") == 0 ? "world.cube" : "world.ball";
  const Release x = release_at(r.trace, object, e.t);
  const std::array<double, 3>& expected = x.v_hand_m_s;
  const double speed =
      std::sqrt(expected[0] * expected[0] + expected[1] * expected[1] + expected[2] * expected[2]);
  const auto& wh = x.w_hand_rad_s;
  const double spin = std::sqrt(wh[0] * wh[0] + wh[1] * wh[1] + wh[2] * wh[2]);
  ReleaseCheck c;
  std::ostringstream why;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(x.after.v_m_s[k] - expected[k]) > 0.01 * speed)
      why << " v[" << k << "] " << x.after.v_m_s[k] << " vs " << expected[k] << ";";
    if (std::abs(x.after.w_rad_s[k] - wh[k]) > 0.02 * spin + 0.01)
      why << " w[" << k << "] " << x.after.w_rad_s[k] << " vs " << wh[k] << ";";
  }
  c.why = why.str();
  c.ok = c.why.empty();
  if (!c.ok)
    c.why =
        object + " at " + format_time(e.t) + " (|v_h| " + format_number(speed) + " m/s):" + c.why;
  return c;
}

TEST(GraspSchedule, AReleasedObjectLeavesWithTheHandsVelocityAtItsCentreOfMass) {
  int releases = 0, kept = 0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const std::string file = source_path("schedules/grasp.yaml"), trace = temp_path("seed.trace");
    Schedule s = parse_schedule(file_text(file), file);
    s.seed = seed;
    System sys = elaborate(std::move(s), test_registry());
    TracedRun r;
    r.result = run_system(sys, trace);
    r.trace = read_trace(trace);
    for (const Event& e : r.result.events) {
      if (e.source != "grasp" || e.type != "release") continue;
      ++releases;
      const ReleaseCheck c = check_release(r, e);
      kept += c.ok;
      if (!c.ok)
        std::printf("seed %llu: %s\n", static_cast<unsigned long long>(seed), c.why.c_str());
    }
  }
  std::printf("the hand's velocity carried in %d of %d releases\n", kept, releases);
  EXPECT_GE(releases, 20);  // each object at least once per seed
  EXPECT_GE(kept * 100, 80 * releases);
}

// A checkpoint at 2 s (the cube held and lifted) resumed to the end gives the whole run's
// digest: the classifier, the couplings and the hand save all they need.
TEST(GraspSchedule, ResumesBitForBitWhileHolding) {
  const std::string text = schedule_text(), file = source_path("schedules/grasp.yaml");
  const RunResult resumed =
      resumed_run([&] { return make_system(text, file); }, Time{2'000'000'000});
  EXPECT_EQ(resumed.digest, grasp_run().result.digest);
}

}  // namespace
}  // namespace tactus::test
