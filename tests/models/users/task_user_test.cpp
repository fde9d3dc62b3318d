// user.task (models/users/task_user.h) through the kernel: closing on a scripted felt signal,
// the same seed giving the same user and digest, and bad task lines.
#include "models/users/task_user.h"

#include <algorithm>
#include <vector>

#include <gtest/gtest.h>

#include "models/devices/postures.h"
#include "tests/support/probes.h"
#include "tests/support/run_helpers.h"
#include "tools/app/registry.h"

namespace tactus::users {
namespace {

// test.feel — in hand_rad (f64[22]); out amplitude (f64[6]): digit f's actuator is 1 while its
// first joint (thumb roll, index, middle, ring, little MCP) is at least contact_rad[f]: a
// surface each finger meets at a known angle. Logs every hand it sees.
constexpr std::array<int, kDigits> kFirstJoint = {0, 4, 7, 11, 15};
std::vector<std::pair<int64_t, devices::JointAngles>> g_hands;

class Feel final : public Component {
 public:
  explicit Feel(Config& cfg)
      : Component(cfg),
        contact_rad_(cfg.numbers("contact_rad", {9, 9, 9, 9, 9}, "rad", "per digit")),
        hand_(this, {"hand_rad", "rad", "", "the user's joints"}),
        amplitude_(this, {"amplitude", "1", "", "the felt signal"}) {}
  void evaluate(Context& ctx) override {
    devices::Amplitudes a{};
    for (int f = 0; f < kDigits; ++f)
      a[f] = hand_.get()[kFirstJoint[f]] >= contact_rad_[f] ? 1.0 : 0.0;
    amplitude_.set(a);
    g_hands.emplace_back(ctx.now().ns, hand_.get());
  }

