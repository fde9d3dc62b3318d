#include "components/kernel/config.h"

#include <deque>
#include <filesystem>

#include "components/kernel/value.h"
#include "components/kernel/yaml_util.h"

namespace tactus {

struct Config::Yaml {
  YAML::Node params;
  YAML::Node found;
  std::deque<YAML::Node> trees;  // stable addresses for tree()
};

Config::Config(std::string instance, uint64_t seed, const void* yaml_params, SourceLoc where,
               std::string base_dir, const Registry& registry)
    : instance_(std::move(instance)),
      seed_(seed),
      yaml_(std::make_unique<Yaml>()),
      where_(std::move(where)),
      base_dir_(std::move(base_dir)),
      registry_(&registry) {
  if (yaml_params) yaml_->params.reset(*static_cast<const YAML::Node*>(yaml_params));
}

Config::~Config() = default;

bool Config::lookup(std::string_view name, std::string_view type, std::string default_text,
                    std::string_view unit, std::string_view help) {
  declared_.push_back({std::string(name), std::string(type), std::move(default_text),
                       std::string(unit), std::string(help)});
  if (!yaml_->params || !yaml_->params.IsMap()) return false;
  for (auto it = yaml_->params.begin(); it != yaml_->params.end(); ++it)
    if (it->first.Scalar() == name) {
      yaml_->found.reset(it->second);  // rebind; operator= would write into the tree
      return true;
    }
  return false;
}

SourceLoc Config::where(std::string_view name) const {
  if (yaml_->params && yaml_->params.IsMap())
    for (auto it = yaml_->params.begin(); it != yaml_->params.end(); ++it)
      if (it->first.Scalar() == name) return loc_of(where_.file, it->second);
  return where_;
}

void Config::fail(std::string_view name, const std::string& what) const {
  throw SpecError(where(name),
                  "instance '" + instance_ + "', parameter '" + std::string(name) + "': " + what);
}

namespace {
std::string what_of(const std::string& inst, std::string_view name) {
  return "instance '" + inst + "', parameter '" + std::string(name) + "'";
}
}  // namespace

double Config::number(std::string_view name, double def, std::string_view unit,
                      std::string_view help) {
  const bool given = lookup(name, "number", format_number(def), unit, help);
  return given ? yaml_number(where_.file, yaml_->found, what_of(instance_, name)) : def;
}

int64_t Config::integer(std::string_view name, int64_t def, std::string_view unit,
                        std::string_view help) {
  const bool given = lookup(name, "integer", std::to_string(def), unit, help);
  return given ? yaml_integer(where_.file, yaml_->found, what_of(instance_, name)) : def;
}

bool Config::flag(std::string_view name, bool def, std::string_view help) {
  const bool given = lookup(name, "bool", def ? "true" : "false", "", help);
  return given ? yaml_bool(where_.file, yaml_->found, what_of(instance_, name)) : def;
}

const YAML::Node* Config::tree(std::string_view name, std::string_view type,
                               std::string_view help) {
  if (!lookup(name, type, "none", "", help)) return nullptr;
  yaml_->trees.emplace_back();
  yaml_->trees.back().reset(yaml_->found);
  return &yaml_->trees.back();
}

std::string Config::text(std::string_view name, std::string def, std::string_view help) {
  const bool given = lookup(name, "text", "\"" + def + "\"", "", help);
  return given ? yaml_text(where_.file, yaml_->found, what_of(instance_, name)) : def;
}

std::string Config::path(std::string_view name, std::string def, std::string_view help) {
  std::string p = text(name, std::move(def), help);
  declared_.back().type = "path";
  if (p.empty() || std::filesystem::path(p).is_absolute()) return p;
  return (std::filesystem::path(base_dir_) / p).lexically_normal().string();
}

Duration Config::duration(std::string_view name, Duration def, std::string_view help) {
  const bool given = lookup(name, "duration", format_duration(def), "", help);
  if (!given) return def;
  const YAML::Node n = yaml_->found;
  const std::string s = yaml_text(where_.file, n, what_of(instance_, name));
  try {
    return parse_duration(s);
  } catch (const std::invalid_argument& e) {
    throw SpecError(loc_of(where_.file, n), what_of(instance_, name) + ": " + e.what());
  }
}

std::vector<double> Config::numbers(std::string_view name, std::vector<double> def,
                                    std::string_view unit, std::string_view help) {
  std::string d = "[";
  for (size_t i = 0; i < def.size(); ++i) d += (i ? ", " : "") + format_number(def[i]);
  const bool given = lookup(name, "list of numbers", d + "]", unit, help);
  if (!given) return def;
  const YAML::Node n = yaml_->found;
  if (!n.IsSequence())
    throw SpecError(loc_of(where_.file, n),
                    what_of(instance_, name) + ": expected a list of numbers, got " + yaml_kind(n));
  std::vector<double> v;
  for (const auto& e : n) v.push_back(yaml_number(where_.file, e, what_of(instance_, name)));
  return v;
}

void Config::check_all_used(std::string_view impl) const {
  if (!yaml_->params || yaml_->params.IsNull()) return;
  if (!yaml_->params.IsMap())
    throw SpecError(
        loc_of(where_.file, yaml_->params),
        "instance '" + instance_ + "': params must be a map, got " + yaml_kind(yaml_->params));
  for (auto it = yaml_->params.begin(); it != yaml_->params.end(); ++it) {
    const std::string& key = it->first.Scalar();
    bool known = false;
    for (const auto& p : declared_) known = known || p.name == key;
    if (known) continue;
    std::string list;
    for (const auto& p : declared_) list += (list.empty() ? "" : ", ") + p.name;
    throw SpecError(
        loc_of(where_.file, it->first),
        "instance '" + instance_ + "': unknown parameter '" + key + "' for '" + std::string(impl) +
            "'; expected one of: " + (list.empty() ? "(none: it takes no parameters)" : list));
  }
}

}  // namespace tactus
