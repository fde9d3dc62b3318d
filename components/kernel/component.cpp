#include "components/kernel/component.h"

#include <algorithm>

namespace tactus {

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

}  // namespace tactus
