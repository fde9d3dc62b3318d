// Filters with state: the demonstration of feedthrough and of declared state.
#pragma once

#include "components/kernel/component.h"

namespace tactus::signal {

// filter.lowpass — first-order low-pass, exact when the input is constant over the interval
// (t_{k-1}, t_k] that ends at the activation reading it:
//   y_k = y_{k-1} + (1 - exp(-2π fc Δt)) (u_k - y_{k-1}),  Δt = t_k - t_{k-1},  y_0 = u_0.
//
// State `y_prev`: y_{k-1} (the time of the last activation is the kernel's, Context::previous).
// Ports:
//   in  u  f64  unit (unit)  frame -  the signal to smooth
//   out y  f64  unit (unit)  frame -  the smoothed signal (feedthrough from u)
// Parameters:
//   cutoff_Hz  default 5    unit "Hz"  range (0, inf)  cut-off frequency (-3 dB)
//   unit       default "V"  unit ""    range -         unit of input and output
class Lowpass final : public Component {
 public:
  explicit Lowpass(Config& cfg);
  void evaluate(Context& ctx) override;
  void update(Context& ctx) override;

 private:
  double cutoff_Hz_;
  Input<double> u_;
  Output<double> y_;
  State<double> y_prev_{this, "y_prev", "the output of the last activation"};
};

// filter.integrator — y = ∫ u dt by the rectangle rule on the activation lattice:
//   y_k = y_{k-1} + u_{k-1} Δt. The output depends on state only (no feedthrough), so it may
//   close a loop on a direct connection.
//
// State `memory`: y and u at the last activation.
// Ports:
//   in  u  f64  unit (unit_in)   frame -  the integrand
//   out y  f64  unit (unit_out)  frame -  the integral up to the previous activation
// Parameters:
//   initial   default 0      unit "(unit_out)"  range -  value of the integral at t = 0
//   unit_in   default "V"    unit ""            range -  unit of the input
//   unit_out  default "V s"  unit ""            range -  unit of the output
class Integrator final : public Component {
 public:
  explicit Integrator(Config& cfg);
  void evaluate(Context& ctx) override;
  void update(Context& ctx) override;

  struct Memory {
    static constexpr std::string_view type_name = "tactus.signal.IntegratorMemory";
    double y = 0;  // the integral up to the last activation
    double u = 0;  // the input at the last activation
    template <class V>
    void visit(V& v) {
      v("y", y);
      v("u", u);
    }
  };

 private:
  Input<double> u_;
  Output<double> y_;
  State<Memory> memory_;
};

}  // namespace tactus::signal
