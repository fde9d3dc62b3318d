// A schedule file, parsed and checked for shape (keys, types, time syntax) but not yet wired.
//
// Every key is documented in docs/schedules.md. Parsing stops at the first problem with a
// SpecError that names file:line:column and what was expected; nothing runs. Wiring checks
// (ports, types, units, loops) are elaboration's job (elaborate.h).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "components/kernel/error.h"
#include "components/kernel/overrides.h"
#include "components/kernel/time.h"

namespace tactus {

// "instance.port" as written, with its place.
struct PortRef {
  std::string instance, port;
  SourceLoc loc;
  std::string str() const { return instance + "." + port; }
};

struct InstanceSpec {
  std::string name, impl;
  std::optional<Rate> rate;
  YAML::Node params;  // map or null
  // Per-implementation parameters: impl name -> map, merged over `params` for the chosen
  // impl, so one file serves the simulated device, the hardware and the replay.
  YAML::Node variants;                                       // map or null
  std::vector<std::pair<std::string, YAML::Node>> defaults;  // input name -> value
  std::string journal;                                       // file to record outputs to, or ""
  SourceLoc loc, impl_loc, rate_loc;
};

struct ConnectionSpec {
  PortRef from, to;
  bool delayed = false;
  SourceLoc loc;
};

// At time `at`, input `target` (an unconnected input) starts reading `value`.
struct StimulusSpec {
  Time at;
  PortRef target;
  YAML::Node value;
  SourceLoc loc;
};

// A statistic of one port field over a window, reported at the end of the run (no pass/fail).
struct MeasureSpec {
  std::string name;
  SourceLoc loc;
  PortRef port;
  std::string field;  // flattened field name; "" for a scalar port
  enum Stat { kMin, kMax, kMean, kFinal } stat = kFinal;
  Time from{}, to{};      // the window, both ends included, if `windowed`
  bool windowed = false;  // false: the whole run
};

// "min", "max", "mean" or "final".
const char* stat_name(MeasureSpec::Stat stat);

struct ExpectSpec {
  enum Kind { kValueAt, kRange, kEvent } kind = kValueAt;
  std::string name;
  SourceLoc loc;
  // kValueAt and kRange
  PortRef port;
  std::string field;  // flattened field name; "" for a scalar port
  Time at{};
  double value = 0, tol = 0;
  Time from{}, to{};  // kRange window, and the optional window of kEvent
  bool windowed = false;
  double min = -INFINITY, max = INFINITY;
  // kRange with `stat`: the statistic of the window's samples lies in [min, max], instead of
  // every sample.
  bool of_stat = false;
  MeasureSpec::Stat stat = MeasureSpec::kMean;
  // kEvent
  std::string event, source;
  int64_t min_count = 1, max_count = INT64_MAX;
};

struct TraceSpec {
  std::string file;            // "" = no trace unless --trace is given
  std::vector<PortRef> ports;  // empty = every output
};

struct Schedule {
  std::string file;      // as given
  std::string base_dir;  // directory that relative paths in the file resolve against
  uint64_t digest = 0;   // xxHash3 of the file's bytes, then of each override's text
  // The `--set PATH=VALUE` applied, in order (overrides.h).
  std::vector<std::string> overrides;
  Duration duration{};
  uint64_t seed = 0;
  bool realtime = false;
  std::vector<InstanceSpec> instances;
  std::vector<ConnectionSpec> connections;
  std::vector<StimulusSpec> timeline;
  std::vector<ExpectSpec> expects;
  std::vector<MeasureSpec> measures;
  TraceSpec trace;
  // Resolves a path written in the schedule against base_dir.
  std::string resolve(const std::string& path) const;
};

// One entry of a `measure:` list, {name, port, field, stat, during}, from the file `file`
// (a sweep file's port metrics are written the same way). SpecError at the entry's keys.
MeasureSpec parse_measure(const YAML::Node& n, const std::string& file);

// Both apply `overrides` to the document before parsing it (overrides.h).
Schedule load_schedule(const std::string& path, const std::vector<Override>& overrides = {});
Schedule parse_schedule(const std::string& text, const std::string& file_name,
                        const std::vector<Override>& overrides = {});

}  // namespace tactus
