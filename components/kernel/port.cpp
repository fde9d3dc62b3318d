#include "components/kernel/port.h"

#include <new>

#include "components/kernel/component.h"

namespace tactus {

ErasedValue::ErasedValue(const TypeInfo& t)
    : type_(&t), p_(::operator new(t.size, std::align_val_t(t.align))) {
  t.construct(p_);
}

ErasedValue::~ErasedValue() {
  type_->destroy(p_);
  ::operator delete(p_, std::align_val_t(type_->align));
}

OutputBase::OutputBase(Component* owner, PortSpec spec, const TypeInfo& type, void* next,
                       void* committed)
    : PortBase(owner, std::move(spec), type), next_(next), committed_(committed) {
  owner->add_port(this);
}

InputBase::InputBase(Component* owner, PortSpec spec, const TypeInfo& type, void* default_value,
                     bool has_default)
    : PortBase(owner, std::move(spec), type), default_(default_value), has_default_(has_default) {
  owner->add_port(this);
}

ErasedOutput::ErasedOutput(Component* owner, PortSpec spec, const TypeInfo& type)
    : ErasedOutput(owner, std::move(spec), type, std::make_unique<ErasedValue>(type),
                   std::make_unique<ErasedValue>(type)) {}

ErasedOutput::ErasedOutput(Component* owner, PortSpec spec, const TypeInfo& type,
                           std::unique_ptr<ErasedValue> n, std::unique_ptr<ErasedValue> c)
    : OutputBase(owner, std::move(spec), type, n->get(), c->get()),
      storage_next_(std::move(n)),
      storage_committed_(std::move(c)) {}

ErasedInput::ErasedInput(Component* owner, PortSpec spec, const TypeInfo& type)
    : ErasedInput(owner, std::move(spec), type, std::make_unique<ErasedValue>(type)) {}

ErasedInput::ErasedInput(Component* owner, PortSpec spec, const TypeInfo& type,
                         std::unique_ptr<ErasedValue> def)
    : InputBase(owner, std::move(spec), type, def->get(), true), storage_(std::move(def)) {}

}  // namespace tactus
