// grasp.classifier's options (classifier.h): the pinned errors of release_rule, hold and
// hold_distance_m, and hold_distance_m on the component alone (its inputs bound to test-owned
// values, as elaboration binds connections).
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>
#include <memory>
#include <string>

#include "components/grasp/classifier.h"
#include "components/grasp/types.h"
#include "components/kernel/component.h"
#include "tests/support/run_helpers.h"
#include "tools/app/registry.h"

namespace tactus::test {
namespace {

const std::string kScene = "schedules/scenes/grasp.yaml";

std::string with_params(const std::string& params) {
  return "run: {duration: 1 s}\ninstances:\n  - name: g\n    impl: grasp.classifier\n"
         "    rate: 200 Hz\n    params: {scene: " +
         source_path(kScene) + ", " + params + "}\n";
}

TEST(ClassifierOptions, BadValuesNameTheirPlaceAndTheChoices) {
  // "    params: {scene: " is 20 characters; the first key after the path and ", ".
  const auto at = [](const std::string& key) {
    return "test.yaml:6:" + std::to_string(23 + source_path(kScene).size() + key.size() + 2);
  };
  EXPECT_EQ(spec_error(with_params("release_rule: opposing")),
            at("release_rule") +
                ": instance 'g', parameter 'release_rule': expected closure or contact, got "
                "'opposing'");
  EXPECT_EQ(
      spec_error(with_params("hold: glue")),
      at("hold") + ": instance 'g', parameter 'hold': expected coupling or friction, got 'glue'");
  EXPECT_EQ(spec_error(with_params("hold_distance_m: -0.01")),
            at("hold_distance_m") +
                ": instance 'g', parameter 'hold_distance_m': must not be negative, got -0.01 "
                "— release_rule contact: an object whose centre of mass is this close to the "
                "palm input's origin is kept (0: unused)");
}

// The classifier alone on grasp.yaml's cube (5 cm at (0.45, -0.15, 0.425)), release_rule
// contact, release_steps 5.
class Alone {
 public:
  explicit Alone(double hold_distance_m, const std::string& more = "") {
    const YAML::Node p = YAML::Load("{scene: " + source_path(kScene) +
                                    ", objects: cube, release_rule: contact, release_steps: 5, "
                                    "hold_distance_m: " +
                                    std::to_string(hold_distance_m) + more + "}");
    Config cfg{"g", 0, &p, SourceLoc{"test"}, "", test_registry()};
    c_ = std::make_unique<grasp::Classifier>(cfg, app::scene_loaders());
    cfg.check_all_used("grasp.classifier");
    bind("contacts", &contacts_);
    bind("joints_rad", &joints_);
    bind("palm", &palm_);
    bind("cube_state", &cube_);
    cube_.p_m = {0.45, -0.15, 0.425};
    cube_.q = {1, 0, 0, 0};
    const physics::Scene s = physics::load_scene(source_path(kScene), app::scene_loaders());
    cube_index_ = s.find_body("cube");
    hand_body_ = s.hands.at(0).first_body;
  }
  // The cube squeezed on all six faces, one hand region per face (force closed), or all six
  // by region 0 (as a kinematic finger sunk into it touches it from inside).
  void squeeze(bool one_region = false) {
    contacts_.contacts.clear();
    const double h = 0.025;
    const double faces[6][3] = {{h, 0, 0},  {-h, 0, 0}, {0, h, 0},
                                {0, -h, 0}, {0, 0, h},  {0, 0, -h}};
    for (int r = 0; r < 6; ++r) {
      physics::Contact c;
      c.body1 = cube_index_;
      c.body2 = hand_body_ + r;
      c.region = one_region ? 0 : r;
      for (int k = 0; k < 3; ++k) {
        c.p_m[k] = cube_.p_m[k] + faces[r][k];
        c.n[k] = -faces[r][k] / h;  // from the hand into the cube
      }
      c.depth_m = 0.001;
      contacts_.contacts.push_back(c);
    }
  }
  void let_go() { contacts_.contacts.clear(); }
  void palm_at(const Vec3& p_m) { palm_.p_m = p_m; }
  // One activation (evaluate and the commit; update only emits events and keeps the report's
  // tally); whether the cube is held after it.
  bool step() {
    Context ctx;
    c_->evaluate(ctx);
    for (StateBase* x : c_->states()) x->commit();
    return static_cast<const grasp::ObjectGrasp*>(c_->find_output("cube")->next())->held != 0;
  }

 private:
  void bind(const std::string& input, const void* value) {
    for (InputBase* in : c_->inputs())
      if (in->spec().name == input) in->bind(value);
  }
  std::unique_ptr<grasp::Classifier> c_;
  physics::ContactList contacts_;
  devices::JointAngles joints_{};
  devices::Pose palm_{};
  physics::BodyState cube_{};
  int cube_index_ = -1, hand_body_ = -1;
};

// Held, then every contact gone: with the palm 4 cm from the cube's centre and
// hold_distance_m 5 cm the cube stays held; the palm moved to 6 cm, the cube is released on
// the 5th activation without contact or nearness (release_steps 5), not before. Without
// hold_distance_m it is released 5 activations after the contacts went.
TEST(ClassifierOptions, AnObjectNearThePalmStaysHeldWithoutContacts) {
  for (double hold_m : {0.05, 0.0}) {
    Alone a(hold_m);
    a.palm_at({0.45, -0.15, 0.465});
    a.squeeze();
    bool held = false;
    for (int k = 0; k < 10; ++k) held = a.step();
    ASSERT_TRUE(held) << hold_m;
    a.let_go();
    for (int k = 1; k <= 40; ++k) {
      held = a.step();
      EXPECT_EQ(held, hold_m > 0 || k < 5) << hold_m << " " << k;
    }
    if (hold_m == 0) continue;
    a.palm_at({0.45, -0.15, 0.485});
    for (int k = 1; k <= 10; ++k) EXPECT_EQ(a.step(), k < 5) << k;
  }
}

// min_regions: six faces pushed by one region pass the closure test; with min_regions 2 they
// never grasp, while the same faces pushed by six regions do.
TEST(ClassifierOptions, MinRegionsKeepsOneRegionFromGrasping) {
  for (int min_regions : {1, 2})
    for (bool one_region : {true, false}) {
      Alone a(0, ", min_regions: " + std::to_string(min_regions));
      a.squeeze(one_region);
      bool held = false;
      for (int k = 0; k < 10; ++k) held = held || a.step();
      EXPECT_EQ(held, min_regions == 1 || !one_region) << min_regions << " " << one_region;
    }
}

}  // namespace
}  // namespace tactus::test
