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
  if (!started_) {
    y_.set(u_.get());
    return;
  }
  const double dt_s = (ctx.now() - t_prev_).to_seconds();
  const double alpha = 1.0 - std::exp(-2.0 * std::numbers::pi * cutoff_Hz_ * dt_s);
  y_.set(y_prev_ + alpha * (u_.get() - y_prev_));
}

void Lowpass::update(Context& ctx) {
  y_prev_ = y_.get();
  t_prev_ = ctx.now();
  started_ = true;
}

void Lowpass::save(ByteWriter& w) const {
  w.u8(started_);
  w.f64(y_prev_);
  w.i64(t_prev_.ns);
}

void Lowpass::load(ByteReader& r) {
  started_ = r.u8();
  y_prev_ = r.f64();
  t_prev_ = Time{r.i64()};
}

Integrator::Integrator(Config& cfg)
    : Component(cfg),
      u_(this, {"u", cfg.text("unit_in", "V", "unit of the input"), "", "integrand"}),
      y_(this, {"y", cfg.text("unit_out", "V s", "unit of the output"), "", "integral"}),
      y_state_(cfg.number("initial", 0.0, "(unit_out)", "value of the integral at t = 0")) {
  set_no_feedthrough();
}

void Integrator::evaluate(Context& ctx) {
  y_.set(y_state_ + u_prev_ * (ctx.now() - t_prev_).to_seconds());
}

void Integrator::update(Context& ctx) {
  y_state_ = y_.get();
  u_prev_ = u_.get();
  t_prev_ = ctx.now();
}

void Integrator::save(ByteWriter& w) const {
  w.f64(y_state_);
  w.f64(u_prev_);
  w.i64(t_prev_.ns);
}

void Integrator::load(ByteReader& r) {
  y_state_ = r.f64();
  u_prev_ = r.f64();
  t_prev_ = Time{r.i64()};
}

}  // namespace tactus::signal
