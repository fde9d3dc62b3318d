// Signal sources for demonstrations and kernel tests.
#pragma once

#include "components/kernel/component.h"

namespace tactus::signal {

// signal.sine — y = bias + scale * amplitude * sin(2π f t + phase), t from the integer clock.
//
// Ports:
//   in  scale  f64  unit "1"     frame -  multiplies the amplitude; default 1, a timeline can
//                                         change it
//   out y      f64  unit (unit)  frame -  the signal, at the instance's rate
// Parameters:
//   amplitude     default 1    unit "(unit)"  range -  peak amplitude
//   frequency_Hz  default 1    unit "Hz"      range -  frequency of the sine
//   phase_rad     default 0    unit "rad"     range -  phase at t = 0
//   bias          default 0    unit "(unit)"  range -  constant added to the sine
//   unit          default "V"  unit ""        range -  unit of the output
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
// Ports:
//   out y  f64  unit (unit)  frame -  mean + sigma * N(0, 1), a fresh draw per activation
// Parameters:
//   mean   default 0    unit "(unit)"  range -         mean of the noise
//   sigma  default 1    unit "(unit)"  range [0, inf)  standard deviation of the noise
//   unit   default "V"  unit ""        range -         unit of the output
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
