#include "components/kernel/yaml_util.h"

#include <charconv>
#include <cmath>

namespace tactus {

double yaml_number(const std::string& file, const YAML::Node& n, const std::string& what) {
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    double v = 0;
    const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec == std::errc() && p == s.data() + s.size() && std::isfinite(v)) return v;
  }
  throw SpecError(loc_of(file, n), what + ": expected a number, got " + yaml_kind(n));
}

int64_t yaml_integer(const std::string& file, const YAML::Node& n, const std::string& what) {
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    int64_t v = 0;
    const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec == std::errc() && p == s.data() + s.size()) return v;
  }
  throw SpecError(loc_of(file, n), what + ": expected an integer, got " + yaml_kind(n));
}

bool yaml_bool(const std::string& file, const YAML::Node& n, const std::string& what) {
  if (n.IsScalar() && (n.Scalar() == "true" || n.Scalar() == "false")) return n.Scalar() == "true";
  throw SpecError(loc_of(file, n), what + ": expected true or false, got " + yaml_kind(n));
}

std::string yaml_text(const std::string& file, const YAML::Node& n, const std::string& what) {
  if (n.IsScalar()) return n.Scalar();
  throw SpecError(loc_of(file, n), what + ": expected text, got " + yaml_kind(n));
}

YAML::Node yaml_need(const std::string& file, const YAML::Node& map, const std::string& where,
                     const char* key, const std::string& what) {
  const auto v = map[key];
  if (!v) throw SpecError(loc_of(file, map), where + ": missing key '" + key + "' (" + what + ")");
  return v;
}

void yaml_check_keys(const std::string& file, const YAML::Node& map, const std::string& where,
                     std::initializer_list<const char*> allowed) {
  if (!map.IsMap())
    throw SpecError(loc_of(file, map), where + ": expected a map, got " + yaml_kind(map));
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string& k = it->first.Scalar();
    bool ok = false;
    for (const char* a : allowed) ok = ok || k == a;
    if (ok) continue;
    std::string list;
    for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
    throw SpecError(loc_of(file, it->first),
                    "unknown key '" + k + "' in " + where + "; expected one of: " + list);
  }
}

}  // namespace tactus
