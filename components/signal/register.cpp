#include "components/signal/register.h"

#include "components/signal/filters.h"
#include "components/signal/math.h"
#include "components/signal/sinks.h"
#include "components/signal/sources.h"

namespace tactus::signal {

void register_signal(Registry& reg) {
  reg.add<Sine>("signal.sine", "components/signal/sources.h", "sine wave from the integer clock");
  reg.add<Noise>("signal.noise", "components/signal/sources.h",
                 "Gaussian white noise from the instance's random stream");
  reg.add<Sum>("math.sum", "components/signal/math.h", "weighted sum of three inputs");
  reg.add<Gain>("math.gain", "components/signal/math.h",
                "multiplies by a constant, from one unit to another");
  reg.add<Lowpass>("filter.lowpass", "components/signal/filters.h", "first-order low-pass filter");
  reg.add<Integrator>("filter.integrator", "components/signal/filters.h",
                      "integral of the input (no feedthrough)");
  reg.add<Stats>("sink.stats", "components/signal/sinks.h",
                 "running mean, min, max and count, with crossing events");
  reg.add<Print>("observe.print", "components/signal/sinks.h",
                 "observer that prints a value at its rate");
}

}  // namespace tactus::signal
