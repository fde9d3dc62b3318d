// The registry: implementations by name, and port value types by stable name.
//
// A schedule picks an implementation with one word (`signal.sine`, later `glove.sim.scripted`,
// `glove.hw.cyberglove`, `glove.replay`), so swapping a simulated device for real hardware
// changes nothing else in the file. Each module registers its implementations and value types
// in one plain function (see components/register_all.h); there is no static-initialisation
// magic.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "kernel/component.h"

namespace tactus {

struct Implementation {
  std::string name;
  std::string summary;  // one line for `tactus list`
  std::function<std::unique_ptr<Component>(Config&)> make;
};

class Registry {
 public:
  template <class C>
  void add(std::string name, std::string summary) {
    add_impl({std::move(name), std::move(summary),
              [](Config& cfg) -> std::unique_ptr<Component> { return std::make_unique<C>(cfg); }});
  }
  void add_impl(Implementation impl);
  template <class T>
  void add_type() {
    add_type(type_of<T>());
  }
  void add_type(const TypeInfo& t);

  const Implementation* find(std::string_view name) const;
  const TypeInfo* find_type(std::string_view name) const;
  // Sorted by name.
  std::vector<const Implementation*> all() const;
  // "did you mean 'x'?" or a list of the known names, for error messages.
  std::string suggest(std::string_view unknown) const;

 private:
  std::map<std::string, Implementation, std::less<>> impls_;
  std::map<std::string, const TypeInfo*, std::less<>> types_;
};

}  // namespace tactus
