// haptics.penetration: amplitude proportional to penetration per hand region, the deepest
// contact of a region, contacts without a region, dead zone and saturation, parameter errors,
// and the chain physics.ode -> haptics.penetration -> haptic.sim in a real schedule.
#include "components/haptics/penetration.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "components/kernel/elaborate.h"
#include "components/kernel/registry.h"
#include "components/kernel/schedule.h"
#include "models/devices/vibration_motor.h"
#include "tests/support/run_helpers.h"
#include "tools/app/registry.h"

namespace tactus::haptics {
namespace {

using devices::Amplitudes;
using physics::Contact;
using physics::ContactList;

// test.contacts — out contacts (physics.ContactList, unit "", frame W): from time `from` on,
// one contact per entry of `regions`, with the depth of the same entry of `depths_m`; none
// before.
class ScriptedContacts final : public Component {
 public:
  explicit ScriptedContacts(Config& cfg)
      : Component(cfg),
        from_(cfg.duration("from", Duration{}, "when the contacts appear")),
        contacts_(this, {"contacts", "", "W", "the scripted contacts"}) {
    const auto regions = cfg.numbers("regions", {}, "", "hand region of each contact");
    const auto depths = cfg.numbers("depths_m", {}, "m", "penetration of each contact");
    if (regions.size() != depths.size()) cfg.fail("depths_m", "one depth per region");
    for (size_t i = 0; i < regions.size(); ++i) {
      Contact c;
      c.body1 = static_cast<int32_t>(i);
      c.body2 = static_cast<int32_t>(regions.size());
      c.region = static_cast<int32_t>(regions[i]);
      c.depth_m = depths[i];
      script_.contacts.push_back(c);
    }
  }
  void evaluate(Context& ctx) override {
    contacts_.set(ctx.now() >= Time{from_.ns} ? script_ : ContactList{});
  }

 private:
  Duration from_;
  ContactList script_;
  Output<ContactList> contacts_;
};

const Registry& registry() {
  static const Registry reg = [] {
    Registry r = test::test_registry();
    r.add<ScriptedContacts>("test.contacts", "tests/components/haptics/penetration_test.cpp",
                            "scripted contacts with hand regions");
    return r;
  }();
  return reg;
}

System make(const std::string& yaml) {
  return test::make_system(yaml, "t.yaml", registry());
}

std::string spec_error(const std::string& yaml) {
  return test::spec_error(yaml, "t.yaml", registry());
}

// The component on its own, its input bound to a test-owned list as elaboration binds a
// connection.
struct Mapped {
  Amplitudes amplitude, depth_m;
  int32_t active;
};

class Standalone {
 public:
  explicit Standalone(const std::string& params = "{}") {
    const YAML::Node p = YAML::Load(params);
    Config cfg{"feel", 0, &p, SourceLoc{"test"}, "", registry()};
    c_ = std::make_unique<Penetration>(cfg);
    cfg.check_all_used("haptics.penetration");
    c_->inputs().at(0)->bind(&in_);
    c_->inputs().at(1)->bind(&stretch_);
  }
  Mapped map(const ContactList& list, const Amplitudes& stretch_m = {}) {
    in_ = list;
    stretch_ = stretch_m;
    Context ctx;
    c_->evaluate(ctx);
    return {out("amplitude"), out("depth_m"),
            *static_cast<const int32_t*>(c_->find_output("active")->next())};
  }
  // One activation: evaluate, then update (which keeps the report's tally), then the commit.
  void step(const ContactList& list) {
    map(list);
    Context ctx;
    c_->update(ctx);
    for (StateBase* x : c_->states()) x->commit();
  }
  Penetration& component() { return *c_; }

