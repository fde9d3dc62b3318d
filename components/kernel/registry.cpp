#include "components/kernel/registry.h"

#include <algorithm>

#include "components/kernel/suggest.h"

namespace tactus {
Registration Registry::add_impl(Implementation impl) {
  const std::string name = impl.name;
  if (!impl.header.ends_with(".h") && !impl.header.ends_with(".cpp"))
    throw SpecError("implementation '" + name + "' names '" + impl.header +
                    "' as its header; give the file with its spec block, from the project root "
                    "(\"components/signal/math.h\"; a test's own component: its .cpp)");
  const auto [it, inserted] = impls_.emplace(name, std::move(impl));
  if (!inserted) throw SpecError("implementation '" + name + "' registered twice");
  return Registration(it->second);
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
  std::vector<std::string_view> names;
  for (const auto& [name, impl] : impls_) names.push_back(name);
  const std::string best = closest_name(unknown, names);
  if (!best.empty()) return "did you mean '" + best + "'? (`tactus list` shows all)";
  return "`tactus list` shows the known implementations";
}

}  // namespace tactus
