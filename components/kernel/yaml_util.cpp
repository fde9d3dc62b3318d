#include "components/kernel/yaml_util.h"

#include <charconv>
#include <cmath>
#include <unordered_map>

namespace tactus {
namespace {

// Visits every node as the document's users will, aliases expanded, until the budget is spent.
class Walk {
 public:
  Walk(const std::string& file, uint64_t budget) : f_(file), left_(budget) {}
  void node(const YAML::Node& n, int depth = 0) {
    // yaml-cpp refuses documents nested deeper than about 500 levels; deeper is an alias
    // inside its own anchor.
    if (depth > 1000)
      throw SpecError(loc_of(f_, n),
                      "an alias refers to a node that contains it (endless nesting)");
    if (left_-- == 0)
      throw SpecError(loc_of(f_, n),
                      "the document's aliases expand to more than " +
                          std::to_string(kYamlNodeBudget) +
                          " nodes beyond its size (an alias bomb); write the values out");
    if (n.IsSequence()) {
      for (const auto& e : n) node(e, depth + 1);
    } else if (n.IsMap()) {
      std::unordered_map<std::string, YAML::Mark> seen;
      for (auto it = n.begin(); it != n.end(); ++it) {
        if (it->first.IsScalar()) {
          const auto [first, fresh] = seen.emplace(it->first.Scalar(), it->first.Mark());
          if (!fresh) {
            const SourceLoc was{f_, first->second.line + 1, first->second.column + 1};
            throw SpecError(loc_of(f_, it->first), "key '" + it->first.Scalar() +
                                                       "' is given twice in this map (first at " +
                                                       was.str() + "); keep one");
          }
        }
        node(it->first, depth + 1);
        node(it->second, depth + 1);
      }
    }
  }

 private:
  const std::string& f_;
  uint64_t left_;
};

}  // namespace

YAML::Node yaml_load(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw SpecError(SourceLoc{file, e.mark.line + 1, e.mark.column + 1},
                    "not valid YAML: " + e.msg);
  }
  Walk(file, kYamlNodeBudget + text.size()).node(root);
  return root;
}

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
