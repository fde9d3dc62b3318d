#include "components/kernel/expect.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace tactus {

int64_t count_events(const std::vector<Event>& events, std::string_view type,
                     std::string_view source, bool windowed, Time from, Time to) {
  int64_t n = 0;
  for (const auto& ev : events)
    if (ev.type == type && (source.empty() || ev.source == source) &&
        (!windowed || (ev.t >= from && ev.t <= to)))
      ++n;
  return n;
}

ExpectChecker::ExpectChecker(const System& sys) {
  for (const auto& e : sys.schedule.expects) {
    Check c{&e};
    if (e.kind != ExpectSpec::kEvent) c.probe = probe(sys, e.port, e.field, e.from, e.to);
    checks_.push_back(c);
  }
  for (const auto& m : sys.schedule.measures)
    measures_.push_back({&m, probe(sys, m.port, m.field, m.from,
                                   m.windowed ? m.to : Time{sys.schedule.duration.ns})});
}

ExpectChecker::Probe ExpectChecker::probe(const System& sys, const PortRef& port,
                                          const std::string& field, Time from, Time to) const {
  Probe p;
  p.instance = sys.find(port.instance);
  p.port = sys.instances[static_cast<size_t>(p.instance)].component->find_output(port.port);
  p.field = &field;
  p.from = from;
  p.to = to;
  return p;
}

std::optional<double> ExpectChecker::read(const Probe& p) const {
  std::vector<Field> fields;
  p.port->type().flatten(p.port->committed(), fields);
  for (const auto& f : fields)
    if (f.name == *p.field) return f.value;
  return std::nullopt;
}

bool ExpectChecker::sample(Probe& p, Time now, const std::vector<char>& due) const {
  if (!due[static_cast<size_t>(p.instance)] || now < p.from || now > p.to) return false;
  const std::optional<double> v = read(p);
  if (!v) {
    p.field_missing = true;
    return false;
  }
  ++p.samples;
  p.lo = std::min(p.lo, *v);
  p.hi = std::max(p.hi, *v);
  p.sum += *v;
  p.last = *v;
  return true;
}

void ExpectChecker::before_instant(Time now) {
  for (auto& c : checks_)
    if (c.spec->kind == ExpectSpec::kValueAt && !c.sampled && c.spec->at < now) {
      const std::optional<double> v = read(c.probe);
      c.value = v.value_or(0);
      c.probe.field_missing = !v;
      c.sampled = true;
    }
}

void ExpectChecker::after_commit(Time now, const std::vector<char>& due) {
  for (auto& c : checks_) {
    if (c.spec->kind != ExpectSpec::kRange || !sample(c.probe, now, due)) continue;
    const double v = c.probe.last;
    if (!c.spec->of_stat && !c.violated && !(v >= c.spec->min && v <= c.spec->max)) {
      c.violated = true;
      c.violated_at_ns = now.ns;
      c.value = v;
    }
  }
  for (auto& m : measures_) sample(m.probe, now, due);
}

double ExpectChecker::Probe::stat(MeasureSpec::Stat s) const {
  if (samples == 0) return NAN;
  switch (s) {
    case MeasureSpec::kMin:
      return lo;
    case MeasureSpec::kMax:
      return hi;
    case MeasureSpec::kMean:
      return sum / static_cast<double>(samples);
    case MeasureSpec::kFinal:
      break;
  }
  return last;
}

std::vector<MeasureResult> ExpectChecker::measures() const {
  std::vector<MeasureResult> out;
  for (const auto& m : measures_)
    out.push_back({m.spec->name, stat_name(m.spec->stat), m.probe.stat(m.spec->stat),
                   m.probe.samples, m.spec->loc});
  return out;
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
        r.passed = c.sampled && !c.probe.field_missing && std::fabs(c.value - e.value) <= e.tol;
        r.detail = what + " at " + format_time(e.at) + " = " + format_number(c.value) +
                   ", expected " + format_number(e.value) + " ± " + format_number(e.tol);
        break;
      }
      case ExpectSpec::kRange: {
        r.kind = "range";
        r.passed = c.probe.samples > 0 && !c.violated && !c.probe.field_missing;
        const std::string bounds = "[" + format_number(e.min) + ", " + format_number(e.max) + "]";
        const std::string window = "[" + format_time(e.from) + ", " + format_time(e.to) + "]";
        if (e.of_stat) {
          const double v = c.probe.stat(e.stat);
          r.passed = r.passed && v >= e.min && v <= e.max;
        }
        if (c.probe.samples == 0)
          r.detail = what + " had no activation in " + window;
        else if (e.of_stat)
          r.detail = what + " " + stat_name(e.stat) + " = " + format_number(c.probe.stat(e.stat)) +
                     " over " + std::to_string(c.probe.samples) + " samples in " + window +
                     (r.passed ? ", within " : ", outside ") + bounds;
        else if (c.violated)
          r.detail = what + " = " + format_number(c.value) + " at " +
                     format_time(Time{c.violated_at_ns}) + ", outside " + bounds;
        else
          r.detail = what + " stayed in [" + format_number(c.probe.lo) + ", " +
                     format_number(c.probe.hi) + "] during " + window + ", within " + bounds;
        break;
      }
      case ExpectSpec::kEvent: {
        r.kind = "event";
        const int64_t n = count_events(events, e.event, e.source, e.windowed, e.from, e.to);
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
    if (c.probe.field_missing) r.detail += " (field '" + e.field + "' absent from the value)";
    out.push_back(std::move(r));
  }
  return out;
}

void ExpectChecker::save(ByteWriter& w) const {
  encode(w, checks_);
  encode(w, measures_);
}

void ExpectChecker::load(ByteReader& r) {
  // The progress fields; what is checked stays.
  if (r.u32() != checks_.size()) throw DecodeError("checkpoint holds other expectations");
  for (auto& c : checks_) decode(r, c);
  if (r.u32() != measures_.size()) throw DecodeError("checkpoint holds other measures");
  for (auto& m : measures_) decode(r, m);
}

}  // namespace tactus
