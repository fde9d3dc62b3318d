// Config's constrained parameters: ranges, choices and has(). Each rejection is a SpecError
// at the value's file:line:column with one wording per kind of constraint; each constraint is
// recorded for `tactus list`.
#include "components/kernel/config.h"

#include <functional>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "components/kernel/registry.h"

namespace tactus::test {
namespace {

// A Config over `params` (YAML text) as if they were in the file p.yaml.
struct Params {
  explicit Params(const std::string& params) : node(YAML::Load(params)) {}
  YAML::Node node;
  Registry reg;
  Config cfg{"x", 0, &node, SourceLoc{"p.yaml", 1, 1}, "", reg};
};

// The SpecError `read` throws for `params`; "" if it throws none.
std::string error(const std::string& params, const std::function<void(Config&)>& read) {
  Params p(params);
  try {
    read(p.cfg);
  } catch (const SpecError& e) {
    return e.what();
  }
  return "";
}

TEST(ConfigRange, SaysWhatItRequiresInOneWordingPerShape) {
  EXPECT_EQ(above(0).requirement("a number"), "must be positive");
  EXPECT_EQ(at_least(0).requirement("a number"), "must not be negative");
  EXPECT_EQ(at_least(1).requirement("an integer"), "must be at least 1");
  EXPECT_EQ(above(0.5).requirement("a number"), "must be greater than 0.5");
  EXPECT_EQ(Range{.max = 2}.requirement("a number"), "must be at most 2");
  const Range below_2{.max = 2, .max_open = true};
  EXPECT_EQ(below_2.requirement("a number"), "must be less than 2");
  EXPECT_EQ(between(0, 1).requirement("a number"), "expected a number in [0, 1]");
  EXPECT_EQ(strictly_between(0, 180).requirement("a number"), "expected a number in (0, 180)");
  EXPECT_EQ(between(1, 4).requirement("an integer"), "expected an integer in [1, 4]");
  EXPECT_EQ(between(0.001, 1).requirement("a duration", "s"),
            "expected a duration in [0.001, 1] s");
  EXPECT_EQ(above(1).requirement("a duration", "s"), "must be greater than 1 s");
}

TEST(ConfigRange, ContainsItsClosedEndsOnly) {
  EXPECT_TRUE(between(0, 1).contains(0));
  EXPECT_TRUE(between(0, 1).contains(1));
  EXPECT_FALSE(strictly_between(0, 1).contains(0));
  EXPECT_FALSE(strictly_between(0, 1).contains(1));
  EXPECT_FALSE(above(0).contains(0));
  EXPECT_TRUE(at_least(0).contains(0));
  EXPECT_TRUE(at_least(0).contains(1e300));
}

TEST(ConfigRange, ANumberOutsideIsRejectedAtItsValueWithItsMeaning) {
  const auto gain = [](Config& c) { c.number("gain", 1, "1", "the gain", above(0)); };
  EXPECT_EQ(error("{gain: -1}", gain),
            "p.yaml:1:8: instance 'x', parameter 'gain': must be positive, got -1 — the gain");
  EXPECT_EQ(error("{gain: 0}", gain),
            "p.yaml:1:8: instance 'x', parameter 'gain': must be positive, got 0 — the gain");
  EXPECT_EQ(error("{gain: 0.5}", gain), "");
  const auto ratio = [](Config& c) { c.number("ratio", 0.5, "1", "", between(0, 1)); };
  EXPECT_EQ(error("{a: 1,\n ratio: 1.5}", ratio),
            "p.yaml:2:9: instance 'x', parameter 'ratio': expected a number in [0, 1], got 1.5");
  // A value of the wrong type keeps its own message.
  EXPECT_EQ(error("{ratio: half}", ratio),
            "p.yaml:1:9: instance 'x', parameter 'ratio': expected a number, got 'half'");
}

TEST(ConfigRange, AnIntegerOutsideIsRejectedAtItsValue) {
  const auto stations = [](Config& c) { c.integer("stations", 1, "", "receivers", between(1, 4)); };
  EXPECT_EQ(error("{stations: 5}", stations),
            "p.yaml:1:12: instance 'x', parameter 'stations': expected an integer in [1, 4], got "
            "5 — receivers");
  EXPECT_EQ(error("{stations: 4}", stations), "");
}

TEST(ConfigRange, ADurationOutsideIsRejectedInSeconds) {
  const auto step = [](Config& c) {
    c.duration("step", Duration::millis(5), "the step", above(0));
  };
  EXPECT_EQ(error("{step: 0 s}", step),
            "p.yaml:1:8: instance 'x', parameter 'step': must be positive, got 0 s — the step");
  Params p("{step: 2 ms}");
  EXPECT_EQ(p.cfg.duration("step", Duration::millis(5), "the step", above(0)), Duration::millis(2));
  EXPECT_EQ(p.cfg.declared()[0].allowed(), "> 0 s");
}

TEST(ConfigRange, IsRecordedForTheList) {
  Params p("{}");
  EXPECT_EQ(p.cfg.number("a", 1, "Hz", "", above(0)), 1);
  p.cfg.integer("b", 2, "", "", between(1, 4));
  p.cfg.number("c", 3, "", "");
  ASSERT_EQ(p.cfg.declared().size(), 3u);
  EXPECT_EQ(p.cfg.declared()[0].allowed(), "> 0");
  EXPECT_EQ(p.cfg.declared()[1].allowed(), "in [1, 4]");
  EXPECT_FALSE(p.cfg.declared()[2].range);
  EXPECT_EQ(p.cfg.declared()[2].allowed(), "");
}

TEST(ConfigRange, ADefaultOutsideIsTheComponentsMistake) {
  Params p("{}");
  EXPECT_THROW(p.cfg.number("a", 0, "", "", above(0)), std::logic_error);
}

TEST(ConfigChoice, AWordOutsideIsRejectedAtItsValueListingTheWords) {
  const auto mode = [](Config& c) { c.choice("mode", {"poll", "stream", "off"}, "poll", "how"); };
  EXPECT_EQ(error("{mode: pol}", mode),
            "p.yaml:1:8: instance 'x', parameter 'mode': expected poll, stream or off, got 'pol'");
  EXPECT_EQ(error("{mode: [poll]}", mode),
            "p.yaml:1:8: instance 'x', parameter 'mode': expected text, got a list");
  const auto side = [](Config& c) { c.choice("hand", {"right", "left"}, "right", ""); };
  EXPECT_EQ(error("{\n  hand: middle}", side),
            "p.yaml:2:9: instance 'x', parameter 'hand': expected right or left, got 'middle'");
}

TEST(ConfigChoice, ReturnsTheWordOrTheDefaultAndIsRecorded) {
  Params p("{mode: stream}");
  EXPECT_EQ(p.cfg.choice("mode", {"poll", "stream"}, "poll", ""), "stream");
  EXPECT_EQ(p.cfg.choice("other", {"a", "b"}, "b", ""), "b");
  const ParamSpec& s = p.cfg.declared()[0];
  EXPECT_EQ(s.type, "choice");
  EXPECT_EQ(s.default_text, "\"poll\"");
  EXPECT_EQ(s.choices, (std::vector<std::string>{"poll", "stream"}));
  EXPECT_EQ(s.allowed(), "poll | stream");
  EXPECT_THROW(p.cfg.choice("third", {"a", "b"}, "c", ""), std::logic_error);
}

TEST(ConfigChoice, AnIntegerFromASet) {
  const auto sensors = [](Config& c) { c.integer("sensors", 18, "", "", {18, 22}); };
  EXPECT_EQ(error("{sensors: 20}", sensors),
            "p.yaml:1:11: instance 'x', parameter 'sensors': expected 18 or 22, got 20");
  Params p("{sensors: 22}");
  EXPECT_EQ(p.cfg.integer("sensors", 18, "", "", {18, 22}), 22);
  EXPECT_EQ(p.cfg.declared()[0].type, "integer");
  EXPECT_EQ(p.cfg.declared()[0].allowed(), "18 | 22");
}

TEST(ConfigHas, SaysWhetherTheScheduleGivesAParameterAndRecordsNothing) {
  Params p("{a: 1, b: 0}");
  EXPECT_TRUE(p.cfg.has("a"));
  EXPECT_TRUE(p.cfg.has("b"));
  EXPECT_FALSE(p.cfg.has("c"));
  EXPECT_TRUE(p.cfg.declared().empty());
  Params none("");
  EXPECT_FALSE(none.cfg.has("a"));
}

TEST(ConfigHas, DoesNotConsumeAKey) {
  Params p("{a: 1, b: 2}");
  p.cfg.number("a", 0, "", "");
  EXPECT_TRUE(p.cfg.has("b"));
  try {
    p.cfg.check_all_used("test.impl");
    FAIL() << "b is unknown";
  } catch (const SpecError& e) {
    EXPECT_EQ(std::string(e.what()),
              "p.yaml:1:8: instance 'x': unknown parameter 'b' for 'test.impl'; expected one of: "
              "a");
  }
}

}  // namespace
}  // namespace tactus::test
