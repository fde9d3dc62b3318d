#include "kernel/registry.h"

#include <algorithm>

namespace tactus {
namespace {

size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] != b[j - 1] ? 1 : 0)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

void Registry::add_impl(Implementation impl) {
  const std::string name = impl.name;
  if (!impls_.emplace(name, std::move(impl)).second)
    throw SpecError("implementation '" + name + "' registered twice");
}

void Registry::add_type(const TypeInfo& t) {
  const auto [it, inserted] = types_.emplace(t.name, &t);
  if (!inserted && it->second->schema != t.schema)
    throw SpecError("two value types share the name '" + t.name +
                    "' with different fields: " + it->second->schema + " and " + t.schema);
}

const Implementation* Registry::find(std::string_view name) const {
  const auto it = impls_.find(name);
  return it == impls_.end() ? nullptr : &it->second;
}

const TypeInfo* Registry::find_type(std::string_view name) const {
  const auto it = types_.find(name);
  return it == types_.end() ? nullptr : it->second;
}

std::vector<const Implementation*> Registry::all() const {
  std::vector<const Implementation*> v;
  for (const auto& [name, impl] : impls_) v.push_back(&impl);
  return v;
}

std::string Registry::suggest(std::string_view unknown) const {
  std::string best;
  size_t best_d = 4;  // only suggest close names
  for (const auto& [name, impl] : impls_) {
    const size_t d = edit_distance(unknown, name);
    if (d < best_d) best_d = d, best = name;
  }
  if (!best.empty()) return "did you mean '" + best + "'? (`tactus list` shows all)";
  return "`tactus list` shows the known implementations";
}

}  // namespace tactus
