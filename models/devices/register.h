// Registration of the simulated devices and the scripted virtual user.
#pragma once

#include "components/kernel/registry.h"

namespace tactus::devices {

// user.scripted, glove.sim ("glove"), tracker.sim ("tracker"), haptic.sim ("haptic"). The
// value types of devices/types.h are registered by register_devices().
void register_models(Registry& reg);

}  // namespace tactus::devices
