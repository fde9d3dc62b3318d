// Parameters of one component instance, as the schedule gives them.
//
// A component reads each parameter once, in its constructor, with its default, unit and help
// text: `double fc = cfg.number("cutoff_Hz", 5.0, "Hz", "cut-off frequency")`. The same calls
// record the parameter's description, which `tactus list` prints. After construction the
// elaborator rejects any key in the schedule that no call consumed, listing the known ones.
#pragma once

#include <cstdint>
#include <memory>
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

struct ParamSpec {
  std::string name, type, default_text, unit, help;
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

  double number(std::string_view name, double def, std::string_view unit, std::string_view help);
  int64_t integer(std::string_view name, int64_t def, std::string_view unit, std::string_view help);
  bool flag(std::string_view name, bool def, std::string_view help);
  std::string text(std::string_view name, std::string def, std::string_view help);
  Duration duration(std::string_view name, Duration def, std::string_view help);
  // A file path; a relative path resolves against the schedule's directory. "" stays "".
  std::string path(std::string_view name, std::string def, std::string_view help);
  std::vector<double> numbers(std::string_view name, std::vector<double> def, std::string_view unit,
                              std::string_view help);
  // A structured parameter (a list or map, e.g. keyframes), or nullptr if not given. The
  // component checks it itself; file() and loc_of() give exact places for its messages.
  const YAML::Node* tree(std::string_view name, std::string_view type, std::string_view help);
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
  std::string instance_;
  uint64_t seed_;
  std::unique_ptr<Yaml> yaml_;
  SourceLoc where_;
  std::string base_dir_;
  const Registry* registry_;
  std::vector<ParamSpec> declared_;
};

}  // namespace tactus
