#include "components/kernel/schedule.h"

#include <filesystem>
#include <unordered_map>

#include <xxhash.h>

#include "components/kernel/input_file.h"
#include "components/kernel/yaml_util.h"

namespace tactus {
namespace {

class Parser {
 public:
  Parser(Schedule& s) : s_(s), f_(s.file) {}

  void parse(const YAML::Node& root) {
    if (!root.IsMap())
      fail(root, "a schedule must be a map with keys run, instances, connections, ...; got " +
                     yaml_kind(root));
    keys(root, "the schedule",
         {"tactus", "run", "instances", "connections", "timeline", "trace", "expect", "measure"});
    if (const auto v = root["tactus"]) {
      if (yaml_integer(f_, v, "tactus (the schedule format version)") != 1)
        fail(v, "this build reads schedule format version 1; got " + v.Scalar());
    }
    run(need(root, "the schedule", "run", "the run settings (duration, seed, pacing)"));
    const auto insts = need(root, "the schedule", "instances", "the list of component instances");
    if (!insts.IsSequence()) fail(insts, "instances: expected a list, got " + yaml_kind(insts));
    for (const auto& n : insts) instance(n);
    if (const auto c = root["connections"]) list(c, "connections", [&](auto& n) { connection(n); });
    if (const auto t = root["timeline"]) list(t, "timeline", [&](auto& n) { stimulus(n); });
    if (const auto t = root["trace"]) trace(t);
    if (const auto e = root["expect"]) list(e, "expect", [&](auto& n) { expect(n); });
    if (const auto m = root["measure"])
      list(m, "measure", [&](auto& n) { s_.measures.push_back(measure(n)); });
  }

  MeasureSpec measure(const YAML::Node& n) const {
    keys(n, "a measure", {"name", "port", "field", "stat", "during"});
    MeasureSpec m;
    m.loc = loc_of(f_, n);
    m.name = yaml_text(f_, need(n, "a measure", "name", "the measure's name, e.g. lift_max"),
                       "measure name");
    const std::string what = "measure '" + m.name + "'";
    m.port = port_ref(need(n, "a measure", "port", "the output to measure, e.g. filter.y"),
                      what + ": port");
    if (const auto v = n["field"]) m.field = yaml_text(f_, v, what + ": field");
    m.stat = stat(need(n, "a measure", "stat", "min, max, mean or final"), what);
    if (const auto v = n["during"]) {
      window(v, what + ": during", m.from, m.to);
      m.windowed = true;
    }
    return m;
  }

 private:
  MeasureSpec::Stat stat(const YAML::Node& v, const std::string& what) const {
    const std::string st = yaml_text(f_, v, what + ": stat");
    for (auto k : {MeasureSpec::kMin, MeasureSpec::kMax, MeasureSpec::kMean, MeasureSpec::kFinal})
      if (st == stat_name(k)) return k;
    fail(v, what + ": unknown stat '" + st + "'; expected one of: min, max, mean, final");
  }

  [[noreturn]] void fail(const YAML::Node& n, const std::string& what) const {
    throw SpecError(loc_of(f_, n), what);
  }

  YAML::Node need(const YAML::Node& map, const char* where, const char* key,
                  const std::string& what) const {
    return yaml_need(f_, map, where, key, what);
  }

  void keys(const YAML::Node& map, const std::string& where,
            std::initializer_list<const char*> allowed) const {
    yaml_check_keys(f_, map, where, allowed);
  }

  template <class F>
  void list(const YAML::Node& n, const char* what, F&& each) {
    if (!n.IsSequence()) fail(n, std::string(what) + ": expected a list, got " + yaml_kind(n));
    for (const auto& e : n) each(e);
  }

  Duration duration(const YAML::Node& n, const std::string& what) const {
    const std::string s = yaml_text(f_, n, what);
    try {
      return parse_duration(s);
    } catch (const std::invalid_argument& e) {
      fail(n, what + ": " + e.what());
    }
  }

  Time time(const YAML::Node& n, const std::string& what) const {
    const Duration d = duration(n, what);
    return Time{d.ns};
  }

  void window(const YAML::Node& n, const std::string& what, Time& from, Time& to) const {
    if (!n.IsSequence() || n.size() != 2)
      fail(n, what + ": expected [from, to], e.g. [1 s, 2 s]; got " + yaml_kind(n));
    from = time(n[0], what);
    to = time(n[1], what);
    if (to < from) fail(n, what + ": the window ends before it starts");
  }

