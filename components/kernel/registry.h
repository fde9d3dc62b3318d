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

#include "components/kernel/component.h"

namespace tactus {

struct Implementation {
  std::string name;
  std::string summary;  // one line for `tactus list`
  std::function<std::unique_ptr<Component>(Config&)> make;
  std::string contract;  // the device contract it fulfils ("glove", ...), "" for none
  // Parameters (a YAML map) `tactus list` builds it with instead of the defaults, e.g.
  // "{port: emulator}" so that listing a hardware adapter never opens a real device.
  std::string list_params;
};

// Checks a built component against the named contract: "" if it fulfils it, else the problem.
using ContractCheck = std::function<std::string(const Component&, const std::string& contract)>;

class Registry {
 public:
  template <class C>
  void add(std::string name, std::string summary, std::string contract = "",
           std::string list_params = "") {
    add_impl({std::move(name), std::move(summary),
              [](Config& cfg) -> std::unique_ptr<Component> { return std::make_unique<C>(cfg); },
              std::move(contract), std::move(list_params)});
  }
  void add_impl(Implementation impl);
  template <class T>
  void add_type() {
    add_type(type_of<T>());
  }
  void add_type(const TypeInfo& t);

  // Elaboration calls it for every instance of an implementation with a contract.
  void set_contract_check(ContractCheck check) { contract_check_ = std::move(check); }
  const ContractCheck& contract_check() const { return contract_check_; }

  const Implementation* find(std::string_view name) const;
  const TypeInfo* find_type(std::string_view name) const;
  // Sorted by name.
  std::vector<const Implementation*> all() const;
  // "did you mean 'x'?" or a list of the known names, for error messages.
  std::string suggest(std::string_view unknown) const;

 private:
  std::map<std::string, Implementation, std::less<>> impls_;
  std::map<std::string, const TypeInfo*, std::less<>> types_;
  ContractCheck contract_check_;
};

}  // namespace tactus
