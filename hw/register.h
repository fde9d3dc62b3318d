// Registers the real hardware adapters (glove.hw.cyberglove, haptic.hw.cybertouch,
// tracker.hw.fastrak) with their contracts.
#pragma once

#include "components/kernel/registry.h"

namespace tactus::hw {

void register_hw(Registry& reg);

}  // namespace tactus::hw
