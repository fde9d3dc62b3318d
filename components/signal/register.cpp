#include "components/signal/register.h"

#include "components/signal/filters.h"
#include "components/signal/math.h"
#include "components/signal/sinks.h"
#include "components/signal/sources.h"

namespace tactus::signal {

void register_components(Registry& reg) {
  reg.add<Sine>("signal.sine", "sine wave from the integer clock");
  reg.add<Noise>("signal.noise", "Gaussian white noise from the instance's random stream");
  reg.add<Sum>("math.sum", "weighted sum of three inputs");
  reg.add<Gain>("math.gain", "multiplies by a constant, from one unit to another");
  reg.add<Lowpass>("filter.lowpass", "first-order low-pass filter");
  reg.add<Integrator>("filter.integrator", "integral of the input (no feedthrough)");
  reg.add<Stats>("sink.stats", "running mean, min, max and count, with crossing events");
  reg.add<Print>("observe.print", "observer that prints a value at its rate");
}

}  // namespace tactus::signal
