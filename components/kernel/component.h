// The component: the unit every element of tactus is built from.
//
// A component declares, in its constructor, its ports (members of type Input<T>/Output<T>),
// its parameters (through Config), its random streams, optionally a default rate or a fixed
// step (set_fixed_step: the rate is 1/step, and elaboration rejects another), and its
// feedthrough: which inputs each output depends on within one instant (default: all). The
// kernel then calls, at each of the component's activations:
//
//   evaluate(ctx)  compute outputs from inputs and state; do not change state
//   update(ctx)    advance state from inputs (direct inputs show this instant's values)
//   -- the kernel commits every output of the instant at once, then runs observers --
//   emit(ctx)      side effects (hardware writes), after the commit; never changes outputs
//
// plus initialize(ctx) once before the first instant and finish() once after the run's last
// instant (flush buffered output; a failure there is a RunError). A component's state is
// declared as State<T> members (kernel/state.h): the kernel commits it after update, saves it
// in checkpoints and digests it; save/load remain for state foreign to the kernel (an ODE
// world, a CVODE integrator). Observers (set_observer) have only inputs, see committed values,
// and run after the commit; they never drive the simulation.
#pragma once

#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "components/kernel/config.h"
#include "components/kernel/file_roles.h"
#include "components/kernel/port.h"
#include "components/kernel/rng.h"
#include "components/kernel/state.h"
#include "components/kernel/time.h"

namespace tactus {

// Something that happened, for the summary, the digest and `expect: event` assertions.
struct Event {
  Time t;
  std::string source;  // instance name
  std::string type;
  std::vector<Field> values;
};
// The canonical bytes of an event (digests and checkpoints).
void encode_event(ByteWriter& w, const Event& e);
Event decode_event(ByteReader& r);

// The step of a component that advances by exactly that much per activation (an integrator):
// it runs at 1/step, and elaboration rejects a schedule rate that differs.
struct FixedStep {
  Duration step;
  std::string param;  // the parameter that sets the step, for the message
};

// What a component sees of the run during a call.
class Context {
 public:
  Time now() const { return now_; }
  // This component's activation index k (its k-th activation is at rate.activation(k)).
  int64_t activation() const { return k_; }
  // The time of the previous activation, none at the first: activations lie on the rate's
  // lattice, so "when did I last run" is the kernel's to tell, not state to keep.
  std::optional<Time> previous() const {
    if (k_ == 0) return std::nullopt;
    return rate_->activation(k_ - 1);
  }
  void event(std::string type, std::vector<Field> values = {}) {
    events_->push_back({now_, *source_, std::move(type), std::move(values)});
  }

 private:
  friend class Executor;
  Time now_{};
  int64_t k_ = 0;
  const Rate* rate_ = nullptr;
  const std::string* source_ = nullptr;
  std::vector<Event>* events_ = nullptr;
};

class Component {
 public:
  explicit Component(Config& cfg);
  virtual ~Component();
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;

  const std::string& name() const { return name_; }
  const std::vector<InputBase*>& inputs() const { return inputs_; }
  const std::vector<OutputBase*>& outputs() const { return outputs_; }
  const InputBase* find_input(std::string_view name) const;
  const OutputBase* find_output(std::string_view name) const;
  const std::optional<Rate>& default_rate() const { return default_rate_; }
  const std::optional<FixedStep>& fixed_step() const { return fixed_step_; }
  bool is_observer() const { return observer_; }
  // True if output `y` depends on input `u` within one instant.
  bool feeds(const OutputBase& y, const InputBase& u) const;
  // True if any output depends on input `u` within one instant.
  bool feeds_any(const InputBase& u) const;
  const std::vector<std::unique_ptr<Rng>>& rngs() const { return rngs_; }
  // Declared state (State<T> members), in declaration order.
  const std::vector<StateBase*>& states() const { return states_; }

  virtual void initialize(Context&) {}
  virtual void evaluate(Context&) {}
  virtual void update(Context&) {}
  virtual void emit(Context&) {}
  virtual void finish() {}
  // State foreign to the kernel (an ODE world, a CVODE integrator): the kernel saves ports,
  // random streams and declared state itself, and restores them before it calls load().
  virtual void save(ByteWriter&) const {}
  virtual void load(ByteReader&) {}
  // A few lines for the person who ran the schedule: what happened, in words and numbers
  // (`tactus run` prints them after the run). Reads state only; nothing in the run depends on it.
  virtual std::vector<std::string> report() const { return {}; }
  // Files the instance reads while the run goes on (the journal a replay plays back), with
  // their roles, so that no output of the run is written onto them (file_roles.h).
  virtual std::vector<FileRole> files_read() const { return {}; }

 protected:
  Rng& make_rng(std::string_view stream);
  void set_default_rate(Rate r) { default_rate_ = r; }
  // Runs at exactly 1/step (the default rate); `param` names the parameter that sets the step.
  void set_fixed_step(Duration step, std::string param);
  void set_observer() { observer_ = true; }
  // Output `y` depends on exactly `from` within one instant.
  void set_feedthrough(const OutputBase& y, std::initializer_list<const InputBase*> from);
  // No output depends on any input within one instant (outputs come from state alone).
  void set_no_feedthrough();

 private:
  friend class OutputBase;
  friend class InputBase;
  friend class StateBase;
  void add_port(InputBase* p);
  void add_port(OutputBase* p);
  void add_state(StateBase* s);
  std::string name_;
  uint64_t seed_;
  std::vector<InputBase*> inputs_;
  std::vector<OutputBase*> outputs_;
  // feedthrough_[y]: the input indices output y depends on; no entry means "all inputs".
  std::vector<std::optional<std::vector<int>>> feedthrough_;
  std::optional<Rate> default_rate_;
  std::optional<FixedStep> fixed_step_;
  bool observer_ = false;
  std::vector<std::unique_ptr<Rng>> rngs_;
  std::vector<StateBase*> states_;
};

}  // namespace tactus
