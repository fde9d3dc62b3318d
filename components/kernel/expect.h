// `expect:` assertions, checked against committed values while the run goes, and reported at
// its end. A schedule with expectations is a test: `tactus run` exits 1 if one fails.
//
//  value at t:   the value committed at the last instant at or before t, within ±tol
//  during [a,b]: every value committed at the port's activations in [a, b] within [min, max];
//                with `stat` (min, max, mean, final), that statistic of those values
//  event:        the number of matching events (type, optional source and window) within
//                [min_count, max_count]
//
// `measure:` entries are sampled the same way as a `during` expectation (the whole run if
// they have no window) and summarised (min, max, mean or the last sample); they never fail.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "components/kernel/component.h"
#include "components/kernel/elaborate.h"

namespace tactus {

struct ExpectResult {
  std::string name, kind;
  bool passed = false;
  std::string detail;  // what was seen, and what was expected
  SourceLoc loc;
};

struct MeasureResult {
  std::string name, stat;
  double value = NAN;  // NaN when samples == 0
  int64_t samples = 0;
  SourceLoc loc;
};

// The events of `type` (and `source`, unless empty) in [from, to] (or at any time unless
// `windowed`): what an event expectation and a sweep's event metric count.
int64_t count_events(const std::vector<Event>& events, std::string_view type,
                     std::string_view source, bool windowed, Time from, Time to);

class ExpectChecker {
 public:
  explicit ExpectChecker(const System& sys);
  // Before the instant at `now` runs: samples `at` expectations whose time has passed.
  void before_instant(Time now);
  // After the commit of the instant at `now`; `due[i]` tells if instance i ran.
  void after_commit(Time now, const std::vector<char>& due);
  // At the end of the run (`end` = schedule duration): the results, in file order.
  std::vector<ExpectResult> finish(Time end, const std::vector<Event>& events);
  // The measures, in file order, from the samples taken so far.
  std::vector<MeasureResult> measures() const;

  void save(ByteWriter& w) const;
  void load(ByteReader& r);

 private:
  // A port field, read at a time, or sampled at its instance's activations in [from, to] (a
  // `during` expectation bounds the samples, a measure summarises them). The fields `visit`
  // lists are what the run has shown of it so far, which checkpoints save.
  struct Probe {
    static constexpr std::string_view type_name = "tactus.ProbeProgress";
    const OutputBase* port = nullptr;
    int instance = -1;
    const std::string* field = nullptr;
    Time from{}, to{};
    int64_t samples = 0;
    double lo = INFINITY, hi = -INFINITY, sum = 0, last = NAN;
    bool field_missing = false;  // the field was absent from a value read (not a sample)
    // The statistic of the samples so far; NaN without samples.
    double stat(MeasureSpec::Stat s) const;
    template <class V>
    void visit(V& v) {
      v("samples", samples);
      v("lo", lo);
      v("hi", hi);
      v("sum", sum);
      v("last", last);
      v("field_missing", field_missing);
    }
  };
  // One expectation: what it checks, and what the run has shown of it so far.
  struct Check {
    static constexpr std::string_view type_name = "tactus.ExpectProgress";
    const ExpectSpec* spec;
    Probe probe{};          // not used by kEvent
    bool sampled = false;   // kValueAt: taken
    double value = 0;       // kValueAt: the sample; kRange: the first violating value
    bool violated = false;  // kRange
    int64_t violated_at_ns = 0;
    template <class V>
    void visit(V& v) {
      v("probe", probe);
      v("sampled", sampled);
      v("value", value);
      v("violated", violated);
      v("violated_at_ns", violated_at_ns);
    }
  };
  struct Measure {
    static constexpr std::string_view type_name = "tactus.MeasureProgress";
    const MeasureSpec* spec;
    Probe probe;
    template <class V>
    void visit(V& v) {
      v("probe", probe);
    }
  };
  Probe probe(const System& sys, const PortRef& port, const std::string& field, Time from,
              Time to) const;
  // The field's value now; nullopt if the value has no such field.
  std::optional<double> read(const Probe& p) const;
  // Takes a sample into `p` if its instance ran at `now` within its window and the field is
  // present; tells whether it did.
  bool sample(Probe& p, Time now, const std::vector<char>& due) const;
  std::vector<Check> checks_;
  std::vector<Measure> measures_;
};

}  // namespace tactus
