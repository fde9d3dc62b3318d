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
  const std::optional<Time> t_prev = ctx.previous();
  if (!t_prev) {
    y_.set(u_.get());
    return;
  }
  const double dt_s = (ctx.now() - *t_prev).to_seconds();
  const double alpha = 1.0 - std::exp(-2.0 * std::numbers::pi * cutoff_Hz_ * dt_s);
  const double y = y_prev_.get();
  y_.set(y + alpha * (u_.get() - y));
}

void Lowpass::update(Context&) {
  y_prev_.next() = y_.get();
}

Integrator::Integrator(Config& cfg)
    : Component(cfg),
      u_(this, {"u", cfg.text("unit_in", "V", "unit of the input"), "", "integrand"}),
      y_(this, {"y", cfg.text("unit_out", "V s", "unit of the output"), "", "integral"}),
      memory_(this, "memory", "the integral and the input at the last activation",
              {cfg.number("initial", 0.0, "(unit_out)", "value of the integral at t = 0")}) {
  set_no_feedthrough();
}

void Integrator::evaluate(Context& ctx) {
  const Memory& m = memory_.get();
  y_.set(m.y + m.u * (ctx.now() - ctx.previous().value_or(ctx.now())).to_seconds());
}

void Integrator::update(Context&) {
  memory_.next() = {y_.get(), u_.get()};
}

}  // namespace tactus::signal
