#pragma once

#include "components/kernel/registry.h"

namespace tactus::haptics {

// Registers haptics.penetration (its port types come from physics and devices).
void register_haptics(Registry& reg);

}  // namespace tactus::haptics
