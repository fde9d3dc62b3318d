#include "components/signal/sinks.h"

#include <algorithm>
#include <cstdio>

namespace tactus::signal {

Stats::Stats(Config& cfg)
    : Component(cfg),
      level_(cfg.number("level", 0.0, "(unit)", "level whose upward crossings are events")),
      u_(this, {"u", cfg.text("unit", "V", "unit of the input"), "", "the signal"}),
      mean_(this, {"mean", u_.spec().unit, "", "mean of all samples so far"}),
      min_(this, {"min", u_.spec().unit, "", "smallest sample so far"}, INFINITY),
      max_(this, {"max", u_.spec().unit, "", "largest sample so far"}, -INFINITY),
      count_(this, {"count", "", "", "number of samples so far"}) {}

void Stats::evaluate(Context&) {
  const double u = u_.get();
  const Tally& t = tally_.get();
  mean_.set((t.sum + u) / static_cast<double>(t.n + 1));
  min_.set(std::min(t.lo, u));
  max_.set(std::max(t.hi, u));
  count_.set(t.n + 1);
}

void Stats::update(Context& ctx) {
  const double u = u_.get();
  const Tally& t = tally_.get();
  if (t.n > 0 && t.prev < level_ && u >= level_) ctx.event("crossing", {{"value", u}});
  tally_.next() = {t.sum + u, std::min(t.lo, u), std::max(t.hi, u), u, t.n + 1};
}

Print::Print(Config& cfg)
    : Component(cfg),
      label_(cfg.text("label", "", "name to print (default: the instance name)")),
      u_(this, {"u", cfg.text("unit", "V", "unit of the input"), "", "value to print"}) {
  if (label_.empty()) label_ = name();
  set_observer();
}

void Print::evaluate(Context& ctx) {
  std::printf("%14s  %s = %s %s\n", format_time(ctx.now()).c_str(), label_.c_str(),
              format_number(u_.get()).c_str(), u_.spec().unit.c_str());
}

}  // namespace tactus::signal
