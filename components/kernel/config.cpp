#include "components/kernel/config.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <filesystem>
#include <stdexcept>

#include "components/kernel/value.h"
#include "components/kernel/yaml_util.h"

namespace tactus {

struct Config::Yaml {
  YAML::Node params;
  YAML::Node found;
  std::deque<YAML::Node> trees;  // stable addresses for tree()
};

bool Range::contains(double v) const {
  return (min_open ? v > min : v >= min) && (max_open ? v < max : v <= max);
}

namespace {
std::string with_unit(std::string s, std::string_view unit) {
  return unit.empty() ? s : s + " " + std::string(unit);
}
std::string bound(double b, std::string_view unit) {
  return with_unit(format_number(b), unit);
}
// A range's bounds are in seconds for a duration, else in the parameter's unit (not shown).
std::string_view bounds_unit(const ParamSpec& p) {
  return p.type == "duration" ? "s" : "";
}
}  // namespace

std::string Range::str(std::string_view unit) const {
  const bool low = std::isfinite(min), high = std::isfinite(max);
  if (low && high)
    return with_unit(std::string("in ") + (min_open ? "(" : "[") + format_number(min) + ", " +
                         format_number(max) + (max_open ? ")" : "]"),
                     unit);
  if (low) return (min_open ? "> " : ">= ") + bound(min, unit);
  if (high) return (max_open ? "< " : "<= ") + bound(max, unit);
  return "any";
}

std::string Range::requirement(std::string_view kind, std::string_view unit) const {
  const bool low = std::isfinite(min), high = std::isfinite(max);
  if (low && high) return "expected " + std::string(kind) + " " + str(unit);
  if (low && min == 0) return min_open ? "must be positive" : "must not be negative";
  if (low) return (min_open ? "must be greater than " : "must be at least ") + bound(min, unit);
  return (max_open ? "must be less than " : "must be at most ") + bound(max, unit);
}

std::string ParamSpec::allowed() const {
  std::string s;
  for (const auto& c : choices) s += (s.empty() ? "" : " | ") + c;
  return range ? range->str(bounds_unit(*this)) : s;
}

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

namespace {
// The value of key `name` in the params map, rebound into `out`; false if there is none.
bool find_value(const YAML::Node& params, std::string_view name, YAML::Node& out) {
  if (!params || !params.IsMap()) return false;
  for (auto it = params.begin(); it != params.end(); ++it)
    if (it->first.Scalar() == name) {
      out.reset(it->second);  // rebind; operator= would write into the tree
      return true;
    }
  return false;
}
}  // namespace

bool Config::lookup(std::string_view name, std::string_view type, std::string default_text,
                    std::string_view unit, std::string_view help) {
  ParamSpec& p = declared_.emplace_back();
  p.name = name;
  p.type = type;
  p.default_text = std::move(default_text);
  p.unit = unit;
  p.help = help;
  return find_value(yaml_->params, name, yaml_->found);
}

bool Config::has(std::string_view name) const {
  YAML::Node v;
  return find_value(yaml_->params, name, v);
}

SourceLoc Config::where(std::string_view name) const {
  YAML::Node v;
  return find_value(yaml_->params, name, v) ? loc_of(where_.file, v) : where_;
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

void Config::check_range(const std::optional<Range>& range, double v, const std::string& v_text,
                         std::string_view kind, bool given) {
  if (!range) return;
  ParamSpec& p = declared_.back();
  p.range = range;
  if (range->contains(v)) return;
  if (!given)  // the component's own mistake, which any test of it catches
    throw std::logic_error("parameter '" + p.name + "': the default " + v_text + " is not " +
                           p.allowed());
  // The help says what the number means, which a value in range has to fit.
  throw SpecError(loc_of(where_.file, yaml_->found),
                  what_of(instance_, p.name) + ": " + range->requirement(kind, bounds_unit(p)) +
                      ", got " + v_text + (p.help.empty() ? "" : " — " + p.help));
}

double Config::number(std::string_view name, double def, std::string_view unit,
                      std::string_view help, std::optional<Range> range) {
  const bool given = lookup(name, "number", format_number(def), unit, help);
  const double v = given ? yaml_number(where_.file, yaml_->found, what_of(instance_, name)) : def;
  check_range(range, v, format_number(v), "a number", given);
  return v;
}

int64_t Config::integer(std::string_view name, int64_t def, std::string_view unit,
                        std::string_view help, std::optional<Range> range) {
  const bool given = lookup(name, "integer", std::to_string(def), unit, help);
  const int64_t v = given ? yaml_integer(where_.file, yaml_->found, what_of(instance_, name)) : def;
  check_range(range, static_cast<double>(v), std::to_string(v), "an integer", given);
  return v;
}

int64_t Config::integer(std::string_view name, int64_t def, std::string_view unit,
                        std::string_view help, std::initializer_list<int64_t> allowed) {
  const int64_t v = integer(name, def, unit, help);
  std::vector<std::string> words;
  for (int64_t a : allowed) words.push_back(std::to_string(a));
  check_choice(std::move(words), std::to_string(v), false, has(name));
  return v;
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

void Config::check_choice(std::vector<std::string> allowed, const std::string& v, bool quote,
                          bool given) {
  ParamSpec& p = declared_.back();
  p.choices = std::move(allowed);
  if (std::find(p.choices.begin(), p.choices.end(), v) != p.choices.end()) return;
  if (!given)  // the component's own mistake, which any test of it catches
    throw std::logic_error("parameter '" + p.name + "': the default " + v + " is not " +
                           p.allowed());
  std::string list;
  for (size_t i = 0; i < p.choices.size(); ++i)
    list += (i == 0 ? "" : i + 1 == p.choices.size() ? " or " : ", ") + p.choices[i];
  throw SpecError(
      loc_of(where_.file, yaml_->found),
      what_of(instance_, p.name) + ": expected " + list + ", got " + (quote ? "'" + v + "'" : v));
}

std::string Config::choice(std::string_view name, std::initializer_list<std::string_view> allowed,
                           std::string def, std::string_view help) {
  const bool given = lookup(name, "choice", "\"" + def + "\"", "", help);
  std::string v =
      given ? yaml_text(where_.file, yaml_->found, what_of(instance_, name)) : std::move(def);
  check_choice({allowed.begin(), allowed.end()}, v, true, given);
  return v;
}

std::string Config::path(std::string_view name, std::string def, std::string_view help) {
  std::string p = text(name, std::move(def), help);
  declared_.back().type = "path";
  if (p.empty() || std::filesystem::path(p).is_absolute()) return p;
  return (std::filesystem::path(base_dir_) / p).lexically_normal().string();
}

Duration Config::duration(std::string_view name, Duration def, std::string_view help,
                          std::optional<Range> range_s) {
  const bool given = lookup(name, "duration", format_duration(def), "", help);
  Duration d = def;
  if (given) {
    const YAML::Node n = yaml_->found;
    const std::string s = yaml_text(where_.file, n, what_of(instance_, name));
    try {
      d = parse_duration(s);
    } catch (const std::invalid_argument& e) {
      throw SpecError(loc_of(where_.file, n), what_of(instance_, name) + ": " + e.what());
    }
  }
  check_range(range_s, d.to_seconds(), format_duration(d), "a duration", given);
  return d;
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
