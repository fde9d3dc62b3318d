#include "components/signal/sources.h"

#include <cmath>
#include <numbers>

namespace tactus::signal {

Sine::Sine(Config& cfg)
    : Component(cfg),
      amplitude_(cfg.number("amplitude", 1.0, "(unit)", "peak amplitude")),
      frequency_Hz_(cfg.number("frequency_Hz", 1.0, "Hz", "frequency of the sine")),
      phase_rad_(cfg.number("phase_rad", 0.0, "rad", "phase at t = 0")),
      bias_(cfg.number("bias", 0.0, "(unit)", "constant added to the sine")),
      scale_(this, {"scale", "1", "", "multiplies the amplitude"}, 1.0),
      y_(this, {"y", cfg.text("unit", "V", "unit of the output"), "", "the signal"}) {}

void Sine::evaluate(Context& ctx) {
  const double t_s = ctx.now().to_seconds();
  y_.set(bias_ + scale_.get() * amplitude_ *
                     std::sin(2.0 * std::numbers::pi * frequency_Hz_ * t_s + phase_rad_));
}

Noise::Noise(Config& cfg)
    : Component(cfg),
      mean_(cfg.number("mean", 0.0, "(unit)", "mean of the noise")),
      sigma_(cfg.number("sigma", 1.0, "(unit)", "standard deviation of the noise", at_least(0))),
      rng_(make_rng("noise")),
      y_(this, {"y", cfg.text("unit", "V", "unit of the output"), "", "one draw per activation"}) {}

void Noise::evaluate(Context&) {
  y_.set(rng_.normal(mean_, sigma_));
}

}  // namespace tactus::signal
