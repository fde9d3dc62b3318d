// Arithmetic blocks.
#pragma once

#include "components/kernel/component.h"

namespace tactus::signal {

// math.sum — y = ga * a + gb * b + gc * c.
//
//   in  a, b, c  f64  unit param  frame -  default 0 when unconnected
//   out y        f64  unit param  frame -  the weighted sum (feedthrough from all inputs)
// Parameters: gains [ga, gb, gc], unit.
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
//   in  u  f64  unit param "unit_in"   frame -
//   out y  f64  unit param "unit_out"  frame -  k * u (feedthrough)
// Parameters: k, unit_in, unit_out.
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
