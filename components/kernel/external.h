// external — outputs whose values the program that runs the schedule sets (a controller or a
// learning loop in Python, docs/python.md), between instants.
//
// The schedule declares the ports in `ports`, a map of port name to a type name (`f64`,
// `tactus.Vec3`, as `tactus list` shows them) or to a map {type, unit, frame, doc}:
// `ports: {torque_Nm: {type: f64, unit: N m}, target: tactus.Vec3}`. At each activation the
// instance outputs the value last set for each port (the type's zero value until one is set),
// so a value set while the run is stopped at time t is seen from the instance's first
// activation at or after t. From the command line nothing sets them: they stay at zero.
// Rate: required (`rate:`). Feedthrough: none (no inputs). State: the held values (saved in
// checkpoints).
// Ports:
//   out <port>  *  unit *  frame *  the ports of `ports`, with their types, units and frames
// Parameters:
//   ports  default none  unit ""  range -  map of port name to type name or {type, unit, frame,
//          doc}
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "components/kernel/component.h"

namespace tactus {

struct System;

class External final : public Component {
 public:
  explicit External(Config& cfg);
  ~External() override;
  // The output named `port`, or nullptr.
  const OutputBase* find(std::string_view port) const { return find_output(port); }
  // Holds the value encoded in `bytes` (the canonical encoding of the port's type) for output
  // `port` from the next activation on. SpecError if there is no such port or the bytes are
  // not one whole value of its type.
  void set(std::string_view port, const Bytes& bytes);
  void evaluate(Context& ctx) override;
  void save(ByteWriter& w) const override;
  void load(ByteReader& r) override;

 private:
  std::vector<std::unique_ptr<ErasedOutput>> outs_;
  std::vector<std::unique_ptr<ErasedValue>> held_;  // by output
};

// The instance `name` of `sys` if it is an `external` one. SpecError "no instance named ..."
// (with the closest name) or "instance 'x' is not external ..." otherwise.
External& external_instance(System& sys, std::string_view name);

}  // namespace tactus