  PortRef port_ref(const YAML::Node& n, const std::string& what) const {
    return port_ref(yaml_text(f_, n, what), loc_of(f_, n), what);
  }

  static PortRef port_ref(const std::string& s, const SourceLoc& loc, const std::string& what) {
    const auto dot = s.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == s.size() ||
        s.find('.', dot + 1) != std::string::npos)
      throw SpecError(loc, what + ": expected 'instance.port', got '" + s + "'");
    return {s.substr(0, dot), s.substr(dot + 1), loc};
  }

  static bool identifier(const std::string& s) {
    if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
    for (char c : s)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
    return true;
  }

  void run(const YAML::Node& n) {
    keys(n, "run", {"duration", "seed", "pacing"});
    s_.duration =
        duration(need(n, "run", "duration", "how long to simulate, e.g. 10 s"), "run.duration");
    if (s_.duration.ns <= 0) fail(n["duration"], "run.duration: must be positive");
    if (const auto v = n["seed"]) {
      const int64_t seed = yaml_integer(f_, v, "run.seed");
      if (seed < 0) fail(v, "run.seed: expected a non-negative integer, got " + v.Scalar());
      s_.seed = static_cast<uint64_t>(seed);
    }
    if (const auto v = n["pacing"]) {
      const std::string p = yaml_text(f_, v, "run.pacing");
      if (p != "fast" && p != "realtime")
        fail(v, "run.pacing: expected 'fast' or 'realtime', got '" + p + "'");
      s_.realtime = p == "realtime";
    }
  }

  void instance(const YAML::Node& n) {
    keys(n, "an instance",
         {"name", "impl", "rate", "offset", "params", "variants", "defaults", "journal"});
    InstanceSpec i;
    i.loc = loc_of(f_, n);
    const auto name = need(n, "an instance", "name", "the instance's name, e.g. filter");
    i.name = yaml_text(f_, name, "instance name");
    if (!identifier(i.name))
      fail(name, "instance name '" + i.name +
                     "' must be an identifier (letters, digits, '_'; not starting with a digit)");
    if (const auto [first, fresh] = declared_.emplace(i.name, i.loc); !fresh)
      fail(name,
           "instance '" + i.name + "' is declared twice (first at " + first->second.str() + ")");
    const auto impl =
        need(n, "an instance", "impl", "the implementation, e.g. signal.sine; see `tactus list`");
    i.impl = yaml_text(f_, impl, "instance '" + i.name + "': impl");
    i.impl_loc = loc_of(f_, impl);
    Duration offset{};
    if (const auto v = n["offset"]) {
      offset = duration(v, "instance '" + i.name + "': offset");
      if (offset.ns < 0) fail(v, "instance '" + i.name + "': offset must not be negative");
    }
    if (const auto v = n["rate"]) {
      i.rate_loc = loc_of(f_, v);
      try {
        i.rate = parse_rate(yaml_text(f_, v, "instance '" + i.name + "': rate"), offset);
      } catch (const std::invalid_argument& e) {
        fail(v, "instance '" + i.name + "': rate: " + e.what());
      }
    } else if (n["offset"]) {
      fail(n["offset"], "instance '" + i.name + "': an offset needs a rate");
    }
    if (const auto v = n["params"]) {
      if (!v.IsMap() && !v.IsNull())
        fail(v, "instance '" + i.name + "': params: expected a map, got " + yaml_kind(v));
      i.params = v;
    }
    if (const auto v = n["variants"]) {
      if (!v.IsMap())
        fail(v, "instance '" + i.name +
                    "': variants: expected a map of implementation: params, "
                    "got " +
                    yaml_kind(v));
      for (auto it = v.begin(); it != v.end(); ++it)
        if (!it->second.IsMap() && !it->second.IsNull())
          fail(it->second, "instance '" + i.name + "': variants: " + it->first.Scalar() +
                               ": expected a map of parameters, got " + yaml_kind(it->second));
      i.variants.reset(v);
    }
    if (const auto v = n["defaults"]) {
      if (!v.IsMap())
        fail(v, "instance '" + i.name + "': defaults: expected a map of input: value, got " +
                    yaml_kind(v));
      for (auto it = v.begin(); it != v.end(); ++it)
        i.defaults.emplace_back(it->first.Scalar(), it->second);
    }
    if (const auto v = n["journal"])
      i.journal = yaml_text(f_, v, "instance '" + i.name + "': journal");
    s_.instances.push_back(std::move(i));
  }

