// Small helpers for reading YAML with exact locations and clear messages.
#pragma once

#include <array>
#include <cstdint>
#include <initializer_list>
#include <string>

#include <yaml-cpp/yaml.h>

#include "components/kernel/error.h"
#include "components/kernel/overrides.h"

namespace tactus {

// Where `n` was written: file:line:column, or "--set PATH=VALUE" for a value an override gave.
inline SourceLoc loc_of(const std::string& file, const YAML::Node& n) {
  if (auto o = override_loc(n)) return *o;
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return SourceLoc{file, 0, 0};
  return SourceLoc{file, m.line + 1, m.column + 1};
}

// "a number", "a map", ... for messages.
inline std::string yaml_kind(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Scalar:
      return "'" + n.Scalar() + "'";
    case YAML::NodeType::Null:
      return "nothing";
    default:
      return "an undefined value";
  }
}

// Parses a whole YAML document of `file`. SpecError at the place of the first problem: a syntax
// error ("not valid YAML: ..."), a key given twice in one map (naming both places), or a
// document whose aliases expand to more than kYamlNodeBudget nodes beyond its own size in
// bytes (an alias bomb) or never end (an alias inside its own anchor), so that walking the
// result is bounded by the file's size.
inline constexpr uint64_t kYamlNodeBudget = 1'000'000;
YAML::Node yaml_load(const std::string& text, const std::string& file);

// Parses a YAML scalar as a finite double; throws SpecError naming `what`.
double yaml_number(const std::string& file, const YAML::Node& n, const std::string& what);
int64_t yaml_integer(const std::string& file, const YAML::Node& n, const std::string& what);
bool yaml_bool(const std::string& file, const YAML::Node& n, const std::string& what);
std::string yaml_text(const std::string& file, const YAML::Node& n, const std::string& what);

// The value of `key` in `map`; SpecError "<where>: missing key '<key>' (<what>)" if absent.
YAML::Node yaml_need(const std::string& file, const YAML::Node& map, const std::string& where,
                     const char* key, const std::string& what);
// SpecError at the first key of `map` not in `allowed`, listing the allowed ones.
void yaml_check_keys(const std::string& file, const YAML::Node& map, const std::string& where,
                     std::initializer_list<const char*> allowed);
// A list of exactly N finite numbers.
template <size_t N>
std::array<double, N> yaml_numbers_n(const std::string& file, const YAML::Node& n,
                                     const std::string& what) {
  if (!n.IsSequence() || n.size() != N)
    throw SpecError(loc_of(file, n), what + ": expected a list of " + std::to_string(N) +
                                         " numbers, got " + yaml_kind(n));
  std::array<double, N> v{};
  for (size_t i = 0; i < N; ++i) v[i] = yaml_number(file, n[i], what);
  return v;
}

}  // namespace tactus
