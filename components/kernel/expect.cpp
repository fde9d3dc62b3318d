#include "components/kernel/expect.h"

#include <cmath>

namespace tactus {

ExpectChecker::ExpectChecker(const System& sys) {
  for (const auto& e : sys.schedule.expects) {
    Check c{&e};
    if (e.kind != ExpectSpec::kEvent) {
      const int i = sys.find(e.port.instance);
      c.instance = i;
      c.port = sys.instances[static_cast<size_t>(i)].component->find_output(e.port.port);
    }
    checks_.push_back(c);
  }
}

double ExpectChecker::field(const Check& c, bool& missing) const {
  std::vector<Field> fields;
  c.port->type().flatten(c.port->committed(), fields);
  for (const auto& f : fields)
    if (f.name == c.spec->field) return f.value;
  missing = true;
  return 0;
}

void ExpectChecker::before_instant(Time now) {
  for (auto& c : checks_)
    if (c.spec->kind == ExpectSpec::kValueAt && !c.sampled && c.spec->at < now) {
      c.value = field(c, c.field_missing);
      c.sampled = true;
    }
}

void ExpectChecker::after_commit(Time now, const std::vector<char>& due) {
  for (auto& c : checks_) {
    if (c.spec->kind != ExpectSpec::kRange || !due[static_cast<size_t>(c.instance)]) continue;
    if (now < c.spec->from || now > c.spec->to) continue;
    const double v = field(c, c.field_missing);
    c.sampled = true;
    c.lo = std::min(c.lo, v);
    c.hi = std::max(c.hi, v);
    if (!c.violated && !(v >= c.spec->min && v <= c.spec->max)) {
      c.violated = true;
      c.violated_at_ns = now.ns;
      c.value = v;
    }
  }
}

std::vector<ExpectResult> ExpectChecker::finish(Time end, const std::vector<Event>& events) {
  before_instant(end);
  std::vector<ExpectResult> out;
  for (const auto& c : checks_) {
    const ExpectSpec& e = *c.spec;
    ExpectResult r{e.name, "", false, "", e.loc};
    const std::string what = e.port.str() + (e.field.empty() ? "" : ":" + e.field);
    switch (e.kind) {
      case ExpectSpec::kValueAt: {
        r.kind = "value";
        r.passed = c.sampled && !c.field_missing && std::fabs(c.value - e.value) <= e.tol;
        r.detail = what + " at " + format_time(e.at) + " = " + format_number(c.value) +
                   ", expected " + format_number(e.value) + " ± " + format_number(e.tol);
        break;
      }
      case ExpectSpec::kRange: {
        r.kind = "range";
        r.passed = c.sampled && !c.violated && !c.field_missing;
        const std::string bounds = "[" + format_number(e.min) + ", " + format_number(e.max) + "]";
        if (!c.sampled)
          r.detail = what + " had no activation in [" + format_time(e.from) + ", " +
                     format_time(e.to) + "]";
        else if (c.violated)
          r.detail = what + " = " + format_number(c.value) + " at " +
                     format_time(Time{c.violated_at_ns}) + ", outside " + bounds;
        else
          r.detail = what + " stayed in [" + format_number(c.lo) + ", " + format_number(c.hi) +
                     "] during [" + format_time(e.from) + ", " + format_time(e.to) + "], within " +
                     bounds;
        break;
      }
      case ExpectSpec::kEvent: {
        r.kind = "event";
        int64_t n = 0;
        for (const auto& ev : events) {
          if (ev.type != e.event || (!e.source.empty() && ev.source != e.source)) continue;
          if (e.windowed && (ev.t < e.from || ev.t > e.to)) continue;
          ++n;
        }
        r.passed = n >= e.min_count && n <= e.max_count;
        std::string want;
        if (e.min_count == e.max_count)
          want = std::to_string(e.min_count);
        else if (e.max_count == INT64_MAX)
          want = "at least " + std::to_string(e.min_count);
        else
          want = std::to_string(e.min_count) + " to " + std::to_string(e.max_count);
        r.detail = "event '" + e.event + "'" + (e.source.empty() ? "" : " from " + e.source) +
                   " happened " + std::to_string(n) + " time(s), expected " + want;
        break;
      }
    }
    if (c.field_missing) r.detail += " (field '" + e.field + "' absent from the value)";
    out.push_back(std::move(r));
  }
  return out;
}

void ExpectChecker::save(ByteWriter& w) const {
  encode(w, checks_);
}

void ExpectChecker::load(ByteReader& r) {
  if (r.u32() != checks_.size()) throw DecodeError("checkpoint holds other expectations");
  for (auto& c : checks_) decode(r, c);  // the progress fields; what is checked stays
}

}  // namespace tactus
