// Sinks: statistics with events, and a printing observer.
#pragma once

#include <cmath>
#include <cstdint>

#include "components/kernel/component.h"

namespace tactus::signal {

// sink.stats — running statistics of its input, and an event at each upward crossing.
//
// Events: "crossing" {value} when u passes `level` upward (previous < level <= current).
// Ports:
//   in  u      f64  unit (unit)  frame -  the signal
//   out mean   f64  unit (unit)  frame -  mean of all samples so far (feedthrough)
//   out min    f64  unit (unit)  frame -  smallest sample so far
//   out max    f64  unit (unit)  frame -  largest sample so far
//   out count  i64  unit ""      frame -  number of samples
// Parameters:
//   level  default 0    unit "(unit)"  range -  level whose upward crossings are events
//   unit   default "V"  unit ""        range -  unit of the input
class Stats final : public Component {
 public:
  explicit Stats(Config& cfg);
  void evaluate(Context& ctx) override;
  void update(Context& ctx) override;

  struct Tally {
    static constexpr std::string_view type_name = "tactus.signal.StatsTally";
    double sum = 0, lo = INFINITY, hi = -INFINITY;  // of the samples so far
    double prev = 0;                                // the last sample
    int64_t n = 0;                                  // samples so far
    template <class V>
    void visit(V& v) {
      v("sum", sum);
      v("lo", lo);
      v("hi", hi);
      v("prev", prev);
      v("n", n);
    }
  };

 private:
  double level_;
  Input<double> u_;
  Output<double> mean_, min_, max_;
  Output<int64_t> count_;
  State<Tally> tally_{this, "tally", "sum, extremes and count of the samples, the last sample"};
};

// observe.print — an observer that prints its input's committed value at its rate:
// "  1.5 s  label = 0.25 V". It never changes the simulation.
//
// Ports:
//   in  u  f64  unit (unit)  frame -  the value to print
// Parameters:
//   label  default ""   unit ""  range -  name to print ("": the instance name)
//   unit   default "V"  unit ""  range -  unit of the input
class Print final : public Component {
 public:
  explicit Print(Config& cfg);
  void evaluate(Context& ctx) override;

 private:
  std::string label_;
  Input<double> u_;
};

}  // namespace tactus::signal
