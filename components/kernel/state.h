// Declared state: a component's discrete state, owned and committed by the kernel.
//
// A component declares its state once, as a member, the way it declares its ports:
//
//   struct LowpassState {
//     static constexpr std::string_view type_name = "tactus.signal.LowpassState";
//     double y = 0;          // the last output
//     int64_t t_prev_ns = 0; // the time of the last activation
//     template <class V> void visit(V& v) { v("y", y); v("t_prev_ns", t_prev_ns); }
//   };
//   State<LowpassState> state_{this, "filter", "the last output and its time"};
//
// Like an output, a State holds two values. `get()` is the committed state: what this
// activation started from. `next()` is the state after this activation; evaluate() or update()
// write it, and it starts every activation as a copy of get(). After every due instance's
// update(), the kernel commits each declared state (next becomes committed). The same `visit`
// that describes a port value gives the state's checkpoint encoding, its schema (which
// `tactus list` prints) and its bytes in the run's state digest (executor.h), so no
// component keeps a hand-written save/load or a field order in step by hand. Only state that
// is genuinely foreign to the kernel — an ODE world, a CVODE integrator — is saved by the
// component's own save()/load().
#pragma once

#include <string>

#include "components/kernel/value.h"

namespace tactus {

class Component;

class StateBase {
 public:
  StateBase(const StateBase&) = delete;
  StateBase& operator=(const StateBase&) = delete;
  const std::string& name() const { return name_; }
  const std::string& doc() const { return doc_; }
  const TypeInfo& type() const { return *type_; }
  const void* committed() const { return committed_; }
  void commit() { type_->copy(committed_, next_); }
  // Writes the committed state; reads it back into both values (checkpoints).
  void encode(ByteWriter& w) const { type_->encode(committed_, w); }
  void decode(ByteReader& r) {
    type_->decode(r, next_);
    commit();
  }

 protected:
  StateBase(Component* owner, std::string name, std::string doc, const TypeInfo& type, void* next,
            void* committed);
  ~StateBase() = default;

 private:
  std::string name_, doc_;
  const TypeInfo* type_;
  void* next_;
  void* committed_;
};

template <class T>
class State final : public StateBase {
 public:
  State(Component* owner, std::string name, std::string doc, T initial = T{})
      : StateBase(owner, std::move(name), std::move(doc), type_of<T>(), &next_, &committed_),
        next_(initial),
        committed_(std::move(initial)) {}
  // The committed state: what this activation started from.
  const T& get() const { return committed_; }
  // The state after this activation (a copy of get() until written).
  T& next() { return next_; }
  // Sets both values: the state before the first activation (initialize()).
  void reset(T x) {
    next_ = x;
    committed_ = std::move(x);
  }

 private:
  T next_;
  T committed_;
};

}  // namespace tactus