 private:
  Amplitudes out(const char* port) const {
    return *static_cast<const Amplitudes*>(c_->find_output(port)->next());
  }
  ContactList in_;
  Amplitudes stretch_{};
  std::unique_ptr<Penetration> c_;
};

Contact touch(int32_t region, double depth_m, int32_t body1 = 0, int32_t body2 = 1) {
  Contact c;
  c.body1 = body1;
  c.body2 = body2;
  c.region = region;
  c.depth_m = depth_m;
  return c;
}

constexpr Amplitudes kSilent{};

TEST(PenetrationPorts, MatchThePhysicsOutputAndTheHapticContract) {
  Standalone s;
  const Component& c = s.component();
  ASSERT_EQ(c.inputs().size(), 2u);
  ASSERT_EQ(c.outputs().size(), 3u);
  const InputBase& in = *c.find_input("contacts");
  EXPECT_EQ(in.type().name, "physics.ContactList");
  EXPECT_EQ(in.spec().unit, "");
  EXPECT_EQ(in.spec().frame, "W");
  EXPECT_FALSE(in.has_default());  // a penetration map without contacts is a wiring mistake
  const InputBase& stretch = *c.find_input("stretch_m");
  EXPECT_EQ(stretch.type().name, type_of<Amplitudes>().name);
  EXPECT_EQ(stretch.spec().unit, "m");
  EXPECT_TRUE(stretch.has_default());  // zeros: only `source: stretch` reads it
  EXPECT_EQ(*static_cast<const Amplitudes*>(const_cast<InputBase&>(stretch).default_value()),
            kSilent);
  const OutputBase& a = *c.find_output("amplitude");
  EXPECT_EQ(a.type().name, type_of<Amplitudes>().name);
  EXPECT_EQ(a.spec().unit, "1");
  EXPECT_EQ(a.spec().frame, "");
  const OutputBase& d = *c.find_output("depth_m");
  EXPECT_EQ(d.type().name, type_of<Amplitudes>().name);
  EXPECT_EQ(d.spec().unit, "m");
  const OutputBase& act = *c.find_output("active");
  EXPECT_EQ(act.type().name, type_of<int32_t>().name);
  EXPECT_TRUE(c.feeds(a, in));
  EXPECT_TRUE(c.feeds(d, in));
  EXPECT_TRUE(c.feeds(act, in));
  EXPECT_TRUE(c.feeds(a, stretch));
  // Parameters, with their defaults, for `tactus list`.
  Config cfg{"feel", 0, nullptr, SourceLoc{"test"}, "", registry()};
  Penetration p(cfg);
  ASSERT_EQ(cfg.declared().size(), 4u);
  EXPECT_EQ(cfg.declared()[0].name, "gain_per_m");
  EXPECT_EQ(cfg.declared()[0].default_text, "200");
  EXPECT_EQ(cfg.declared()[0].unit, "1/m");
  EXPECT_EQ(cfg.declared()[1].name, "dead_zone_m");
  EXPECT_EQ(cfg.declared()[1].default_text, "0");
  EXPECT_EQ(cfg.declared()[2].name, "saturation_depth_m");
  EXPECT_EQ(cfg.declared()[2].default_text, "0");
  EXPECT_EQ(cfg.declared()[3].name, "source");
  EXPECT_EQ(cfg.declared()[3].default_text, "\"contacts\"");
  EXPECT_EQ(p.law().gain_per_m, 200.0);
  EXPECT_EQ(p.law().dead_zone_m, 0.0);
}

TEST(PenetrationMap, AmplitudeIsProportionalToDepthInEachRegion) {
  Standalone s;  // 200 /m: 1 at 5 mm
  ContactList list;
  for (int r = 0; r < 6; ++r) list.contacts.push_back(touch(r, 0.0005 * (r + 1), r, 6));
  const Mapped m = s.map(list);
  for (int r = 0; r < 6; ++r) {
    EXPECT_EQ(m.depth_m[r], 0.0005 * (r + 1)) << r;
    EXPECT_DOUBLE_EQ(m.amplitude[r], 200 * 0.0005 * (r + 1)) << r;
  }
  // Twice the depth, twice the amplitude (below saturation).
  const Mapped half = s.map({{touch(2, 0.001)}}), full = s.map({{touch(2, 0.002)}});
  EXPECT_DOUBLE_EQ(half.amplitude[2], 0.2);
  EXPECT_DOUBLE_EQ(full.amplitude[2], 2 * half.amplitude[2]);
  EXPECT_EQ(m.active, 63);
  // A contact of one region moves only its actuator, and sets only its bit.
  for (int r = 0; r < 6; ++r) {
    const Mapped one = s.map({{touch(r, 0.003)}});
    EXPECT_EQ(one.active, 1 << r) << r;
    for (int q = 0; q < 6; ++q) {
      EXPECT_EQ(one.amplitude[q], q == r ? 200 * 0.003 : 0.0) << r << " " << q;
      EXPECT_EQ(one.depth_m[q], q == r ? 0.003 : 0.0) << r << " " << q;
    }
  }
}

TEST(PenetrationMap, TheDeepestContactOfARegionWins) {
  Standalone s;
  // Three contacts of the index finger (several bodies, several points), in every order.
  std::vector<Contact> index = {touch(1, 0.001, 0, 4), touch(1, 0.003, 1, 4),
                                touch(1, 0.002, 1, 5)};
  std::sort(index.begin(), index.end(),
            [](const Contact& a, const Contact& b) { return a.depth_m < b.depth_m; });
  do {
    ContactList list{index};
    list.contacts.push_back(touch(5, 0.0005, 2, 4));  // and a light palm contact
    const Mapped m = s.map(list);
    EXPECT_EQ(m.depth_m, (Amplitudes{0, 0.003, 0, 0, 0, 0.0005}));
    EXPECT_DOUBLE_EQ(m.amplitude[1], 0.6);
    EXPECT_DOUBLE_EQ(m.amplitude[5], 0.1);
    EXPECT_EQ(m.active, 2 | 32);
    for (int r : {0, 2, 3, 4}) EXPECT_EQ(m.amplitude[r], 0.0) << r;
  } while (std::next_permutation(
      index.begin(), index.end(),
      [](const Contact& a, const Contact& b) { return a.depth_m < b.depth_m; }));
}

TEST(PenetrationMap, ContactsWithoutAHandRegionAndNegativeDepthsAreIgnored) {
  Standalone s;
  // Object-object contacts (region -1), however deep, and out-of-range regions.
  Mapped m = s.map({{touch(-1, 0.05), touch(6, 0.004), touch(-7, 0.004)}});
  EXPECT_EQ(m.amplitude, kSilent);
  EXPECT_EQ(m.depth_m, kSilent);
  // A separating contact (negative depth) counts as 0; it does not cancel a real one.
  m = s.map({{touch(3, -0.002)}});
  EXPECT_EQ(m.amplitude, kSilent);
  EXPECT_EQ(m.depth_m, kSilent);
  m = s.map({{touch(3, -0.002), touch(3, 0.001), touch(-1, 0.01)}});
  EXPECT_EQ(m.depth_m, (Amplitudes{0, 0, 0, 0.001, 0, 0}));
  EXPECT_DOUBLE_EQ(m.amplitude[3], 0.2);
  // No contacts, no vibration.
  m = s.map({});
  EXPECT_EQ(m.active, 0);
  EXPECT_EQ(m.amplitude, kSilent);
  EXPECT_EQ(m.depth_m, kSilent);
}

TEST(PenetrationMap, TheOutputIsAPureFunctionOfTheContacts) {
  Standalone s;
  const ContactList a{{touch(0, 0.002), touch(4, 0.004)}}, b{{touch(1, 0.01)}};
  const Mapped first = s.map(a);
  s.map(b);
  s.map({});
  const Mapped again = s.map(a);
  EXPECT_EQ(first.amplitude, again.amplitude);
  EXPECT_EQ(first.depth_m, again.depth_m);
}

// The only state is report()'s tally: per actuator, the activations it vibrated in and its peak.
TEST(PenetrationMap, ReportsWhichActuatorsVibratedHowOftenAndHowStrongly) {
  Standalone s;  // 200 per metre
  EXPECT_EQ(s.component().report(), std::vector<std::string>{"no actuator vibrated"});
  for (const ContactList& list : {ContactList{{touch(0, 0.002), touch(4, 0.004)}},
                                  ContactList{{touch(0, 0.001)}}, ContactList{}, ContactList{}})
    s.step(list);
  // The thumb in 2 of 4 activations, peak 200 × 0.002 = 0.40; the little finger in 1, 0.80.
  const std::vector<std::string> expected{
      "vibration (share of the activations, peak amplitude): thumb 50 % 0.40, little 25 % 0.80"};
  EXPECT_EQ(s.component().report(), expected);
  // The tally is the one declared state, and there is no other (nothing foreign to save).
  ASSERT_EQ(s.component().states().size(), 1u);
  Bytes foreign, state;
  ByteWriter fw(foreign), w(state);
  s.component().save(fw);
  EXPECT_TRUE(foreign.empty());
  s.component().states()[0]->encode(w);
  EXPECT_EQ(state.size(), 8u + 6u * 16u);  // activations; per actuator a count and a peak
  Standalone resumed;
  ByteReader r(state.data(), state.size());
  resumed.component().states()[0]->decode(r);
  EXPECT_EQ(resumed.component().report(), expected);
}

TEST(PenetrationMap, TheDeadZoneShiftsAndTheAmplitudeSaturatesAtOne) {
  Standalone s("{gain_per_m: 250, dead_zone_m: 0.001}");
  auto amp = [&](double d) { return s.map({{touch(4, d)}}).amplitude[4]; };
  EXPECT_EQ(amp(0.0005), 0.0);  // inside the dead zone
  EXPECT_EQ(amp(0.001), 0.0);   // at its edge
  EXPECT_DOUBLE_EQ(amp(0.002), 0.25);
  EXPECT_DOUBLE_EQ(amp(0.003), 0.5);
  EXPECT_DOUBLE_EQ(amp(0.005), 1.0);
  EXPECT_EQ(amp(0.009), 1.0);  // clamped
  EXPECT_EQ(amp(1.0), 1.0);
  // depth_m is the raw penetration, dead zone or not.
  EXPECT_EQ(s.map({{touch(4, 0.0005)}}).depth_m[4], 0.0005);
  // Gain 0 silences everything, even an infinite depth.
  Standalone off("{gain_per_m: 0}");
  EXPECT_EQ(off.map({{touch(0, 0.01), touch(1, INFINITY)}}).amplitude, kSilent);
}

TEST(PenetrationMap, SaturationDepthSetsTheGain) {
  Standalone s("{dead_zone_m: 0.002, saturation_depth_m: 0.004}");
  EXPECT_DOUBLE_EQ(s.component().law().gain_per_m, 500.0);
  auto amp = [&](double d) { return s.map({{touch(0, d)}}).amplitude[0]; };
  EXPECT_EQ(amp(0.002), 0.0);
  EXPECT_DOUBLE_EQ(amp(0.003), 0.5);
  EXPECT_DOUBLE_EQ(amp(0.004), 1.0);
  EXPECT_EQ(amp(0.01), 1.0);
  // Without a dead zone: full amplitude at the saturation depth.
  Standalone t("{saturation_depth_m: 0.01}");
  EXPECT_DOUBLE_EQ(t.component().law().gain_per_m, 100.0);
  EXPECT_DOUBLE_EQ(t.map({{touch(5, 0.0025)}}).amplitude[5], 0.25);
  // saturation_depth_m: 0 is the default (unused) and may be written next to gain_per_m.
  Standalone u("{gain_per_m: 50, saturation_depth_m: 0}");
  EXPECT_EQ(u.component().law().gain_per_m, 50.0);
}

std::string with_params(const std::string& params) {
  return "run: {duration: 1 s}\ninstances:\n  - name: feel\n    impl: haptics.penetration\n"
         "    rate: 1 kHz\n    params: " +
         params + "\n";
}

// `source: stretch`: d_r is stretch_m[r] (negative and NaN as 0), through the same gain, dead
// zone and saturation; the contacts are not read. The default source ignores the stretch.
TEST(PenetrationMap, WithSourceStretchTheDepthIsTheSimulatedHandsStretch) {
  Standalone s("{source: stretch, dead_zone_m: 0.001, saturation_depth_m: 0.006}");
  const ContactList deep{{touch(0, 0.05), touch(5, 0.05)}};
  const Mapped m = s.map(deep, {0.0035, 0.0005, 0.006, 0.02, -0.002, NAN});
  EXPECT_EQ(m.depth_m, (Amplitudes{0.0035, 0.0005, 0.006, 0.02, 0, 0}));
  EXPECT_NEAR(m.amplitude[0], 0.5, 1e-12);  // (3.5 - 1) mm of the 5 mm from 1 to 6 mm
  EXPECT_EQ(m.amplitude[1], 0.0);           // inside the dead zone
  EXPECT_NEAR(m.amplitude[2], 1.0, 1e-12);  // at saturation
  EXPECT_EQ(m.amplitude[3], 1.0);           // beyond it
  EXPECT_EQ(m.amplitude[4], 0.0);
  EXPECT_EQ(m.amplitude[5], 0.0);  // the palm's 5 cm contact is not read
  EXPECT_EQ(m.active, 0b1101);
  EXPECT_EQ(s.map(deep).amplitude, kSilent);  // no stretch, no vibration, whatever touches
  Standalone contacts;
  EXPECT_EQ(contacts.map({}, {0.004, 0.004, 0.004, 0.004, 0.004, 0.004}).amplitude, kSilent);
}

TEST(PenetrationParams, BadValuesAreRejectedAtTheirPlaceWithTheFix) {
  // "    params: {" is 13 characters: the first key's value starts at column 14 + key + 2.
  EXPECT_EQ(spec_error(with_params("{gain_per_m: -1}")),
            "t.yaml:6:26: instance 'feel', parameter 'gain_per_m': must not be negative, got -1 "
            "— amplitude per metre of penetration beyond dead_zone_m (200: full amplitude 5 mm "
            "past it)");
  EXPECT_EQ(spec_error(with_params("{dead_zone_m: -0.001}")),
            "t.yaml:6:27: instance 'feel', parameter 'dead_zone_m': must not be negative, got "
            "-0.001 — penetration below which an actuator stays off (0: none)");
  EXPECT_EQ(spec_error(with_params("{saturation_depth_m: -0.005}")),
            "t.yaml:6:34: instance 'feel', parameter 'saturation_depth_m': must not be "
            "negative, got -0.005 — penetration at which the amplitude reaches 1, instead of "
            "gain_per_m (0: unused)");
  EXPECT_EQ(spec_error(with_params("{dead_zone_m: 0.003, saturation_depth_m: 0.002}")),
            "t.yaml:6:54: instance 'feel', parameter 'saturation_depth_m': must be greater "
            "than dead_zone_m (0.003), got 0.002; the amplitude rises from 0 at dead_zone_m to "
            "1 at saturation_depth_m");
  EXPECT_EQ(spec_error(with_params("{dead_zone_m: 0.003, saturation_depth_m: 0.003}")),
            "t.yaml:6:54: instance 'feel', parameter 'saturation_depth_m': must be greater "
            "than dead_zone_m (0.003), got 0.003; the amplitude rises from 0 at dead_zone_m to "
            "1 at saturation_depth_m");
  EXPECT_EQ(spec_error(with_params("{saturation_depth_m: 0.004, gain_per_m: 200}")),
            "t.yaml:6:34: instance 'feel', parameter 'saturation_depth_m': give gain_per_m or "
            "saturation_depth_m, not both; saturation_depth_m sets the gain to 1 / "
            "(saturation_depth_m - dead_zone_m)");
  EXPECT_EQ(spec_error(with_params("{gain: 200}")),
            "t.yaml:6:14: instance 'feel': unknown parameter 'gain' for 'haptics.penetration'; "
            "expected one of: gain_per_m, dead_zone_m, saturation_depth_m, source");
  EXPECT_EQ(spec_error(with_params("{source: depth}")),
            "t.yaml:6:22: instance 'feel', parameter 'source': expected contacts or stretch, "
            "got 'depth'");
  EXPECT_EQ(spec_error(with_params("{gain_per_m: strong}")),
            "t.yaml:6:26: instance 'feel', parameter 'gain_per_m': expected a number, got "
            "'strong'");
}

TEST(PenetrationSchedule, AnUnconnectedContactsInputIsAnError) {
  const std::string e = spec_error(with_params("{}"));
  EXPECT_EQ(e,
            "t.yaml:3:5: input 'feel.contacts' (physics.ContactList, frame W) has no source; "
            "connect it (connections: - SOURCE.OUT -> feel.contacts) or give it a default "
            "(defaults: {contacts: ...})");
}

// Scripted contacts -> haptics.penetration -> haptic.sim, with expectations: the ports
// connect (type, unit, frame), and the amplitudes reach the simulated CyberTouch.
TEST(PenetrationSchedule, ScriptedContactsDriveTheSimulatedCyberTouch) {
  System sys = make(R"(run: {duration: 0.5 s}
instances:
  - {name: hand, impl: test.contacts, rate: 200 Hz,
     params: {from: 0.1 s, regions: [1, 1, 5, -1, 3], depths_m: [0.001, 0.004, 0.002, 0.05, -0.001]}}
  - {name: feel, impl: haptics.penetration, rate: 1 kHz, params: {saturation_depth_m: 0.008}}
  - {name: touch, impl: haptic.sim, rate: 1 kHz}
connections:
  - hand.contacts -> feel.contacts
  - feel.amplitude -> touch.amplitude
expect:
  - {name: silent before, port: feel.amplitude, field: "[1]", during: [0 s, 0.099 s], max: 0}
  - {name: index, port: feel.amplitude, field: "[1]", during: [0.1 s, 0.499 s], min: 0.4999999, max: 0.5000001}
  - {name: index depth, port: feel.depth_m, field: "[1]", at: 0.3 s, value: 0.004, tol: 1e-15}
  - {name: palm, port: feel.amplitude, field: "[5]", at: 0.3 s, value: 0.25, tol: 1e-9}
  - {name: ring, port: feel.amplitude, field: "[3]", during: [0 s, 0.499 s], max: 0}
  - {name: thumb, port: feel.amplitude, field: "[0]", during: [0 s, 0.499 s], max: 0}
  - {name: index ack, port: touch.acknowledged, field: "[1]", at: 0.3 s, value: 0.50196078431372548, tol: 1e-12}
  - {name: palm ack, port: touch.acknowledged, field: "[5]", at: 0.3 s, value: 0.25098039215686274, tol: 1e-12}
  - {name: middle still, port: touch.vibration, field: "[2]", during: [0 s, 0.499 s], max: 0}
  - {name: index spins, port: touch.vibration, field: "[1]", at: 0.45 s, value: 0.25, tol: 0.03}
)");
  const auto r = test::run_system(sys);
  ASSERT_EQ(r.expects.size(), 10u);
  for (const auto& e : r.expects) EXPECT_TRUE(e.passed) << e.name << ": " << e.detail;
}

// The fingertip (a kinematic sphere tagged `index`, with a soft pad) is pushed at 1 cm/s into a
// block that rests against a static wall, without gravity; the palm (a kinematic sphere tagged
// `palm`) touches nothing. physics.ode makes no contacts between a kinematic body and static
// geometry (nothing dynamic, no force can result), so the box that is pushed is dynamic and the
// wall holds it; the block-wall contacts carry no region.
constexpr const char* kScene = R"(gravity_m_s2: [0, 0, 0]
materials:
  - {name: pad, soft_cfm: 0.01}
static:
  - {name: wall, shape: box, size_m: [0.1, 0.4, 0.4], p_m: [0.25, 0, 0]}
bodies:
  - {name: block, shape: box, size_m: [0.1, 0.1, 0.1], mass_kg: 0.5, p_m: [0.15, 0, 0]}
  - {name: tip, shape: sphere, radius_m: 0.01, kinematic: true, region: index, material: pad,
     p_m: [0.085, 0, 0]}
  - {name: palm, shape: sphere, radius_m: 0.03, kinematic: true, region: palm, p_m: [-0.2, 0, 0]}
)";

std::string physics_schedule(const std::string& scene_file) {
  return "run: {duration: 1 s}\ninstances:\n"
         "  - {name: finger, impl: test.mover, rate: 200 Hz, params: {x0_m: 0.085, vx_m_s: "
         "0.01}}\n"
         "  - {name: world, impl: physics.ode, params: {scene: " +
         scene_file +
         "}}\n"
         "  - {name: feel, impl: haptics.penetration, rate: 1 kHz}\n"
         "  - {name: touch, impl: haptic.sim, rate: 1 kHz}\n"
         "connections:\n"
         "  - finger.pose -> world.tip_target\n"
         "  - world.contacts -> feel.contacts\n"
         "  - feel.amplitude -> touch.amplitude\n";
}

template <class T>
const T& committed(const System& sys, const std::string& instance, const std::string& port) {
  return *static_cast<const T*>(
      sys.instances[sys.find(instance)].component->find_output(port)->committed());
}

TEST(PenetrationPhysics, TheIndexFingerPushedIntoABlockVibratesTheIndexActuatorAlone) {
  const std::string scene = test::temp_path("scene.yaml");
  std::ofstream(scene) << kScene;
  System sys = make(physics_schedule(scene));
  Executor ex(sys, {"", "test", nullptr});
  ex.initialize();
  int touching = 0, unassigned = 0;
  for (int64_t k = 0; k < 1000; ++k) {
    const Time t{k * 1'000'000};
    ex.run_until(t + Duration{1});
    const auto& contacts = committed<ContactList>(sys, "world", "contacts");
    const auto& depth = committed<Amplitudes>(sys, "feel", "depth_m");
    const auto& amp = committed<Amplitudes>(sys, "feel", "amplitude");
    const auto& ack = committed<Amplitudes>(sys, "touch", "acknowledged");
    const auto& vib = committed<Amplitudes>(sys, "touch", "vibration");
    // feel shows the deepest index contact of the solver's list (held between its steps).
    double deepest = 0;
    for (const Contact& c : contacts.contacts) {
      ASSERT_TRUE(c.region == 1 || c.region == -1) << format_time(t) << " " << c.region;
      if (c.region == 1) deepest = std::max(deepest, c.depth_m);
      unassigned += c.region == -1;  // the block against the wall
    }
    ASSERT_EQ(depth[1], deepest) << format_time(t);
    ASSERT_EQ(amp[1], std::min(1.0, 200 * deepest)) << format_time(t);
    ASSERT_EQ(ack[1], devices::quantise_amplitude(amp[1])) << format_time(t);
    // The geometric overlap of the pose one physics step earlier (the contacts of a step are
    // found before it moves anything); the block yields a few micrometres into the wall.
    const double t_pose = static_cast<double>(k / 5) * 0.005 - 0.005;
    EXPECT_NEAR(depth[1], std::max(0.0, 0.085 + 0.01 * t_pose + 0.01 - 0.1), 1e-5)
        << format_time(t);
    for (int r : {0, 2, 3, 4, 5}) {
      ASSERT_EQ(depth[r], 0.0) << format_time(t) << " region " << r;
      ASSERT_EQ(amp[r], 0.0) << format_time(t) << " region " << r;
      ASSERT_EQ(ack[r], 0.0) << format_time(t) << " region " << r;
      ASSERT_EQ(vib[r], 0.0) << format_time(t) << " region " << r;
    }
    if (k <= 505) {
      ASSERT_EQ(vib[1], 0.0) << format_time(t);
    }
    touching += amp[1] > 0;
  }
  EXPECT_GE(touching, 489);     // from the step at 0.51 s on
  EXPECT_GT(unassigned, 1000);  // region -1 contacts were there all along, and ignored
  // 4.9 mm deep at the end: almost full amplitude, and the index motor is spun up.
  EXPECT_GT(committed<Amplitudes>(sys, "feel", "amplitude")[1], 0.97);
  EXPECT_GT(committed<Amplitudes>(sys, "touch", "vibration")[1], 0.5);
  ex.close_files();
}

TEST(PenetrationPhysics, RunsAreDeterministicAndResumeFromACheckpoint) {
  const std::string scene = test::temp_path("scene.yaml");
  std::ofstream(scene) << kScene;
  const std::string yaml = physics_schedule(scene);
  System a = make(yaml), b = make(yaml);
  const auto ra = test::run_system(a), rb = test::run_system(b);
  EXPECT_EQ(ra.digest, rb.digest);
  EXPECT_EQ(test::resumed_run([&] { return make(yaml); }, Time{750'000'000}).digest, ra.digest);
}

}  // namespace
}  // namespace tactus::haptics
