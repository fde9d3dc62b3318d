#include "components/signal/math.h"

namespace tactus::signal {

Sum::Sum(Config& cfg)
    : Component(cfg),
      gains_(cfg.numbers("gains", {1.0, 1.0, 1.0}, "1", "weights of a, b and c")),
      unit_(cfg.text("unit", "V", "unit of every input and of the output")),
      a_(this, {"a", unit_, "", "first term"}, 0.0),
      b_(this, {"b", unit_, "", "second term"}, 0.0),
      c_(this, {"c", unit_, "", "third term"}, 0.0),
      y_(this, {"y", unit_, "", "ga*a + gb*b + gc*c"}) {
  if (gains_.size() != 3) cfg.fail("gains", "expected three numbers [ga, gb, gc]");
}

void Sum::evaluate(Context&) {
  y_.set(gains_[0] * a_.get() + gains_[1] * b_.get() + gains_[2] * c_.get());
}

Gain::Gain(Config& cfg)
    : Component(cfg),
      k_(cfg.number("k", 1.0, "(unit_out)/(unit_in)", "the gain")),
      u_(this, {"u", cfg.text("unit_in", "V", "unit of the input"), "", "input"}),
      y_(this, {"y", cfg.text("unit_out", "V", "unit of the output"), "", "k * u"}) {}

void Gain::evaluate(Context&) {
  y_.set(k_ * u_.get());
}

}  // namespace tactus::signal