  void connection(const YAML::Node& n) {
    ConnectionSpec c;
    c.loc = loc_of(f_, n);
    if (n.IsScalar()) {
      const std::string s = n.Scalar();
      const auto arrow = s.find("->");
      if (arrow == std::string::npos)
        fail(n,
             "connection: expected 'a.out -> b.in' or a map {from, to, delayed}; got '" + s + "'");
      auto trim = [](std::string t) {
        while (!t.empty() && t.front() == ' ') t.erase(t.begin());
        while (!t.empty() && t.back() == ' ') t.pop_back();
        return t;
      };
      c.from = port_ref(trim(s.substr(0, arrow)), c.loc, "connection source");
      c.to = port_ref(trim(s.substr(arrow + 2)), c.loc, "connection target");
    } else {
      keys(n, "a connection", {"from", "to", "delayed"});
      c.from = port_ref(need(n, "a connection", "from", "the source output, e.g. filter.y"),
                        "connection from");
      c.to =
          port_ref(need(n, "a connection", "to", "the target input, e.g. sink.u"), "connection to");
      if (const auto d = n["delayed"]) c.delayed = yaml_bool(f_, d, "connection delayed");
    }
    s_.connections.push_back(std::move(c));
  }

  void stimulus(const YAML::Node& n) {
    keys(n, "a timeline entry", {"at", "set", "value"});
    StimulusSpec st;
    st.loc = loc_of(f_, n);
    st.at = time(need(n, "a timeline entry", "at", "when, e.g. 2 s"), "timeline at");
    st.target =
        port_ref(need(n, "a timeline entry", "set", "the input to set, e.g. source.amplitude"),
                 "timeline set");
    st.value = need(n, "a timeline entry", "value", "the value the input takes from then on");
    s_.timeline.push_back(std::move(st));
  }

  void trace(const YAML::Node& n) {
    keys(n, "trace", {"file", "ports"});
    if (const auto f = n["file"]) s_.trace.file = yaml_text(f_, f, "trace.file");
    if (const auto p = n["ports"]) {
      if (p.IsScalar() && p.Scalar() == "all") return;
      list(p, "trace.ports", [&](auto& e) { s_.trace.ports.push_back(port_ref(e, "trace port")); });
    }
  }

