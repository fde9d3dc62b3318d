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
  mean_.set((sum_ + u) / static_cast<double>(n_ + 1));
  min_.set(std::min(lo_, u));
  max_.set(std::max(hi_, u));
  count_.set(n_ + 1);
}

void Stats::update(Context& ctx) {
  const double u = u_.get();
  if (n_ > 0 && prev_ < level_ && u >= level_) ctx.event("crossing", {{"value", u}});
  sum_ += u;
  lo_ = std::min(lo_, u);
  hi_ = std::max(hi_, u);
  prev_ = u;
  ++n_;
}

void Stats::save(ByteWriter& w) const {
  w.f64(sum_);
  w.f64(lo_);
  w.f64(hi_);
  w.f64(prev_);
  w.i64(n_);
}

void Stats::load(ByteReader& r) {
  sum_ = r.f64();
  lo_ = r.f64();
  hi_ = r.f64();
  prev_ = r.f64();
  n_ = r.i64();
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
