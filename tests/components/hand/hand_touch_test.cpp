// The hand in the physics world: a scene's `hands:` entry, kinematic proxies pushing a free box
// with the hand's velocity, proxies felt against static geometry, the hand-only schedule
// (schedules/hand.yaml) checked step by step, and the errors of a mismatched hand.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "components/hand/hand_model.h"
#include "components/hand/joint_mapping.h"
#include "components/haptics/penetration.h"
#include "components/physics/ode_world.h"
#include "components/physics/scene.h"
#include "models/devices/postures.h"
#include "tests/support/device_support.h"
#include "tools/app/registry.h"

namespace tactus::test {
namespace {

using physics::BodyState;

physics::Scene scene(const std::string& yaml) {
  return physics::parse_scene(yaml, "hand_scene.yaml", app::scene_loaders());
}

std::string scene_error(const std::string& yaml) {
  try {
    scene(yaml);
  } catch (const SpecError& e) {
    return e.what();
  }
  return "";
}

TEST(HandScene, AHandEntryMakesOneKinematicBodyPerProxyWithItsRegion) {
  const physics::Scene s = scene(R"(
bodies:
  - {name: box, shape: box, size_m: [0.1, 0.1, 0.1], p_m: [0, 0, 0.05]}
hands:
  - {name: left_hand, side: left, length_m: 0.17, breadth_m: 0.08, p_m: [0, 0.5, 0.3]}
static:
  - {name: ground, shape: plane, normal: [0, 0, 1]}
)");
  hand::HandDimensions d{0.17, 0.08, devices::Hand::kLeft};
  hand::HandModel model(d);
  model.set_state({});
  ASSERT_EQ(s.hands.size(), 1u);
  const physics::HandSpec& h = s.hands[0];
  EXPECT_TRUE(h.left);
  EXPECT_EQ(h.first_body, 1);  // after the file's bodies, before static geometry
  ASSERT_EQ(h.body_count, static_cast<int>(model.proxies().size()));
  ASSERT_EQ(s.bodies.size(), 1u + model.proxies().size() + 1u);
  EXPECT_TRUE(s.bodies.back().is_static);
  for (int k = 0; k < h.body_count; ++k) {
    const physics::Body& b = s.bodies[static_cast<size_t>(h.first_body + k)];
    const auto& p = model.proxies()[static_cast<size_t>(k)];
    EXPECT_EQ(b.name, "left_hand_" + p.name);
    EXPECT_TRUE(b.kinematic);
    EXPECT_EQ(b.region, p.region);
    // The flat hand at the wrist pose (no rotation): the model's proxy poses, shifted.
    const auto& X = model.proxy_pose(k);
    EXPECT_NEAR(b.pose.p_m[0], X.p_m[0], 1e-12);
    EXPECT_NEAR(b.pose.p_m[1], X.p_m[1] + 0.5, 1e-12);
    EXPECT_NEAR(b.pose.p_m[2], X.p_m[2] + 0.3, 1e-12);
    if (p.shape == hand::HandModel::Proxy::kCapsule) {
      EXPECT_EQ(b.shape.kind, physics::Shape::kCapsule);
      EXPECT_EQ(b.shape.radius_m, p.size[0]);
      EXPECT_EQ(b.shape.length_m, 2 * p.size[1]);
    } else {
      EXPECT_EQ(b.shape.kind, physics::Shape::kBox);
      EXPECT_EQ(b.shape.size_m[2], 2 * p.size[2]);
    }
  }
}

TEST(HandScene, BadHandEntriesNameTheirPlace) {
  EXPECT_EQ(scene_error("hands:\n  - {name: h, side: middle}\n"),
            "hand_scene.yaml:2:21: hand 'h': side must be right or left, got 'middle'");
  EXPECT_EQ(scene_error("hands:\n  - {name: h, length_m: 1}\n"),
            "hand_scene.yaml:2:25: hand 'h': length_m must be between 0.05 and 0.4 m");
  EXPECT_EQ(
      scene_error("bodies:\n  - {name: h, shape: sphere, radius_m: 1}\nhands:\n  - {name: h}\n"),
      "hand_scene.yaml:4:12: body 'h' is declared twice");
  EXPECT_EQ(scene_error("bodies:\n  - {name: h_palm, shape: sphere, radius_m: 1}\n"
                        "hands:\n  - {name: h}\n"),
            "hand_scene.yaml:4:12: hand 'h': its body 'h_palm' is already declared");
  EXPECT_EQ(scene_error("hands:\n  - {name: h, p_m: [0, 0]}\n"),
            "hand_scene.yaml:2:20: hand 'h': p_m: expected a list of 3 numbers, got a list");
  // Without a hand model (a program that did not link one) the entry is refused.
  try {
    physics::parse_scene("hands:\n  - {name: h}\n", "x.yaml", {app::scene_loaders().mesh, {}, {}});
    ADD_FAILURE() << "accepted";
  } catch (const SpecError& e) {
    EXPECT_STREQ(e.what(),
                 "x.yaml:2:5: hand 'h': this program has no hand model to build the proxies from");
  }
}

// The hand hangs fingers down (identity orientation) beside a free box on the ground (mu 0.5)
// and moves toward it along -y (the palm's side) at 0.2 m/s. The fingers reach the box at
// 0.2 s; the first impact throws it ahead by up to 15 % faster (the contacts' penetration
// correction), friction brings it back against the fingers within 0.1 s, and from then on it
// moves with them: a kinematic body has infinite mass and the contact is inelastic
// (restitution 0). Checked over the second half second: the box's speed is the hand's to 1 %
// at every step, and so is its displacement.
TEST(HandPhysics, KinematicProxiesPushAFreeBoxWithTheHandsVelocity) {
  const physics::Scene s = scene(R"(
bodies:
  - {name: box, shape: box, size_m: [0.1, 0.1, 0.1], mass_kg: 0.5, p_m: [0, -0.1, 0.05]}
hands:
  - {name: hand, p_m: [0, 0, 0.21]}
static:
  - {name: ground, shape: plane, normal: [0, 0, 1]}
)");
  physics::OdeWorld world(s, {});
  const physics::HandSpec& h = s.hands[0];
  std::vector<BodyState> start;
  for (int k = 0; k < h.body_count; ++k)
    start.push_back(world.state(static_cast<size_t>(h.first_body + k)));
  const double v = -0.2, dt = 0.005;
  int touching_steps = 0;
  double y_half = 0, worst = 0;
  for (int step = 0; step < 200; ++step) {  // 1 s: the fingers reach the box after ~0.2 s
    for (int k = 0; k < h.body_count; ++k) {
      BodyState b = start[static_cast<size_t>(k)];
      b.p_m[1] += v * step * dt;
      b.v_m_s = {0, v, 0};
      world.set_state(static_cast<size_t>(h.first_body + k), b);
    }
    world.step(dt, 1);
    bool touching = false;
    for (const physics::Contact& c : world.contacts()) {
      const bool hand1 = c.body1 >= h.first_body && c.body1 < h.first_body + h.body_count;
      const bool hand2 = c.body2 >= h.first_body && c.body2 < h.first_body + h.body_count;
      EXPECT_FALSE(hand1 && hand2) << "two proxies of one hand collided";
      if (c.body1 == 0 && hand2) {
        touching = true;
        EXPECT_GE(c.region, 1);  // a finger: index..little (the palm is above the box)
        EXPECT_LE(c.region, 4);
      }
    }
    touching_steps += touching;
    if (step == 100) y_half = world.state(0).p_m[1];
    if (step >= 100) worst = std::max(worst, std::abs(world.state(0).v_m_s[1] - v));
  }
  EXPECT_GT(touching_steps, 150);
  const BodyState box = world.state(0);
  EXPECT_LT(worst, 0.01 * std::abs(v));
  EXPECT_NEAR(box.p_m[1] - y_half, v * 99 * dt, 0.01 * std::abs(v * 99 * dt));
  EXPECT_NEAR(box.v_m_s[0], 0, 1e-3);
  EXPECT_NEAR(box.p_m[2], 0.05, 1e-3);  // pushed along the ground, not lifted or tipped
}

// A fingertip pressed 3 mm into static ground is felt with that depth (no dynamic body: the
// contact makes no joint and pushes nothing); the other proxies, above, make no contact.
TEST(HandPhysics, ProxiesAreFeltAgainstStaticGeometry) {
  const hand::HandModel model;  // right, 0.19 x 0.085 m: the flat middle fingertip at -L
  const double wrist_z = 0.19 - 0.003;
  const physics::Scene s =
      scene("hands:\n  - {name: hand, p_m: [0, 0, " + std::to_string(wrist_z) +
            "]}\nstatic:\n  - {name: ground, shape: plane, normal: [0, 0, 1]}\n");
  physics::OdeWorld world(s, {});
  world.step(0.005, 1);
  ASSERT_FALSE(world.contacts().empty());
  const int ground = static_cast<int>(s.bodies.size()) - 1;
  for (const physics::Contact& c : world.contacts()) {
    EXPECT_EQ(c.body2, ground);
    EXPECT_EQ(c.region, 2) << "only the middle fingertip reaches the ground";
    EXPECT_NEAR(c.depth_m, 0.003, 1e-9);
  }
  EXPECT_EQ(world.kinetic_energy_J(), 0.0);
}

// How far each region's proxies reach below the wrist for a posture, the hand hanging fingers
// down (z of H along the world's z).
std::array<double, 6> reach_m(hand::HandModel& model, const devices::JointAngles& glove22) {
  // Through the 18-sensor glove: its DIPs are estimated from the PIPs (the default rule).
  std::vector<double> sensors;
  for (int i : devices::kGlove18Sensors) sensors.push_back(glove22[static_cast<size_t>(i)]);
  const devices::JointAngles joints = hand::map_glove(sensors, 18, hand::MappingParams{});
  std::array<double, hand::HandModel::kJoints> q{};
  for (int i = 0; i < hand::HandModel::kJoints; ++i) q[i] = joints[model.joints()[i].glove];
  model.set_state(q);
  std::array<double, 6> reach{};
  for (size_t i = 0; i < model.proxies().size(); ++i) {
    const auto& p = model.proxies()[i];
    const auto& X = model.proxy_pose(static_cast<int>(i));
    const Eigen::Quaterniond R = to_eigen(X.q);
    const Eigen::Vector3d c = to_eigen(X.p_m);
    double lowest = 0;
    if (p.shape == hand::HandModel::Proxy::kCapsule) {
      const Eigen::Vector3d a = R * Eigen::Vector3d(0, 0, p.size[1]);
      lowest = std::min((c + a).z(), (c - a).z()) - p.size[0];
    } else {
      for (int k = 0; k < 8; ++k) {
        const Eigen::Vector3d e((k & 1 ? 1 : -1) * p.size[0], (k & 2 ? 1 : -1) * p.size[1],
                                (k & 4 ? 1 : -1) * p.size[2]);
        lowest = std::min(lowest, (c + R * e).z());
      }
    }
    double& r = reach[static_cast<size_t>(p.region)];
    r = std::max(r, -lowest);
  }
  return reach;
}

// The schedule's press heights are the block's top plus the extended finger's reach minus the
// 4 mm press, for the posture the schedule gives (a fist with one finger's joints at zero).
TEST(HandSchedule, PressHeightsAreTheBlockTopPlusEachFingersReach) {
  const YAML::Node root = YAML::LoadFile(source_path("schedules/hand.yaml"));
  const YAML::Node keys = root["instances"][0]["params"]["keyframes"];
  hand::HandModel model;
  int presses = 0;
  for (size_t k = 0; k + 2 < keys.size(); ++k) {
    if (!keys[k]["joints"]) continue;
    devices::JointAngles a = devices::find_posture(keys[k]["posture"].as<std::string>())->rad;
    for (const auto& j : keys[k]["joints"]) {
      const auto name = j.first.as<std::string>();
      for (size_t i = 0; i < devices::kGloveJointNames.size(); ++i)
        if (devices::kGloveJointNames[i] == name) a[i] = j.second.as<double>();
    }
    const std::array<double, 6> reach = reach_m(model, a);
    const size_t finger = static_cast<size_t>(presses);  // thumb, index, ... in turn
    const double press_z = keys[k + 2]["wrist"]["p_m"][2].as<double>();
    // Rounded to 0.1 mm in the file.
    EXPECT_NEAR(press_z, 0.10 + reach[finger] - 0.004, 6e-5) << "keyframe " << k;
    // Every other region stays at least 3 cm above the block.
    for (size_t r = 0; r < 6; ++r)
      if (r != finger) {
        EXPECT_LT(reach[r], reach[finger] - 0.03) << "keyframe " << k << " " << r;
      }
    ++presses;
  }
  EXPECT_EQ(presses, 5);
}

const TraceData& hand_schedule_run() {
  static const TraceData d = [] {
    const std::string trace = temp_path("hand_schedule.trace");
    const std::string file = source_path("schedules/hand.yaml");
    System sys = make_system(file_text(file), file);
    const RunResult r = run_system(sys, trace);
    for (const ExpectResult& e : r.expects) EXPECT_TRUE(e.passed) << e.name << ": " << e.detail;
    return read_trace(trace);
  }();
  return d;
}

// At every step each actuator's amplitude is the law of its region's depth, and each region's
// actuator fires during its own finger's press only.
TEST(HandSchedule, EachActuatorFollowsItsRegionsDepthAtEveryStep) {
  const TraceData& d = hand_schedule_run();
  const Series& amp = d.ports.at("haptics.amplitude");
  const Series& depth = d.ports.at("haptics.depth_m");
  const Series& active = d.ports.at("haptics.active");
  const haptics::PenetrationLaw law{200, 0};
  std::array<int, 6> first_on{-1, -1, -1, -1, -1, -1}, last_on{-1, -1, -1, -1, -1, -1};
  ASSERT_EQ(amp.t.size(), 1500u);  // 7.5 s at 200 Hz
  for (size_t k = 0; k < amp.t.size(); ++k) {
    const auto a = amp.at<devices::Amplitudes>(k), dm = depth.at<devices::Amplitudes>(k);
    const auto bits = active.at<int32_t>(k);
    int on = 0;
    for (int r = 0; r < 6; ++r) {
      EXPECT_EQ(a[r], law.amplitude(dm[r])) << k << " " << r;
      EXPECT_EQ((bits >> r) & 1, a[r] > 0 ? 1 : 0) << k << " " << r;
      if (a[r] > 0) {
        ++on;
        if (first_on[r] < 0) first_on[r] = static_cast<int>(k);
        last_on[r] = static_cast<int>(k);
      }
    }
    EXPECT_LE(on, 1) << "two actuators at once at step " << k;
  }
  // Thumb, index, middle, ring, little in turn, each within its 1.25 s slot; never the palm.
  for (int r = 0; r < 5; ++r) {
    const double t0 = 1.1 + 1.25 * r;
    EXPECT_GE(amp.t[static_cast<size_t>(first_on[r])].to_seconds(), t0 + 0.3) << r;
    EXPECT_LE(amp.t[static_cast<size_t>(last_on[r])].to_seconds(), t0 + 0.95) << r;
  }
  EXPECT_EQ(first_on[5], -1);
}

// Interrupted at 3.2 s (the index just lifted) and resumed from the checkpoint, the run ends
// with the digest of the uninterrupted run.
TEST(HandSchedule, ResumesBitForBit) {
  const std::string file = source_path("schedules/hand.yaml");
  const std::string text = file_text(file);
  System whole = make_system(text, file);
  const RunResult full = run_system(whole);
  const RunResult resumed =
      resumed_run([&] { return make_system(text, file); }, Time{3'200'000'000});
  EXPECT_EQ(resumed.digest, full.digest);
}

// Proxies from a hand of another size than the scene's stop the run at the first step.
TEST(HandSchedule, ProxiesOfAnotherHandStopTheRun) {
  std::string text = file_text(source_path("schedules/hand.yaml"));
  const std::string from = "params: {sensors: 18, length_m: 0.19,";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "params: {sensors: 18, length_m: 0.17,");
  const std::string file = source_path("schedules/hand.yaml");
  System sys = make_system(text, file);
  const Ended e = run_to_end(sys, "");
  EXPECT_NE(e.fault.find("physics 'world': at 0 s, hand_proxies carries 16 proxies of a right "
                         "hand 0.17 m long and 0.085 m broad, but hand 'hand' in "),
            std::string::npos)
      << e.fault;
  EXPECT_NE(e.fault.find("is a right hand 0.19 m long and 0.085 m broad with 16 proxies; give "
                         "the hand component the scene's side, length_m and breadth_m"),
            std::string::npos)
      << e.fault;
}

}  // namespace
}  // namespace tactus::test
