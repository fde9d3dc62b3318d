// Registers hand.kinematics.
#pragma once

#include "components/kernel/registry.h"

namespace tactus::hand {

void register_hand(Registry& reg);

}  // namespace tactus::hand
