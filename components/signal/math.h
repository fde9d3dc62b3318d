// Arithmetic blocks.
#pragma once

#include "components/kernel/component.h"

namespace tactus::signal {

// math.sum — y = ga * a + gb * b + gc * c.
//
// Ports:
//   in  a  f64  unit (unit)  frame -  first term; default 0 when unconnected
//   in  b  f64  unit (unit)  frame -  second term; default 0
//   in  c  f64  unit (unit)  frame -  third term; default 0
//   out y  f64  unit (unit)  frame -  the weighted sum (feedthrough from all inputs)
// Parameters:
//   gains  default [1, 1, 1]  unit "1"  range 3 numbers  weights [ga, gb, gc] of a, b and c
//   unit   default "V"        unit ""   range -          unit of every input and of the output
class Sum final : public Component {
 public:
  explicit Sum(Config& cfg);
  void evaluate(Context& ctx) override;

 private:
  std::vector<double> gains_;
  std::string unit_;
  Input<double> a_, b_, c_;
  Output<double> y_;
};

// math.gain — y = k * u, from one unit to another.
//
// Ports:
//   in  u  f64  unit (unit_in)   frame -  the input
//   out y  f64  unit (unit_out)  frame -  k * u (feedthrough)
// Parameters:
//   k         default 1    unit "(unit_out)/(unit_in)"  range -  the gain
//   unit_in   default "V"  unit ""                      range -  unit of the input
//   unit_out  default "V"  unit ""                      range -  unit of the output
class Gain final : public Component {
 public:
  explicit Gain(Config& cfg);
  void evaluate(Context& ctx) override;

 private:
  double k_;
  Input<double> u_;
  Output<double> y_;
};

}  // namespace tactus::signal
