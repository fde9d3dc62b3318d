// Placeholder: grasp.coupling (being written).
#pragma once

#include "kernel/component.h"

namespace tactus::grasp {

class Coupling final : public Component {
 public:
  explicit Coupling(Config& cfg) : Component(cfg) {}
};

}  // namespace tactus::grasp
