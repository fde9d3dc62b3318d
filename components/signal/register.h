#pragma once

#include "components/kernel/registry.h"

namespace tactus::signal {

// Registers signal.sine, signal.noise, math.sum, math.gain, filter.lowpass,
// filter.integrator, sink.stats and observe.print.
void register_signal(Registry& reg);

}  // namespace tactus::signal