 private:
  std::vector<double> contact_rad_;
  Input<devices::JointAngles> hand_;
  Output<devices::Amplitudes> amplitude_;
};

const Registry& registry() {
  static const Registry reg = [] {
    Registry r = app::make_registry();
    test::register_probes(r);
    r.add<Feel>("test.feel", "tests/models/users/task_user_test.cpp", "scripted felt signal");
    return r;
  }();
  return reg;
}

// The user grasps the cube of schedules/users/scenes/cube_table.yaml (its state from a
// motionless test.mover), feeling what test.feel says; grip and feel threshold fixed.
// `tasks` and `held` (the classifier's held flag, fixed) replace the defaults; `user_params`
// adds lines to the user's params (each "      key: value\n"), `duration` the run's, `cube_vx`
// the cube's speed along x (m/s) and `tail` lines after the connections.
std::string closing_schedule(const std::string& contact_rad, double grip_rad,
                             const std::string& tasks = "grasp cube power above", int held = 0,
                             const std::string& user_params = "",
                             const std::string& duration = "3 s", const std::string& cube_vx = "0",
                             const std::string& tail = "") {
  return "tactus: 1\nrun: {duration: " + duration +
         ", seed: 4}\ninstances:\n"
         "  - name: user\n    impl: user.task\n    rate: 100 Hz\n"
         "    defaults: {cube_grasp: [" +
         std::to_string(held) + ", 0, 0, 0, 0]}\n    params:\n      scene: " +
         test::source_path("schedules/users/scenes/cube_table.yaml") + "\n      tasks: [" + tasks +
         "]\n"
         "      population_params: {grip_mean_rad: " +
         std::to_string(grip_rad) + ", grip_sd_rad: 0}\n" + user_params +
         "  - {name: feel, impl: test.feel, rate: 100 Hz, params: {contact_rad: " + contact_rad +
         "}}\n"
         "  - {name: cube, impl: test.mover, rate: 100 Hz,\n"
         "     params: {x0_m: 0.45, z_m: 0.425, vx_m_s: " +
         cube_vx +
         "}}\n"
         "connections:\n  - user.hand_rad -> feel.hand_rad\n  - feel.amplitude -> user.amplitude\n"
         "  - cube.pose -> user.cube_state\n" +
         tail;
}

// Per digit, its first joint when it was first felt, and the most it reached afterwards.
struct Felt {
  std::array<double, kDigits> at{}, most{};
  std::array<bool, kDigits> felt{};
};
Felt felt_of(const std::vector<double>& contact) {
  Felt r;
  for (const auto& [t, q] : g_hands)
    for (int f = 0; f < kDigits; ++f) {
      const double x = q[kFirstJoint[f]];
      if (!r.felt[f] && x >= contact[f]) r.felt[f] = true, r.at[f] = x, r.most[f] = x;
      if (r.felt[f]) r.most[f] = std::max(r.most[f], x);
    }
  return r;
}

TEST(TaskUser, EachDigitStopsAtTheActivationItFeelsAContact) {
  // Thumb and fingers meet their surfaces at staggered angles beyond the preshape (which opens
  // the fist path to s ≈ 0.44: thumb roll 0.55, finger MCPs 0.64); the little finger never does.
  const std::vector<double> contact = {0.7, 0.8, 0.9, 1.0, 9};
  g_hands.clear();
  System sys =
      test::make_system(closing_schedule("[0.7, 0.8, 0.9, 1.0, 9]", 0), "t.yaml", registry());
  const test::RunResult r = test::run_system(sys);
  const Felt f = felt_of(contact);
  for (int d = 0; d < 4; ++d) {
    ASSERT_TRUE(f.felt[d]) << "digit " << d;
    EXPECT_DOUBLE_EQ(f.most[d], f.at[d]) << "digit " << d << " flexed on after it was felt";
  }
  // The little finger felt nothing: it closed to the end of its path, the fist's MCP (and the
  // hand opened after the hold timed out: no classifier holds anything here).
  double little = 0;
  for (const auto& h : g_hands) little = std::max(little, h.second[15]);
  EXPECT_DOUBLE_EQ(little, devices::find_posture("fist")->rad[15]);
  const auto contacts = std::count_if(r.events.begin(), r.events.end(),
                                      [](const Event& e) { return e.type == "contact"; });
  EXPECT_EQ(contacts, 4);
}

TEST(TaskUser, AfterTheFirstFeltContactADigitSqueezesOnByTheGrip) {
  const std::vector<double> contact = {0.7, 0.8, 0.9, 1.0, 1.05};
  g_hands.clear();
  System sys =
      test::make_system(closing_schedule("[0.7, 0.8, 0.9, 1.0, 1.05]", 0.1), "t.yaml", registry());
  test::run_system(sys);
  const Felt f = felt_of(contact);
  // Each digit's fastest joint moves by the grip: the thumb's roll (0.2 -> 1.0 on the fist
  // path), a finger's PIP (0 -> 1.65), so a finger's MCP (0 -> 1.45) by grip · 1.45/1.65.
  EXPECT_NEAR(f.most[0] - f.at[0], 0.1, 1e-9);
  for (int d = 1; d < kDigits; ++d)
    EXPECT_NEAR(f.most[d] - f.at[d], 0.1 * 1.45 / 1.65, 1e-9) << "digit " << d;
}

// A roll moves the thumb and index joints alone, within the joint limits, the tips
// monotonically in opposite directions; here the cube (a motionless test.mover) does not turn,
// so the roll's outcome is slipped with angle_rad 0.
TEST(TaskUser, ARollMovesOnlyTheThumbAndIndexTipsOppositeWaysWithinTheLimits) {
  g_hands.clear();
  System sys =
      test::make_system(closing_schedule("[0.1, 0.1, 9, 9, 9]", 0.05,
                                         "grasp cube pinch above, roll 60 deg", 1, "", "4 s"),
                        "t.yaml", registry());
  const test::RunResult r = test::run_system(sys);
  const Event* close = nullptr;
  const Event* roll = nullptr;
  for (const Event& e : r.events) {
    if (e.type == "close") close = &e;
    if (e.type == "roll") roll = &e;
  }
  ASSERT_TRUE(close && roll);
  auto field = [](const Event& e, const std::string& name) {
    for (const Field& f : e.values)
      if (f.name == name) return f.value;
    return -1.0;
  };
  EXPECT_EQ(field(*roll, "task"), 2);
  EXPECT_EQ(field(*roll, "outcome"), kSlipped);
  EXPECT_NEAR(field(*roll, "angle_rad"), 0, 1e-12);
  // The hands from the close to the roll's end.
  std::vector<devices::JointAngles> q;
  for (const auto& [t, h] : g_hands)
    if (t >= close->t.ns && t <= roll->t.ns) q.push_back(h);
  ASSERT_GT(q.size(), 10u);
  hand::HandModel model(hand::HandDimensions{0.19, 0.085, devices::Hand::kRight});
  for (int j = 7; j < devices::kHandJoints; ++j)
    EXPECT_EQ(q.back()[j], q.front()[j]) << "joint " << j << " moved";
  const RollPlan plan = plan_roll(model, q.front(), 0.05, 1, 1);  // its tangent at the start
  const auto [thumb0, index0] = thumb_index_tips_H(model, q.front());
  double thumb_last = 0, index_last = 0;
  for (const auto& h : q) {
    for (const hand::JointInfo& j : model.joints())
      if (h[j.glove] != q.front()[j.glove]) {
        EXPECT_GE(h[j.glove], j.min_rad) << j.name;
        EXPECT_LE(h[j.glove], j.max_rad) << j.name;
      }
    const auto [thumb, index] = thumb_index_tips_H(model, h);
    const double t = (thumb - thumb0).dot(plan.tangent_H), i = (index - index0).dot(plan.tangent_H);
    EXPECT_LE(t, thumb_last + 1e-9);
    EXPECT_GE(i, index_last - 1e-9);
    thumb_last = t, index_last = i;
  }
  // From the closing posture of the pinch placement (pinch.h: the pads at a 5 cm box's faces)
  // the thumb extends little along the tangent: 4.4 mm here.
  EXPECT_LT(thumb_last, -0.003);
  EXPECT_GT(index_last, 0.005);
}

// A closed hand the classifier never holds (held 0) tries again: it opens, draws back, reaches
// anew and closes on the same felt surfaces; the task fails only after the last try.
TEST(TaskUser, AGraspThatHoldsNothingIsTriedAgainUpToRegrasps) {
  auto events = [](int regrasps) {
    g_hands.clear();
    System sys = test::make_system(
        closing_schedule("[0.7, 0.8, 0.9, 1.0, 9]", 0, "grasp cube power above", 0,
                         "      regrasps: " + std::to_string(regrasps) + "\n", "10 s"),
        "t.yaml", registry());
    std::vector<std::pair<std::string, double>> r;  // type, outcome
    for (const Event& e : test::run_system(sys).events)
      if (e.source == "user")
        for (const Field& f : e.values)
          if (f.name == "outcome") r.emplace_back(e.type, f.value);
    return r;
  };
  auto count = [](const auto& ev, const std::string& type) {
    return std::count_if(ev.begin(), ev.end(), [&](const auto& e) { return e.first == type; });
  };
  const auto none = events(0);
  EXPECT_EQ(count(none, "regrasp"), 0);
  EXPECT_EQ(count(none, "reach"), 1);
  EXPECT_EQ(count(none, "contact"), 4);
  const auto two = events(2);
  EXPECT_EQ(count(two, "regrasp"), 2);
  EXPECT_EQ(count(two, "reach"), 3);
  EXPECT_EQ(count(two, "contact"), 12);
  ASSERT_FALSE(two.empty());
  EXPECT_EQ(two.back(), std::make_pair(std::string("close"), double(kTimedOut)));
  for (const auto& e : two) {
    if (e.first == "regrasp") {
      EXPECT_EQ(e.second, kTimedOut);
    }
  }
  // Between the tries the hand opened (the index MCP back below the angle it felt at).
  double least_index_mcp = 9;
  bool closed = false;
  for (const auto& [t, q] : g_hands) {
    closed = closed || q[4] >= 0.8;
    if (closed) least_index_mcp = std::min(least_index_mcp, q[4]);
  }
  EXPECT_LT(least_index_mcp, 0.8);
}

// The cube slides along x from the start: the reach planned from where it was when the user
// began follows it (the online correction), ending where the cube has gone; a cube at rest is
// reached as without the correction (the same digest as with correct_m too large to act).
TEST(TaskUser, AReachFollowsAnObjectThatMovedSinceItWasPlanned) {
  struct Run {
    double x_m = 0, reach_s = 0;
    uint64_t digest = 0;
  };
  auto run = [](const std::string& vx, const std::string& params) {
    System sys = test::make_system(
        closing_schedule("[0.7, 0.8, 0.9, 1.0, 9]", 0, "grasp cube power above", 1, params, "3 s",
                         vx,
                         "measure:\n  - {name: x, port: user.wrist, field: \"p_m[0]\", "
                         "stat: final}\n"),
        "t.yaml", registry());
    const test::RunResult r = test::run_system(sys);
    Run out;
    out.digest = r.digest;
    out.x_m = r.measures.at(0).value;
    for (const Event& e : r.events)
      if (e.type == "reach") out.reach_s = e.t.to_seconds();
    return out;
  };
  const std::string off = "      correct_m: 1\n";
  const double v = 0.02;  // m/s
  const Run fixed = run("0.02", off), followed = run("0.02", "");
  // The plan starts after the reaction time (the user of seed 4), at the user's 100 Hz.
  const double plan_s = draw_user(Population::named("default"), 4, "user").reaction_s;
  ASSERT_GT(followed.reach_s, plan_s + 0.5);
  // By the reach's end the cube has gone v · (reach − plan); the last correction aims at where
  // it was at most correct_m (5 mm) plus the delay's travel ago.
  const double gone = v * (followed.reach_s - plan_s);
  EXPECT_LT(followed.x_m - fixed.x_m, gone + 0.001);
  EXPECT_GT(followed.x_m - fixed.x_m, gone - 0.005 - v * 0.11 - 0.001);
  EXPECT_EQ(run("0", off).digest, run("0", "").digest);
  // A cube that slides out of the arm's reach (0.6 m from the wrist's start, the scene's hand at
  // x 0.2 m) is followed only as far as the reach goes.
  const double far_x = run("0.6", "").x_m;
  EXPECT_GT(far_x, run("0.6", off).x_m + 0.05);
  EXPECT_LT(far_x, 0.2 + 0.6);
}

TEST(TaskUser, TheSameSeedGivesTheSameUserAndDigest) {
  const std::string file = test::source_path("schedules/users/cube_table.yaml");
  auto digest = [&](uint64_t seed) {
    Schedule s = load_schedule(file);
    s.seed = seed;
    System sys = elaborate(s, test::test_registry());
    return test::run_system(sys).digest;
  };
  EXPECT_EQ(digest(3), digest(3));
  EXPECT_NE(digest(3), digest(4));
  const Population pop = Population::named("default");
  EXPECT_EQ(draw_user(pop, 3, "user").close_speed_rad_s,
            draw_user(pop, 3, "user").close_speed_rad_s);
}

}  // namespace
}  // namespace tactus::users
