// Device contracts: checked at elaboration, fulfilled by every registered implementation,
// and the generic replay and null devices.
#include <gtest/gtest.h>

#include "components/devices/contracts.h"
#include "components/kernel/elaborate.h"
#include "components/kernel/registry.h"
#include "components/kernel/schedule.h"
#include "tests/support/device_support.h"
#include "tools/app/registry.h"

namespace tactus::test {
namespace {

// A would-be glove that forgot one port and got another's unit wrong.
class HalfGlove final : public Component {
 public:
  explicit HalfGlove(Config& cfg)
      : Component(cfg),
        hand_(this, {"hand_rad", "rad", "", ""}, devices::JointAngles{}),
        raw_(this, {"raw_counts", "", "", ""}),
        angles_(this, {"angles_rad", "deg", "", ""}) {}

 private:
  Input<devices::JointAngles> hand_;
  Output<std::vector<uint8_t>> raw_;
  Output<std::vector<double>> angles_;
};

class NoRaw final : public Component {
 public:
  explicit NoRaw(Config& cfg) : Component(cfg) {}
};

std::string error_with(const char* impl) {
  Registry reg = app::make_registry();
  reg.add<HalfGlove>("glove.half", "tests/components/devices/contracts_test.cpp",
                     "a glove with a wrong unit")
      .contract("glove");
  reg.add<NoRaw>("glove.empty", "tests/components/devices/contracts_test.cpp",
                 "a glove without ports")
      .contract("glove");
  const std::string yaml =
      std::string("run: {duration: 1 s}\ninstances:\n  - name: g\n    impl: ") + impl +
      "\n    rate: 10 Hz\n";
  try {
    elaborate(parse_schedule(yaml, "c.yaml"), reg);
  } catch (const SpecError& e) {
    return e.what();
  }
  return "";
}

TEST(Contracts, AMissingPortIsRejectedAtElaboration) {
  EXPECT_EQ(error_with("glove.empty"),
            "c.yaml:4:11: instance 'g': implementation 'glove.empty' does not fulfil the "
            "'glove' contract: it has no input 'hand_rad' (f64[22], unit rad)");
}

TEST(Contracts, AWrongUnitIsRejectedAtElaboration) {
  EXPECT_EQ(error_with("glove.half"),
            "c.yaml:4:11: instance 'g': implementation 'glove.half' does not fulfil the "
            "'glove' contract: output 'angles_rad' ([f64], unit deg) should be output "
            "'angles_rad' ([f64], unit rad)");
}

// Every implementation registered for a contract offers its ports: the simulated models, the
// adapters (against their emulators) and the null devices.
TEST(Contracts, EveryRegisteredImplementationFulfilsItsContract) {
  int checked = 0;
  for (const Implementation* impl : test_registry().all()) {
    if (impl->contract.empty() || impl->name.ends_with(".replay")) continue;
    const std::string params =
        impl->name.find(".hw.") != std::string::npos ? "{port: emulator}" : "{}";
    const std::string yaml = "run: {duration: 1 s}\ninstances:\n  - {name: d, impl: " + impl->name +
                             ", rate: 10 Hz, params: " + params + "}\n";
    EXPECT_EQ(spec_error(yaml), "") << impl->name;
    ++checked;
  }
  EXPECT_EQ(checked, 9);  // {glove, tracker, haptic} x {sim, hw, null}
}

TEST(Contracts, NullDevicesSayTheyAreAbsent) {
  const std::string trace = temp_path("null.trace");
  System sys = make_system(R"(
run: {duration: 0.2 s}
instances:
  - {name: glove, impl: glove.null, rate: 10 Hz}
  - {name: tracker, impl: tracker.null, rate: 10 Hz}
  - {name: touch, impl: haptic.null, rate: 10 Hz}
)");
  run_system(sys, trace);
  const TraceData d = read_trace(trace);
  for (const char* p : {"glove.health", "tracker.health", "touch.health"})
    EXPECT_EQ(d.ports.at(p).at<devices::Health>(1).state, devices::Health::kAbsent) << p;
  EXPECT_TRUE(d.ports.at("glove.raw_counts").at<std::vector<uint8_t>>(1).empty());
}

// A replay checks the journal against the contract: a tracker's journal is no glove.
TEST(Contracts, AReplayOfAnotherDevicesJournalIsRejected) {
  const std::string journal = temp_path("tracker.journal");
  System rec = make_system(
      "run: {duration: 0.2 s}\ninstances:\n  - {name: t, impl: tracker.sim, "
      "rate: 60 Hz, journal: " +
      journal + "}\n");
  run_system(rec);
  EXPECT_EQ(spec_error("run: {duration: 0.2 s}\ninstances:\n  - {name: g, impl: glove.replay, "
                       "params: {file: " +
                       journal + "}}\n"),
            "test.yaml:3:21: instance 'g': implementation 'glove.replay' does not fulfil the "
            "'glove' contract: it has no output 'raw_counts' ([u8])");
}

}  // namespace
}  // namespace tactus::test
