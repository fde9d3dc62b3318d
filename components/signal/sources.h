// Signal sources for demonstrations and kernel tests.
#pragma once

#include "components/kernel/component.h"

namespace tactus::signal {

// signal.sine — y = bias + scale * amplitude * sin(2π f t + phase), t from the integer clock.
//
//   in  scale  f64  unit "1"    frame -  default 1; a timeline can change it
//   out y      f64  unit param  frame -  the signal, at the instance's rate
// Parameters: amplitude, frequency_Hz, phase_rad, bias, unit.
class Sine final : public Component {
 public:
  explicit Sine(Config& cfg);
  void evaluate(Context& ctx) override;

 private:
  double amplitude_, frequency_Hz_, phase_rad_, bias_;
  Input<double> scale_;
  Output<double> y_;
};

// signal.noise — Gaussian white noise from the instance's own random stream "noise".
//
//   out y  f64  unit param  frame -  mean + sigma * N(0, 1), a fresh draw per activation
// Parameters: mean, sigma, unit.
class Noise final : public Component {
 public:
  explicit Noise(Config& cfg);
  void evaluate(Context& ctx) override;

 private:
  double mean_, sigma_;
  Rng& rng_;
  Output<double> y_;
};

}  // namespace tactus::signal
