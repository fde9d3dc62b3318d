// `tactus plot`: fields of trace ports against simulated time, with a run's events as marks,
// drawn by gnuplot through the sweep report's figure writer (tools/sweep/plot.h).
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "components/kernel/error.h"
#include "tools/sweep/plot.h"
#include "tools/tactus/commands.h"
#include "tools/tactus/trace_table.h"

namespace tactus::cli {
namespace {

constexpr std::string_view kWho = "tactus plot draws with it";

struct Pick {
  std::string port, field;  // field "" = every fixed field of the port
  bool all = true;
};

Pick parse_pick(const std::string& spec) {
  const size_t open = spec.find('[');
  if (open == std::string::npos) return {spec, "", true};
  if (spec.back() != ']')
    throw SpecError("--ports: '" + spec + "' should be instance.port or instance.port[field]");
  return {spec.substr(0, open), spec.substr(open + 1, spec.size() - open - 2), false};
}

std::string fields_of(const PortTable& p) {
  std::string s;
  for (const Column& f : p.fixed)
    s += (s.empty() ? "" : ", ") + (f.name.empty() ? "(the value)" : f.name);
  for (const ListTable& l : p.lists) s += (s.empty() ? "" : ", ") + l.path + "[] (a list)";
  return s;
}

// The events of a summary (tactus run --summary) in [from, to] as marks.
std::vector<plot::Mark> marks(const std::string& file, double from, double to) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw SpecError(SourceLoc{file}, std::string("--events: not a run summary: ") + e.what());
  }
  if (!root["events"] || !root["events"].IsSequence())
    throw SpecError(SourceLoc{file},
                    "--events: no 'events' list; give the JSON that "
                    "`tactus run --summary FILE.json` writes");
  std::vector<plot::Mark> out;
  for (const auto& e : root["events"]) {
    const double t = e["t_s"].as<double>();
    if (t >= from && t <= to) out.push_back({t, e["type"].as<std::string>()});
  }
  return out;
}

}  // namespace

int plot(const PlotArgs& a) {
  const std::string ext = ".png";
  if (a.output.size() <= ext.size() || a.output.substr(a.output.size() - ext.size()) != ext)
    throw SpecError("-o: '" + a.output +
                    "' should name a PNG file (FILE.png); FILE.gp and "
                    "FILE.dat are written beside it");
  if (a.ports.empty()) throw SpecError("--ports: name at least one instance.port[field]");
  if (a.from_s && a.to_s && *a.from_s >= *a.to_s)
    throw SpecError("--from " + std::to_string(*a.from_s) + " is not before --to " +
                    std::to_string(*a.to_s) + ": the range is empty");
  plot::require_gnuplot(kWho);
  std::vector<Pick> picks;
  std::vector<std::string> names;
  for (const auto& spec : a.ports) {
    picks.push_back(parse_pick(spec));
    names.push_back(picks.back().port);
  }
  const TraceTables t = read_tables(a.trace, names);
  const double from = a.from_s.value_or(-INFINITY), to = a.to_s.value_or(INFINITY);
  plot::Figure fig;
  fig.doc = "docs/traces.md, \"Plots\"";
  fig.width_px = 1000;
  fig.title = a.title.empty() ? a.trace : a.title;
  fig.x.label = "simulated time";
  fig.x.unit = "s";
  fig.x.min = a.from_s;
  fig.x.max = a.to_s;
  std::set<std::string> units;
  std::string ports_text;
  for (const Pick& pick : picks) {
    const PortTable& p =
        t.ports[static_cast<size_t>(t.selected[static_cast<size_t>(t.header.find(pick.port))])];
    bool found = false;
    for (size_t k = 0; k < p.fixed.size(); ++k) {
      const std::string& leaf = p.fixed[k].name;
      if (!pick.all && leaf != pick.field && leaf != "[" + pick.field + "]") continue;
      found = true;
      plot::Series s;
      s.title = p.port->name + (leaf.empty() ? "" : leaf[0] == '[' ? leaf : "." + leaf);
      s.style = plot::Series::Style::kLines;
      for (size_t i = 0; i < p.time_ns.size(); ++i) {
        const double ts = static_cast<double>(p.time_ns[i]) * 1e-9;
        if (ts < from || ts > to) continue;
        s.x.push_back(ts);
        s.y.push_back(p.fixed[k].number(i));
      }
      fig.series.push_back(std::move(s));
    }
    if (!found)
      throw SpecError("--ports: " +
                      (pick.all ? "port " + pick.port + " has no field to plot"
                                : "port " + pick.port + " has no field '" + pick.field + "'") +
                      "; its fields: " + fields_of(p));
    if (!p.port->unit.empty()) units.insert(p.port->unit);
    ports_text += (ports_text.empty() ? "" : ", ") + pick.port;
  }
  if (std::all_of(fig.series.begin(), fig.series.end(),
                  [](const plot::Series& s) { return s.x.empty(); }))
    throw SpecError("no sample of " + ports_text + " in " + a.trace + " lies in the range asked " +
                    "for (--from, --to): the plot would be empty");
  std::string unit;
  for (const auto& u : units) unit += (unit.empty() ? "" : ", ") + u;
  fig.y.label = ports_text;
  fig.y.unit = unit;
  if (!a.events.empty()) fig.marks = marks(a.events, from, to);
  const size_t slash = a.output.rfind('/');
  const std::string dir = slash == std::string::npos ? "." : a.output.substr(0, slash);
  const std::string stem = a.output.substr(slash == std::string::npos ? 0 : slash + 1);
  plot::render(fig, dir.empty() ? "/" : dir, stem.substr(0, stem.size() - ext.size()), kWho);
  std::printf("wrote %s (and its .gp and .dat beside it)\n", a.output.c_str());
  return kOk;
}

}  // namespace tactus::cli
