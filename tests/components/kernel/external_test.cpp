// The `external` implementation: outputs the host program sets between instants (the Python
// module's set_input). Values hold from the next activation on, are digested, survive a
// checkpoint, and every wrong declaration or use is refused with its place.
#include "components/kernel/external.h"

#include <string>

#include <gtest/gtest.h>

#include "components/kernel/executor.h"
#include "tests/support/run_helpers.h"

namespace tactus::test {
namespace {

const std::string kPlant = R"(tactus: 1
run: {duration: 1 s}
instances:
  - name: ctrl
    impl: external
    rate: 10 Hz
    params:
      ports: {u: {type: f64, unit: V}, g: devices.Pose}
  - name: plant
    impl: filter.integrator
    rate: 10 Hz
connections:
  - ctrl.u -> plant.u
)";

Bytes f64_bytes(double v) {
  Bytes b;
  ByteWriter w(b);
  w.f64(v);
  return b;
}

double committed_f64(const System& sys, const std::string& instance, const std::string& port) {
  return *static_cast<const double*>(sys.instances[static_cast<size_t>(sys.find(instance))]
                                         .component->find_output(port)
                                         ->committed());
}

TEST(External, HoldsAValueFromItsNextActivationAndDigestsIt) {
  System sys = make_system(kPlant);
  Executor ex(sys, {});
  ex.initialize();
  ex.run_until(Time{500'000'000});
  external_instance(sys, "ctrl").set("u", f64_bytes(2.0));
  EXPECT_EQ(committed_f64(sys, "ctrl", "u"), 0.0);  // nothing ran yet
  ex.run_until(Time{1'000'000'000});
  EXPECT_EQ(committed_f64(sys, "ctrl", "u"), 2.0);
  EXPECT_GT(committed_f64(sys, "plant", "y"), 0.0);
  System quiet = make_system(kPlant);
  EXPECT_NE(ex.digest(), run_system(quiet).digest);  // the values set are part of the run
}

TEST(External, ACheckpointKeepsTheValuesSet) {
  const auto make = [] {
    System sys = make_system(kPlant);
    external_instance(sys, "ctrl").set("u", f64_bytes(1.5));
    return sys;
  };
  System whole = make();
  EXPECT_EQ(resumed_run(make, Time{400'000'000}).digest, run_system(whole).digest);
}

TEST(External, RefusesWrongUse) {
  System sys = make_system(kPlant);
  const auto error = [&](const std::string& instance, const std::string& port, const Bytes& b) {
    try {
      external_instance(sys, instance).set(port, b);
    } catch (const SpecError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error("plant", "u", f64_bytes(1)),
            "instance 'plant' is not external (its impl is filter.integrator): only an instance "
            "with `impl: external` takes values from the program that runs the schedule");
  EXPECT_EQ(error("ctl", "u", f64_bytes(1)),
            "no instance named 'ctl' in test.yaml; did you mean 'ctrl'?");
  EXPECT_EQ(error("ctrl", "w", f64_bytes(1)), "external 'ctrl' has no port 'w'; did you mean 'u'?");
  EXPECT_EQ(
      error("ctrl", "g", f64_bytes(1)),
      "external 'ctrl', port 'g': not a value of type devices.Pose: truncated data: needed 8 more "
      "bytes, 0 left");
  Bytes twice = f64_bytes(1);
  twice.append(twice.data(), twice.size());
  EXPECT_EQ(error("ctrl", "u", twice),
            "external 'ctrl', port 'u': 8 bytes after a value of type f64");
}

TEST(External, RefusesWrongDeclarations) {
  const auto with_ports = [](const std::string& ports) {
    return spec_error(
        "tactus: 1\nrun: {duration: 1 s}\ninstances:\n  - name: c\n    impl: "
        "external\n    rate: 10 Hz\n    params:\n      ports: " +
        ports + "\n");
  };
  EXPECT_EQ(
      with_ports("{u: f65}"),
      "test.yaml:8:18: instance 'c', port 'u': unknown type 'f65'; `tactus list` shows the types");
  EXPECT_EQ(with_ports("{u: {type: f64, units: V}}"),
            "test.yaml:8:30: unknown key 'units' in instance 'c', port 'u'; expected one of: "
            "type, unit, frame, doc");
  EXPECT_EQ(with_ports("[u]"),
            "test.yaml:8:14: instance 'c', parameter 'ports': expected a map of port name to type, "
            "got a list");
}

}  // namespace
}  // namespace tactus::test
