// Typed input and output ports.
//
// An Output holds two buffers: `next`, written by its component's evaluate() during an
// instant, and `committed`, the value everybody else sees after the instant's commit. An Input
// is bound at elaboration to one of three places: the source's `next` buffer (a `direct`
// connection: the value produced earlier in this instant, or the held value if the source did
// not run), the source's `committed` buffer (a `delayed` connection, and every input of an
// observer), or its own default value. A read is one pointer dereference.
#pragma once

#include <memory>
#include <string>

#include "components/kernel/value.h"

namespace tactus {

class Component;

// What a port is, for people and for elaboration checks.
struct PortSpec {
  std::string name;   // unique within the component, e.g. "force_N"
  std::string unit;   // SI symbol, "1" for dimensionless, "" for none (flags, counts, text)
  std::string frame;  // frame the value is expressed in, e.g. "W"; "" when not geometric
  std::string doc;    // one line
};

class PortBase {
 public:
  PortBase(const PortBase&) = delete;
  PortBase& operator=(const PortBase&) = delete;
  const PortSpec& spec() const { return spec_; }
  const std::string& name() const { return spec_.name; }
  const TypeInfo& type() const { return *type_; }
  Component& owner() const { return *owner_; }
  int index() const { return index_; }  // position among the owner's inputs or outputs

 protected:
  PortBase(Component* owner, PortSpec spec, const TypeInfo& type)
      : owner_(owner), spec_(std::move(spec)), type_(&type) {}
  ~PortBase() = default;
  Component* owner_;
  PortSpec spec_;
  const TypeInfo* type_;
  int index_ = -1;
  friend class Component;
};

// Storage for one value of a type known only at run time (journal replay).
class ErasedValue {
 public:
  explicit ErasedValue(const TypeInfo& t);
  ~ErasedValue();
  ErasedValue(const ErasedValue&) = delete;
  ErasedValue& operator=(const ErasedValue&) = delete;
  void* get() { return p_; }

 private:
  const TypeInfo* type_;
  void* p_;
};

class OutputBase : public PortBase {
 public:
  const void* next() const { return next_; }
  void* next_mut() { return next_; }
  const void* committed() const { return committed_; }
  void commit() { type_->copy(committed_, next_); }

 protected:
  OutputBase(Component* owner, PortSpec spec, const TypeInfo& type, void* next, void* committed);
  void* next_;
  void* committed_;
};

class InputBase : public PortBase {
 public:
  bool has_default() const { return has_default_; }
  // The value an unconnected input reads; schedules and timelines write it.
  void* default_value() { return default_; }
  const void* source() const { return src_; }
  // Elaboration binds the input to a buffer of exactly its type.
  void bind(const void* src) { src_ = src; }
  void bind_default() { src_ = default_; }

 protected:
  InputBase(Component* owner, PortSpec spec, const TypeInfo& type, void* default_value,
            bool has_default);
  const void* src_ = nullptr;
  void* default_;
  bool has_default_;
};

template <class T>
class Output final : public OutputBase {
 public:
  Output(Component* owner, PortSpec spec, T initial = T{})
      : OutputBase(owner, std::move(spec), type_of<T>(), &next_value_, &committed_value_),
        next_value_(initial),
        committed_value_(std::move(initial)) {}
  // The value being produced in this instant; evaluate() writes it.
  T& value() { return next_value_; }
  void set(const T& v) { next_value_ = v; }
  const T& get() const { return next_value_; }

 private:
  T next_value_;
  T committed_value_;
};

template <class T>
class Input final : public InputBase {
 public:
  // An input that must be connected (or given a default in the schedule).
  Input(Component* owner, PortSpec spec)
      : InputBase(owner, std::move(spec), type_of<T>(), &default_value_, false) {}
  // An input that reads `def` when unconnected.
  Input(Component* owner, PortSpec spec, T def)
      : InputBase(owner, std::move(spec), type_of<T>(), &default_value_, true),
        default_value_(std::move(def)) {}
  const T& get() const { return *static_cast<const T*>(src_); }

 private:
  T default_value_{};
};

// An output whose type is chosen at run time (the replay of a journal).
class ErasedOutput final : public OutputBase {
 public:
  ErasedOutput(Component* owner, PortSpec spec, const TypeInfo& type);

 private:
  std::unique_ptr<ErasedValue> storage_next_, storage_committed_;
  ErasedOutput(Component* owner, PortSpec spec, const TypeInfo& type,
               std::unique_ptr<ErasedValue> n, std::unique_ptr<ErasedValue> c);
};

// An input whose type is chosen at run time, reading the type's zero value when unconnected
// (the contract-generic replay and null devices, which accept the contract's inputs).
class ErasedInput final : public InputBase {
 public:
  ErasedInput(Component* owner, PortSpec spec, const TypeInfo& type);

 private:
  std::unique_ptr<ErasedValue> storage_;
  ErasedInput(Component* owner, PortSpec spec, const TypeInfo& type,
              std::unique_ptr<ErasedValue> def);
};

}  // namespace tactus
