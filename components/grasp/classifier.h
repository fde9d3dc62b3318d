// Placeholder: grasp.classifier (being written).
#pragma once

#include "kernel/component.h"

namespace tactus::grasp {

class Classifier final : public Component {
 public:
  explicit Classifier(Config& cfg) : Component(cfg) {}
};

}  // namespace tactus::grasp
