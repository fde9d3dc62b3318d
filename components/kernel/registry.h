// The registry: implementations by name, and port value types by stable name.
//
// A schedule picks an implementation with one word (`signal.sine`, later `glove.sim.scripted`,
// `glove.hw.cyberglove`, `glove.replay`), so swapping a simulated device for real hardware
// changes nothing else in the file. Each module registers its implementations and value types
// in one plain function, register_<module>(Registry&); tools/app/registry.h calls them all, above
// every layer. There is no static-initialisation magic.
//
// Every implementation names the header that documents it: its spec block (port and parameter
// tables, docs/architecture.md), which `tactus list IMPL` points to and a test checks against
// the ports and parameters the component declares.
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
  std::string header;   // the header with its spec block, from the project root
  std::string summary;  // one line for `tactus list`
  std::function<std::unique_ptr<Component>(Config&)> make;
  std::string contract;  // the device contract it fulfils ("glove", ...), "" for none
  // Parameters (a YAML map) `tactus list` builds it with instead of the defaults, e.g.
  // "{port: emulator}" so that listing a hardware adapter never opens a real device.
  std::string list_params;
};

// The optional settings of a registered implementation, chained:
// `reg.add<GloveSim>(...).contract("glove").list_params("{port: emulator}")`.
class Registration {
 public:
  explicit Registration(Implementation& impl) : impl_(impl) {}
  Registration& contract(std::string name) {
    impl_.contract = std::move(name);
    return *this;
  }
  Registration& list_params(std::string yaml_map) {
    impl_.list_params = std::move(yaml_map);
    return *this;
  }

 private:
  Implementation& impl_;
};

// Checks a built component against the named contract: "" if it fulfils it, else the problem.
using ContractCheck = std::function<std::string(const Component&, const std::string& contract)>;

class Registry {
 public:
  // Registers C, built as C(cfg, args...) with copies of `args` (pass std::cref to share an
  // object that outlives the registry).
  template <class C, class... Args>
  Registration add(std::string name, std::string header, std::string summary, Args... args) {
    return add_impl({std::move(name), std::move(header), std::move(summary),
                     [... args = std::move(args)](Config& cfg) -> std::unique_ptr<Component> {
                       return std::make_unique<C>(cfg, args...);
                     },
                     "", ""});
  }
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
  Registration add_impl(Implementation impl);
  std::map<std::string, Implementation, std::less<>> impls_;
  std::map<std::string, const TypeInfo*, std::less<>> types_;
  ContractCheck contract_check_;
};

}  // namespace tactus
