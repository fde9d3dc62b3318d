#include "components/kernel/component.h"

#include <algorithm>

namespace tactus {

void encode_event(ByteWriter& w, const Event& e) {
  w.i64(e.t.ns);
  w.str(e.source);
  w.str(e.type);
  w.u32(static_cast<uint32_t>(e.values.size()));
  for (const auto& f : e.values) {
    w.str(f.name);
    w.f64(f.value);
  }
}

Event decode_event(ByteReader& r) {
  Event e;
  e.t = Time{r.i64()};
  e.source = r.str();
  e.type = r.str();
  const uint32_t n = r.u32();
  for (uint32_t i = 0; i < n; ++i) {
    std::string name = r.str();
    e.values.push_back({std::move(name), r.f64()});
  }
  return e;
}

Component::Component(Config& cfg) : name_(cfg.instance()), seed_(cfg.seed()) {}

Component::~Component() = default;

void Component::set_fixed_step(Duration step, std::string param) {
  default_rate_ = Rate(1'000'000'000, step.ns);
  fixed_step_ = FixedStep{step, std::move(param)};
}

const InputBase* Component::find_input(std::string_view name) const {
  for (const auto* p : inputs_)
    if (p->name() == name) return p;
  return nullptr;
}

const OutputBase* Component::find_output(std::string_view name) const {
  for (const auto* p : outputs_)
    if (p->name() == name) return p;
  return nullptr;
}

bool Component::feeds(const OutputBase& y, const InputBase& u) const {
  const size_t yi = static_cast<size_t>(y.index());
  if (yi >= feedthrough_.size() || !feedthrough_[yi]) return true;
  const auto& deps = *feedthrough_[yi];
  return std::find(deps.begin(), deps.end(), u.index()) != deps.end();
}

bool Component::feeds_any(const InputBase& u) const {
  return std::any_of(outputs_.begin(), outputs_.end(),
                     [&](const OutputBase* y) { return feeds(*y, u); });
}

Rng& Component::make_rng(std::string_view stream) {
  rngs_.push_back(std::make_unique<Rng>(seed_, name_, stream));
  return *rngs_.back();
}

void Component::set_feedthrough(const OutputBase& y, std::initializer_list<const InputBase*> from) {
  feedthrough_.resize(outputs_.size());
  std::vector<int> deps;
  for (const auto* u : from) deps.push_back(u->index());
  feedthrough_[static_cast<size_t>(y.index())] = std::move(deps);
}

void Component::set_no_feedthrough() {
  feedthrough_.assign(outputs_.size(), std::vector<int>{});
}

void Component::add_port(InputBase* p) {
  for (const auto* q : inputs_)
    if (q->name() == p->name())
      throw SpecError("component '" + name_ + "' declares input '" + p->name() + "' twice");
  p->index_ = static_cast<int>(inputs_.size());
  inputs_.push_back(p);
}

void Component::add_port(OutputBase* p) {
  for (const auto* q : outputs_)
    if (q->name() == p->name())
      throw SpecError("component '" + name_ + "' declares output '" + p->name() + "' twice");
  p->index_ = static_cast<int>(outputs_.size());
  outputs_.push_back(p);
}

void Component::add_state(StateBase* s) {
  for (const auto* q : states_)
    if (q->name() == s->name())
      throw SpecError("component '" + name_ + "' declares state '" + s->name() + "' twice");
  states_.push_back(s);
}

StateBase::StateBase(Component* owner, std::string name, std::string doc, const TypeInfo& type,
                     void* next, void* committed)
    : name_(std::move(name)),
      doc_(std::move(doc)),
      type_(&type),
      next_(next),
      committed_(committed) {
  owner->add_state(this);
}

}  // namespace tactus
