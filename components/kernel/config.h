// Parameters of one component instance, as the schedule gives them.
//
// A component reads each parameter once, in its constructor, with its default, unit and help
// text: `double fc = cfg.number("cutoff_Hz", 5.0, "Hz", "cut-off frequency", above(0))`. A
// number, integer or duration may name the values it allows (a Range: above(0), at_least(0),
// between(0, 1)), and a choice (or an integer) its closed set of values; a value outside them
// is a SpecError at the value's file:line:column ("must be positive, got -1 — cut-off
// frequency", "expected a number in [0, 1], got 2 — ...", "expected poll or stream, got
// 'pol'"). The same calls record the parameter's description, allowed values included, which
// `tactus list` prints. has() asks whether the schedule gives a parameter (for parameters that
// exclude each other); fail() reports what no declaration can: checks across parameters or
// against the files they name. After construction the elaborator rejects any key in the
// schedule that no call consumed, listing the known ones.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "components/kernel/error.h"
#include "components/kernel/time.h"

namespace YAML {
class Node;
}

namespace tactus {

class Registry;

// The values a number, integer or duration parameter allows (a duration's in seconds): an
// interval; an end may be open, or absent (infinite).
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false, max_open = false;

  bool contains(double v) const;
  // For `tactus list`: ">= 0", "> 0", "<= 1", "in [0, 1]", "in (0, 180)"; `unit` follows the
  // bounds ("> 0 s").
  std::string str(std::string_view unit = "") const;
  // The requirement, for messages: "must not be negative", "must be positive", "must be at
  // least 1", "must be less than 2", or "expected <kind> in [0, 1]" (kind: "a number").
  std::string requirement(std::string_view kind, std::string_view unit = "") const;
};
constexpr Range at_least(double min) {
  return {.min = min};
}
constexpr Range above(double min) {
  return {.min = min, .min_open = true};
}
constexpr Range between(double min, double max) {
  return {.min = min, .max = max};
}
constexpr Range strictly_between(double min, double max) {
  return {.min = min, .max = max, .min_open = true, .max_open = true};
}

struct ParamSpec {
  std::string name, type, default_text, unit, help;
  std::optional<Range> range;        // number, integer, duration: the values it allows
  std::vector<std::string> choices;  // choice, integer: the words or integers it allows
  // The values allowed, for `tactus list`: "> 0", "in [1, 4]", "> 0 s" (a duration), "poll |
  // stream"; "" if any value of the type.
  std::string allowed() const;
};

class Config {
 public:
  // `params` is an opaque YAML map node (or null for all defaults); `where` is its location;
  // relative paths resolve against `base_dir` (the schedule's directory).
  Config(std::string instance, uint64_t seed, const void* yaml_params, SourceLoc where,
         std::string base_dir, const Registry& registry);
  ~Config();
  Config(const Config&) = delete;
  Config& operator=(const Config&) = delete;

  const std::string& instance() const { return instance_; }
  uint64_t seed() const { return seed_; }
  // Value types by name (the replay of a journal creates ports of recorded types).
  const Registry& registry() const { return *registry_; }

  // `range`: the values allowed; the default must be one of them.
  double number(std::string_view name, double def, std::string_view unit, std::string_view help,
                std::optional<Range> range = {});
  int64_t integer(std::string_view name, int64_t def, std::string_view unit, std::string_view help,
                  std::optional<Range> range = {});
  // An integer from a closed set, such as `sensors: 18` of {18, 22}; `def` is one of them.
  int64_t integer(std::string_view name, int64_t def, std::string_view unit, std::string_view help,
                  std::initializer_list<int64_t> allowed);
  bool flag(std::string_view name, bool def, std::string_view help);
  std::string text(std::string_view name, std::string def, std::string_view help);
  // A word from a closed set, such as `mode: poll` of {"poll", "stream"}; `def` is one of them.
  std::string choice(std::string_view name, std::initializer_list<std::string_view> allowed,
                     std::string def, std::string_view help);
  Duration duration(std::string_view name, Duration def, std::string_view help,
                    std::optional<Range> range_s = {});
  // A file path; a relative path resolves against the schedule's directory. "" stays "".
  std::string path(std::string_view name, std::string def, std::string_view help);
  std::vector<double> numbers(std::string_view name, std::vector<double> def, std::string_view unit,
                              std::string_view help);
  // A structured parameter (a list or map, e.g. keyframes), or nullptr if not given. The
  // component checks it itself; file() and loc_of() give exact places for its messages.
  const YAML::Node* tree(std::string_view name, std::string_view type, std::string_view help);
  // True if the schedule gives parameter `name`, for parameters that exclude each other. It
  // neither declares the parameter nor consumes its key: read it with one of the calls above
  // too (check_all_used rejects a key only has() looked at).
  bool has(std::string_view name) const;
  // The schedule file the parameters come from.
  const std::string& file() const { return where_.file; }

  // A SpecError at the parameter's place in the schedule (or the instance's, if not given).
  [[noreturn]] void fail(std::string_view name, const std::string& what) const;
  // The place of a parameter in the schedule file, or of the params map if it is not given.
  SourceLoc where(std::string_view name) const;

  const std::vector<ParamSpec>& declared() const { return declared_; }
  // Throws SpecError for the first schedule key no parameter call consumed.
  void check_all_used(std::string_view impl) const;

 private:
  struct Yaml;
  // Records the parameter; true if the schedule gives it (then yaml_->found holds it).
  bool lookup(std::string_view name, std::string_view type, std::string default_text,
              std::string_view unit, std::string_view help);
  // Records `range` for the parameter just looked up; SpecError at its value if `v` (given as
  // `v_text`, a `kind` such as "a number") is outside it.
  void check_range(const std::optional<Range>& range, double v, const std::string& v_text,
                   std::string_view kind, bool given);
  // Records `allowed` for the parameter just looked up; SpecError at its value if `v` (quoted
  // in the message if `quote`) is not one of them.
  void check_choice(std::vector<std::string> allowed, const std::string& v, bool quote, bool given);
  std::string instance_;
  uint64_t seed_;
  std::unique_ptr<Yaml> yaml_;
  SourceLoc where_;
  std::string base_dir_;
  const Registry* registry_;
  std::vector<ParamSpec> declared_;
};

}  // namespace tactus
