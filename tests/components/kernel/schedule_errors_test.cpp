// Every schedule in tests/data/bad is rejected before anything runs, with exactly the
// SpecError text pinned here: file:line:column, what is wrong, what was expected, the fix.
//
// A message change is a deliberate act: update the table. A new bad file must be added to
// the table too (ScheduleErrorsTable.CoversEveryFile fails otherwise).
#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "components/kernel/elaborate.h"
#include "components/kernel/schedule.h"
#include "tests/support/run_helpers.h"

namespace tactus::test {
namespace {

struct BadCase {
  const char* file;     // in tests/data/bad
  const char* message;  // the full SpecError text; '@' stands for the file's path
};

void PrintTo(const BadCase& c, std::ostream* os) {
  *os << c.file;
}

// In the order of docs/schedules.md: syntax, run, instances, parameters, connections,
// wiring checks, timeline, expectations.
const BadCase kCases[] = {
    {"yaml_syntax.yaml", "@:10:1: not valid YAML: end of map flow not found"},
    {"duplicate_key.yaml",
     "@:5:3: key 'duration' is given twice in this map (first at @:4:3); keep one"},
    {"alias_bomb.yaml",
     "@:7:49: the document's aliases expand to more than 1000000 nodes beyond its size (an "
     "alias bomb); write the values out"},
    {"alias_cycle.yaml", "@:7:42: an alias refers to a node that contains it (endless nesting)"},
    {"nul_in_impl.yaml",
     "@:5:23: instance 'src': unknown implementation 'signal.si\\0ne'; did you mean "
     "'signal.sine'? (`tactus list` shows all)"},
    {"top_level_unknown_key.yaml",
     "@:9:1: unknown key 'connection' in the schedule; expected one of: tactus, run, "
     "instances, connections, timeline, trace, expect, measure"},
    {"version_unsupported.yaml", "@:2:9: this build reads schedule format version 1; got 2"},
    {"missing_duration.yaml",
     "@:4:3: run: missing key 'duration' (how long to simulate, e.g. 10 s)"},
    {"duration_not_a_duration.yaml",
     "@:4:13: run.duration: expected a duration such as '10 s', '5 ms', '250 us' or '100 "
     "ns', got 'ten'"},
    {"duration_bad_unit.yaml",
     "@:4:13: run.duration: expected a duration such as '10 s', '5 ms', '250 us' or '100 "
     "ns', got '10 parsecs'"},
    {"duration_too_long.yaml",
     "@:3:17: run.duration: duration '9223372036 s' is too long (at most 1000000000 s, about "
     "31 years)"},
    {"seed_negative.yaml", "@:5:9: run.seed: expected a non-negative integer, got -1"},
    {"pacing_unknown.yaml", "@:5:11: run.pacing: expected 'fast' or 'realtime', got 'slow'"},
    {"instance_unknown_key.yaml",
     "@:8:5: unknown key 'rat' in an instance; expected one of: name, impl, rate, offset, "
     "params, variants, defaults, journal"},
    {"variants_unknown_impl.yaml",
     "@:10:7: instance 'glove': variants: unknown implementation 'glove.hw.cyberglov'; did "
     "you mean 'glove.hw.cyberglove'? (`tactus list` shows all)"},
    {"variants_not_map.yaml",
     "@:10:28: instance 'glove': variants: glove.hw.cyberglove: expected a map of parameters, "
     "got a list"},
    {"variant_param_unknown.yaml",
     "@:10:19: instance 'glove': unknown parameter 'noise' for 'glove.sim'; expected one of: "
     "sensors, calibration, hand, lag_s, noise_counts, wrist_switch"},
    {"params_list.yaml", "@:9:13: instance 'src': params: expected a map, got a list"},
    {"rate_bad_unit.yaml",
     "@:8:11: instance 'src': rate: expected a rate such as '90 Hz', '1000/3 Hz' or '2 "
     "kHz', got '90 Hertz'"},
    {"rate_zero.yaml", "@:8:11: instance 'src': rate: rate '0 Hz' must be positive"},
    {"rate_above_1ghz.yaml",
     "@:5:42: instance 'src': rate: rate '2000000 kHz' is above 1 GHz: time counts whole "
     "nanoseconds, so activations less than 1 ns apart cannot be told apart"},
    {"rate_too_slow.yaml",
     "@:5:42: instance 'src': rate: rate '1/10000000000 Hz' is too slow: its period is longer "
     "than 1000000000 s"},
    {"offset_too_long.yaml",
     "@:5:57: instance 'src': offset: duration '9000000000 s' is too long (at most 1000000000 "
     "s, about 31 years)"},
    {"missing_rate.yaml",
     "@:6:5: instance 'src' (signal.sine) has no rate; add e.g. `rate: 100 Hz`"},
    {"rate_not_fixed_step.yaml",
     "@:8:11: instance 'world' (physics.ode): rate 100 Hz differs from 200 Hz, the rate of its "
     "step 0.005 s; leave `rate:` out (it follows `step`), or set `step: 0.01 s` for 100 Hz"},
    {"duplicate_instance.yaml", "@:9:11: instance 'src' is declared twice (first at @:6:5)"},
    {"instance_name_not_identifier.yaml",
     "@:6:11: instance name '2nd-filter' must be an identifier (letters, digits, '_'; not "
     "starting with a digit)"},
    {"unknown_impl.yaml",
     "@:10:11: instance 'lp': unknown implementation 'filter.lowpas'; did you mean "
     "'filter.lowpass'? (`tactus list` shows all)"},
    {"unknown_param.yaml",
     "@:12:14: instance 'lp': unknown parameter 'cutoff' for 'filter.lowpass'; expected "
     "one of: cutoff_Hz, unit"},
    {"param_wrong_type.yaml",
     "@:13:18: instance 'lp', parameter 'cutoff_Hz': expected a number, got 'fast'"},
    {"param_rejected.yaml",
     "@:13:18: instance 'lp', parameter 'cutoff_Hz': must be positive, got -1 — cut-off "
     "frequency (-3 dB)"},
    {"defaults_unknown_input.yaml",
     "@:9:23: instance 'src': defaults: 'scael' is not an input; inputs are: scale"},
    {"connection_unknown_instance.yaml",
     "@:13:5: unknown instance 'sin' in 'sin.y'; instances are: src, lp"},
    {"connection_unknown_port.yaml",
     "@:13:5: 'src.out' is not an output of 'src' (signal.sine); outputs are: y"},
    {"connection_output_as_input.yaml",
     "@:14:5: 'lp.y' is not an input of 'lp' (filter.lowpass); it is an output; inputs "
     "are: u"},
    {"port_ref_no_dot.yaml", "@:13:5: connection source: expected 'instance.port', got 'mix'"},
    {"connection_delayed_not_bool.yaml",
     "@:15:14: connection delayed: expected true or false, got 'yes'"},
    {"unit_mismatch.yaml",
     "@:14:5: unit mismatch: src.y is in 'V' but lp.u expects 'A'; units must match "
     "exactly — insert a conversion component"},
    {"type_mismatch.yaml",
     "@:18:5: type mismatch: stats.count is i64 but amp.u is f64; connected ports must "
     "have the same type"},
    {"two_writers.yaml",
     "@:17:5: input 'lp.u' already has a source: src.y (at @:16:5); an input reads "
     "exactly one source — remove one connection, or add a component that combines them"},
    {"unconnected_input.yaml",
     "@:9:5: input 'lp.u' (f64, V) has no source; connect it (connections: - SOURCE.OUT "
     "-> lp.u) or give it a default (defaults: {u: ...})"},
    {"loop_two.yaml",
     "@:14:5: algebraic loop: fwd.y -> back.u (line 14), back.y -> fwd.u (line 15), back "
     "to fwd.y. Every hop is a direct connection into an input that the target's outputs "
     "depend on within the same instant, so no evaluation order exists. Fix: mark one of "
     "these connections `delayed: true` (it then reads the value committed at the "
     "previous instant), or narrow the feedthrough of a component whose outputs do not "
     "depend on that input"},
    {"loop_three.yaml",
     "@:22:5: algebraic loop: mix.y -> smooth.u (line 22), smooth.y -> damp.u (line 23), "
     "damp.y -> mix.c (line 24), back to mix.y. Every hop is a direct connection into an "
     "input that the target's outputs depend on within the same instant, so no evaluation "
     "order exists. Fix: mark one of these connections `delayed: true` (it then reads the "
     "value committed at the previous instant), or narrow the feedthrough of a component "
     "whose outputs do not depend on that input"},
    {"timeline_after_end.yaml",
     "@:10:5: timeline: entry at 2 s is not before the end of the run (1 s)"},
    {"timeline_connected_input.yaml",
     "@:15:5: timeline: input 'mix.a' is connected; a timeline sets only unconnected "
     "inputs"},
    {"timeline_value_shape.yaml",
     "@:12:12: timeline value for src.scale: expected numbers laid out as f64, got 2 "
     "number(s)"},
    {"expect_unknown_field.yaml",
     "@:15:5: expectation 'lp.y:x': lp.y (f64) is a single number with no fields; remove "
     "`field: x`"},
    {"expect_at_after_end.yaml",
     "@:10:5: expectation 'final value' at 1 s is not before the end of the run (1 s)"},
    {"expect_at_and_during.yaml", "@:11:9: an expectation has either 'at' or 'during', not both"},
    {"expect_count_and_min_count.yaml",
     "@:7:41: 'count' and 'min_count' contradict each other; give 'count' alone, or the bounds"},
    {"expect_happened_and_max_count.yaml",
     "@:7:48: 'happened' and 'max_count' contradict each other; give 'happened' alone, or the "
     "bounds"},
    {"expect_stat_unknown.yaml",
     "@:10:72: expectation 'mostly up': unknown stat 'median'; expected one of: min, max, mean, "
     "final"},
    {"expect_stat_with_at.yaml", "@:10:5: 'min'/'max'/'stat' go with 'during', not with 'at'"},
};

std::string bad_dir() {
  return source_path("tests/data/bad");
}
std::string bad_path(const std::string& file) {
  return bad_dir() + "/" + file;
}

std::string expand(const std::string& pinned, const std::string& path) {
  std::string out;
  for (char c : pinned) out += c == '@' ? path : std::string(1, c);
  return out;
}

// The SpecError that loading and elaborating `path` throws; "(no SpecError)" if none.
std::string load_error(const std::string& path) {
  try {
    elaborate(load_schedule(path), test_registry());
  } catch (const SpecError& e) {
    return e.what();
  }
  return "(no SpecError)";
}

class ScheduleErrors : public ::testing::TestWithParam<BadCase> {};

TEST_P(ScheduleErrors, ExactMessage) {
  const std::string path = bad_path(GetParam().file);
  const std::string want = expand(GetParam().message, path);
  EXPECT_EQ(load_error(path), want);
  // The same text parsed from memory under the same name gives the same message.
  EXPECT_EQ(spec_error(test::file_text(path), path), want);
}

std::string case_name(const ::testing::TestParamInfo<BadCase>& info) {
  std::string n = std::filesystem::path(info.param.file).stem().string();
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(, ScheduleErrors, ::testing::ValuesIn(kCases), case_name);

TEST(ScheduleErrorsTable, CoversEveryFile) {
  std::set<std::string> on_disk, pinned;
  for (const auto& entry : std::filesystem::directory_iterator(bad_dir()))
    if (entry.is_regular_file()) on_disk.insert(entry.path().filename().string());
  for (const auto& c : kCases)
    EXPECT_TRUE(pinned.insert(c.file).second) << c.file << " is in the table twice";
  for (const auto& f : on_disk)
    EXPECT_TRUE(pinned.count(f)) << "tests/data/bad/" << f
                                 << " has no pinned message in schedule_errors_test.cpp";
  for (const auto& f : pinned)
    EXPECT_TRUE(on_disk.count(f)) << "the table pins tests/data/bad/" << f
                                  << ", which does not exist";
}

TEST(ScheduleErrorsTable, EveryFileSaysWhatIsWrong) {
  for (const auto& c : kCases) {
    const std::string text = test::file_text(bad_path(c.file));
    EXPECT_TRUE(text.rfind("# Bad: ", 0) == 0)
        << c.file << " must start with a '# Bad: ...' line saying what is wrong";
  }
}

TEST(ScheduleErrorsTable, MissingFile) {
  const std::string path = bad_path("no_such_schedule.yaml");
  ASSERT_FALSE(std::filesystem::exists(path));
  EXPECT_EQ(load_error(path), path + ": cannot open schedule: No such file or directory");
}

}  // namespace
}  // namespace tactus::test
