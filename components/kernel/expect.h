// `expect:` assertions, checked against committed values while the run goes, and reported at
// its end. A schedule with expectations is a test: `tactus run` exits 1 if one fails.
//
//  value at t:   the value committed at the last instant at or before t, within ±tol
//  during [a,b]: every value committed at the port's activations in [a, b] within [min, max]
//  event:        the number of matching events (type, optional source and window) within
//                [min_count, max_count]
#pragma once

#include <string>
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

class ExpectChecker {
 public:
  explicit ExpectChecker(const System& sys);
  // Before the instant at `now` runs: samples `at` expectations whose time has passed.
  void before_instant(Time now);
  // After the commit of the instant at `now`; `due[i]` tells if instance i ran.
  void after_commit(Time now, const std::vector<char>& due);
  // At the end of the run (`end` = schedule duration): the results, in file order.
  std::vector<ExpectResult> finish(Time end, const std::vector<Event>& events);

  void save(ByteWriter& w) const;
  void load(ByteReader& r);

 private:
  // One expectation: what it checks, and what the run has shown of it so far (the fields
  // `visit` lists, which checkpoints save).
  struct Check {
    static constexpr std::string_view type_name = "tactus.ExpectProgress";
    const ExpectSpec* spec;
    const OutputBase* port = nullptr;
    int instance = -1;
    bool sampled = false;  // kValueAt: taken; kRange: at least one sample
    double value = 0;      // kValueAt: the sample; kRange: the first violating value
    bool violated = false;
    int64_t violated_at_ns = 0;
    double lo = INFINITY, hi = -INFINITY;  // kRange: extremes seen
    bool field_missing = false;
    template <class V>
    void visit(V& v) {
      v("sampled", sampled);
      v("value", value);
      v("violated", violated);
      v("violated_at_ns", violated_at_ns);
      v("lo", lo);
      v("hi", hi);
      v("field_missing", field_missing);
    }
  };
  double field(const Check& c, bool& missing) const;
  std::vector<Check> checks_;
};

}  // namespace tactus
