// schedules/grasp.yaml end to end: each object is grasped and released once, a released object
// leaves with the hand's velocity at its centre of mass, and the run resumes bit for bit from a
// checkpoint taken while the cube is held.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "devices/device_support.h"
#include "devices/types.h"
#include "physics/types.h"

namespace tactus::test {
namespace {

std::string schedule_text() {
  return file_text(source_path("schedules/grasp.yaml"));
}

struct GraspRun {
  RunResult result;
  TraceData trace;
};

const GraspRun& grasp_run() {
  static const GraspRun r = [] {
    const std::string trace = temp_path("grasp.trace");
    System sys = make_system(schedule_text(), source_path("schedules/grasp.yaml"));
    GraspRun out;
    out.result = run_system(sys, trace);
    out.trace = read_trace(trace);
    return out;
  }();
  return r;
}

double field(const Event& e, const std::string& name) {
  for (const Field& f : e.values)
    if (f.name == name) return f.value;
  ADD_FAILURE() << "event " << e.type << " has no field " << name;
  return NAN;
}

// The index of time t in a series (exact: every series here is at the 200 Hz physics rate or
// holds its value at those instants).
size_t at(const Series& s, Time t) {
  for (size_t k = 0; k < s.t.size(); ++k)
    if (s.t[k] >= t) return k;
  ADD_FAILURE() << "no sample at " << t.ns;
  return 0;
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
      grasped.push_back(field(e, "object"));
      EXPECT_GT(field(e, "epsilon"), 0.01) << "a grasp needs a margin";
    }
    if (e.type == "release") {
      released.push_back(field(e, "object"));
      // As the hand opens in the throw its fingers leave the object before the flexion has
      // fallen open_release_rad: the closure is lost first.
      EXPECT_EQ(field(e, "opened"), 0.0);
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
// for v up to the contacts' impulses (none: the hand's bodies stay unpushed until it lets go)
// and to O(h |w|^2) for w (ODE's gyroscopic term). Tolerances: 1 % of |v_h| for v, 2 % of |w|
// plus 0.01 rad/s for w.
TEST(GraspSchedule, AReleasedObjectLeavesWithTheHandsVelocityAtItsCentreOfMass) {
  const GraspRun& r = grasp_run();
  const Series& v = r.trace.ports.at("hand.v_m_s");
  const Series& w = r.trace.ports.at("hand.w_rad_s");
  const Series& wrist = r.trace.ports.at("hand.wrist");
  int checked = 0;
  for (const Event& e : r.result.events) {
    if (e.source != "grasp" || e.type != "release") continue;
    const std::string object = field(e, "object") == 0 ? "world.cube" : "world.ball";
    const Series& body = r.trace.ports.at(object);
    const auto vh = v.at<std::array<double, 3>>(at(v, e.t));
    const auto wh = w.at<std::array<double, 3>>(at(w, e.t));
    const auto pw = wrist.at<devices::Pose>(at(wrist, e.t)).p_m;
    const auto before = body.at<physics::BodyState>(at(body, e.t));
    const auto after = body.at<physics::BodyState>(at(body, e.t + Duration::millis(5)));
    std::array<double, 3> r_m{}, expected{};
    for (int k = 0; k < 3; ++k) r_m[k] = before.p_m[k] - pw[k];
    expected = {vh[0] + wh[1] * r_m[2] - wh[2] * r_m[1], vh[1] + wh[2] * r_m[0] - wh[0] * r_m[2],
                vh[2] + wh[0] * r_m[1] - wh[1] * r_m[0]};
    const double speed = std::sqrt(expected[0] * expected[0] + expected[1] * expected[1] +
                                   expected[2] * expected[2]);
    const double spin = std::sqrt(wh[0] * wh[0] + wh[1] * wh[1] + wh[2] * wh[2]);
    EXPECT_GT(speed, 0.3) << object << ": a throw";
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(after.v_m_s[k], expected[k], 0.01 * speed) << object << " v[" << k << "]";
      EXPECT_NEAR(after.w_rad_s[k], wh[k], 0.02 * spin + 0.01) << object << " w[" << k << "]";
    }
    ++checked;
  }
  EXPECT_EQ(checked, 2);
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
