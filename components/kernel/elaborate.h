// Elaboration: from a parsed schedule to a wired, checked, ordered system. Runs once, before
// anything runs, and stops at the first problem with a SpecError naming file:line:column.
//
// Rules (docs/architecture.md, "Kernel rules"):
//  - every input has exactly one source: a connection, or a default (the component's or the
//    schedule's `defaults:`); never two connections;
//  - connected ports agree exactly on type, unit and frame (a conversion is a component);
//  - a `direct` connection into an input that some output of the target depends on within
//    the instant (feedthrough) orders source before target; a cycle of such edges is an
//    algebraic loop and is rejected with every hop named and the fix;
//  - the evaluation order is a pure function of the file: topological, ties broken by
//    declaration order; observers come last, in declaration order.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "components/kernel/component.h"
#include "components/kernel/registry.h"
#include "components/kernel/schedule.h"

namespace tactus {

struct Instance {
  std::string name, impl;
  Rate rate;
  std::unique_ptr<Component> component;
  std::string journal;  // resolved path of the journal to record, or ""
  SourceLoc loc;
};

struct Connection {
  const OutputBase* from;
  InputBase* to;
  bool delayed;
  SourceLoc loc;
};

struct Stimulus {
  Time at;
  InputBase* target;
  Bytes value;  // canonical encoding of the new value
  SourceLoc loc;
};

struct System {
  Schedule schedule;
  std::vector<Instance> instances;  // declaration order
  std::vector<Connection> connections;
  std::vector<int> order;          // indices into instances: evaluation order, observers last
  std::vector<Stimulus> timeline;  // by time, then file order
  std::vector<const OutputBase*> traced;            // the trace selection (all outputs by default)
  int find(std::string_view instance) const;        // index, or -1
  std::map<std::string, int, std::less<>> by_name;  // instance name -> index (elaborate fills it)
};

System elaborate(Schedule schedule, const Registry& registry);

// Numbers written in a schedule for a value: a number, true/false, or a (nested) list in
// field order. Throws SpecError at the node, starting with `what`.
std::vector<double> yaml_numbers(const std::string& file, const YAML::Node& n,
                                 const std::string& what);

}  // namespace tactus
