#pragma once

#include "kernel/registry.h"

namespace tactus::grasp {

// Registers grasp.classifier, grasp.coupling and the grasp value types.
void register_grasp(Registry& reg);

}  // namespace tactus::grasp