  void expect(const YAML::Node& n) {
    keys(n, "an expectation",
         {"name", "port", "field", "at", "value", "tol", "during", "min", "max", "stat", "event",
          "source", "count", "min_count", "max_count", "happened"});
    ExpectSpec e;
    e.loc = loc_of(f_, n);
    if (const auto v = n["name"]) e.name = yaml_text(f_, v, "expectation name");
    if (const auto v = n["during"]) {
      window(v, "expectation during", e.from, e.to);
      e.windowed = true;
    }
    if (const auto ev = n["event"]) {
      e.kind = ExpectSpec::kEvent;
      e.event = yaml_text(f_, ev, "expectation event");
      for (const char* k : {"port", "field", "at", "value", "tol", "min", "max", "stat"})
        if (n[k]) fail(n[k], std::string("'") + k + "' does not apply to an event expectation");
      for (const char* k : {"min_count", "max_count", "happened"})
        if (n["count"] && n[k])
          fail(n[k], std::string("'count' and '") + k +
                         "' contradict each other; give 'count' alone, or the bounds");
      for (const char* k : {"min_count", "max_count"})
        if (n["happened"] && n[k])
          fail(n[k], std::string("'happened' and '") + k +
                         "' contradict each other; give 'happened' alone, or the bounds");
      if (const auto v = n["source"]) e.source = yaml_text(f_, v, "expectation source");
      if (const auto v = n["count"]) e.min_count = e.max_count = yaml_integer(f_, v, "count");
      if (const auto v = n["min_count"]) e.min_count = yaml_integer(f_, v, "min_count");
      if (const auto v = n["max_count"]) e.max_count = yaml_integer(f_, v, "max_count");
      if (const auto v = n["happened"]) {
        if (yaml_bool(f_, v, "happened"))
          e.min_count = std::max<int64_t>(e.min_count, 1);
        else
          e.min_count = e.max_count = 0;
      }
      if (e.min_count < 0 || e.min_count > e.max_count)
        fail(n, "event expectation: expected 0 <= min_count <= max_count, got " +
                    std::to_string(e.min_count) + " and " +
                    (e.max_count == INT64_MAX ? std::string("unbounded")
                                              : std::to_string(e.max_count)));
      if (e.name.empty()) e.name = "event " + e.event;
    } else {
      e.port = port_ref(
          need(n, "an expectation", "port", "the output to check, e.g. filter.y (or event: NAME)"),
          "expectation port");
      if (const auto v = n["field"]) e.field = yaml_text(f_, v, "expectation field");
      for (const char* k : {"source", "count", "min_count", "max_count", "happened"})
        if (n[k]) fail(n[k], std::string("'") + k + "' applies only to an event expectation");
      if (const auto at = n["at"]) {
        e.kind = ExpectSpec::kValueAt;
        if (e.windowed) fail(at, "an expectation has either 'at' or 'during', not both");
        e.at = time(at, "expectation at");
        e.value = yaml_number(
            f_, need(n, "an expectation", "value", "the expected value at that time"), "value");
        if (const auto t = n["tol"]) e.tol = yaml_number(f_, t, "tol");
        if (e.tol < 0) fail(n["tol"], "tol: must not be negative");
        if (n["min"] || n["max"] || n["stat"])
          fail(n, "'min'/'max'/'stat' go with 'during', not with 'at'");
      } else if (e.windowed) {
        e.kind = ExpectSpec::kRange;
        if (const auto v = n["min"]) e.min = yaml_number(f_, v, "min");
        if (const auto v = n["max"]) e.max = yaml_number(f_, v, "max");
        if (!n["min"] && !n["max"]) fail(n, "a 'during' expectation needs 'min', 'max' or both");
        if (e.min > e.max)
          fail(n, "'min' (" + n["min"].Scalar() + ") is greater than 'max' (" + n["max"].Scalar() +
                      "); the expectation could never pass");
        if (n["value"] || n["tol"]) fail(n, "'value'/'tol' go with 'at', not with 'during'");
        if (const auto v = n["stat"]) {
          e.of_stat = true;
          e.stat = stat(v, e.name.empty() ? "expectation" : "expectation '" + e.name + "'");
        }
      } else {
        fail(n, "a port expectation needs 'at' (with value, tol) or 'during' (with min, max)");
      }
      if (e.name.empty()) e.name = e.port.str() + (e.field.empty() ? "" : ":" + e.field);
    }
    s_.expects.push_back(std::move(e));
  }

  Schedule& s_;
  const std::string& f_;
  std::unordered_map<std::string, SourceLoc> declared_;  // instance name -> its entry
};

}  // namespace

const char* stat_name(MeasureSpec::Stat stat) {
  switch (stat) {
    case MeasureSpec::kMin:
      return "min";
    case MeasureSpec::kMax:
      return "max";
    case MeasureSpec::kMean:
      return "mean";
    case MeasureSpec::kFinal:
      break;
  }
  return "final";
}

MeasureSpec parse_measure(const YAML::Node& n, const std::string& file) {
  Schedule s;
  s.file = file;
  return Parser(s).measure(n);
}

std::string Schedule::resolve(const std::string& path) const {
  if (path.empty() || std::filesystem::path(path).is_absolute()) return path;
  return (std::filesystem::path(base_dir) / path).lexically_normal().string();
}

Schedule parse_schedule(const std::string& text, const std::string& file_name,
                        const std::vector<Override>& overrides) {
  Schedule s;
  s.file = file_name;
  s.base_dir = std::filesystem::path(file_name).parent_path().string();
  s.digest = XXH3_64bits(text.data(), text.size());
  YAML::Node root = yaml_load(text, file_name);
  apply_schedule_overrides(root, overrides, s.base_dir);
  for (const auto& o : overrides) {
    s.overrides.push_back(o.text);
    s.digest = XXH3_64bits_withSeed(o.text.data(), o.text.size(), s.digest);
  }
  try {
    Parser(s).parse(root);
  } catch (const YAML::Exception& e) {
    throw SpecError(SourceLoc{file_name, e.mark.line + 1, e.mark.column + 1}, e.msg);
  }
  return s;
}

Schedule load_schedule(const std::string& path, const std::vector<Override>& overrides) {
  return parse_schedule(read_input_file(path, "schedule", kMaxTextInputBytes), path, overrides);
}

}  // namespace tactus
