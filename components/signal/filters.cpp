#include "components/signal/filters.h"

#include <cmath>
#include <numbers>

namespace tactus::signal {

Lowpass::Lowpass(Config& cfg)
    : Component(cfg),
      cutoff_Hz_(cfg.number("cutoff_Hz", 5.0, "Hz", "cut-off frequency (-3 dB)", above(0))),
      u_(this, {"u", cfg.text("unit", "V", "unit of input and output"), "", "signal to smooth"}),
      y_(this, {"y", u_.spec().unit, "", "smoothed signal"}) {}

void Lowpass::evaluate(Context& ctx) {
  const Memory& m = memory_.get();
  if (!m.started) {
    y_.set(u_.get());
    return;
  }
  const double dt_s = (ctx.now() - Time{m.t_ns}).to_seconds();
  const double alpha = 1.0 - std::exp(-2.0 * std::numbers::pi * cutoff_Hz_ * dt_s);
  y_.set(m.y + alpha * (u_.get() - m.y));
}

void Lowpass::update(Context& ctx) { memory_.next() = {true, y_.get(), ctx.now().ns}; }

Integrator::Integrator(Config& cfg)
    : Component(cfg),
      u_(this, {"u", cfg.text("unit_in", "V", "unit of the input"), "", "integrand"}),
      y_(this, {"y", cfg.text("unit_out", "V s", "unit of the output"), "", "integral"}),
      memory_(this, "memory", "the integral, the input and the time of the last activation",
              {cfg.number("initial", 0.0, "(unit_out)", "value of the integral at t = 0")}) {
  set_no_feedthrough();
}

void Integrator::evaluate(Context& ctx) {
  const Memory& m = memory_.get();
  y_.set(m.y + m.u * (ctx.now() - Time{m.t_ns}).to_seconds());
}

void Integrator::update(Context& ctx) { memory_.next() = {y_.get(), u_.get(), ctx.now().ns}; }

}  // namespace tactus::signal
