// The subcommands of `tactus`. Each returns the process exit code:
// 0 success, 1 an expectation failed (or traces differ), 2 bad input, 3 a run-time fault.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "components/kernel/elaborate.h"
#include "components/kernel/executor.h"
#include "viz/wiring.h"

namespace tactus::cli {

enum Exit { kOk = 0, kFailed = 1, kBadInput = 2, kFault = 3 };

struct RunArgs {
  std::string schedule;
  std::string until;  // "" = the schedule's duration
  std::optional<uint64_t> seed;
  std::string trace, summary, checkpoint, resume;
  std::vector<std::string> journals;  // "instance=FILE"
  std::vector<std::string> impls;     // "instance=IMPL"
  std::vector<std::string> sets;      // "PATH=VALUE" (components/kernel/overrides.h)
  // --frames DIR, --video FILE, --size WIDTHxHEIGHT, --backend osmesa|egl ("" = unset)
  std::string frames, video, size, backend;
  std::optional<int64_t> fps;
  bool realtime = false, quiet = false, progress = true;
  bool profile = false;  // print the wall time spent per instance
};

// app::make_registry(), built once.
const Registry& registry();
// What the command line changes in a schedule before it is elaborated.
struct Overrides {
  std::optional<uint64_t> seed;              // replaces run.seed
  std::vector<std::string> journals;         // "INSTANCE=FILE": adds a `journal:` entry
  std::vector<std::string> impls;            // "INSTANCE=IMPL": replaces the instance's `impl:`
  std::optional<viz::FramesRequest> frames;  // adds or configures the viz.frames renderer
  std::vector<std::string> sets;             // "PATH=VALUE": changes the YAML before parsing
  std::vector<MeasureSpec> measures{};       // appended to the schedule's `measure:` list
};
// Parses the schedule, applies the overrides, elaborates.
System load_system(const std::string& file, const Overrides& o = {});

int run(const RunArgs& args);

// How a run ended, for report_run.
struct RunEnd {
  bool finished = false;  // false: stopped early (Ctrl-C, the window closed)
  bool complete = false;  // it reached the schedule's duration
  double wall_s = 0;      // wall-clock time spent running
  int64_t overruns = 0;   // real-time pacing: instants more than 1 ms late
  double max_lateness_s = 0;
};
// What `tactus run` prints at the end of a run (only the digest when `quiet`), with the
// measures if it is complete; the exit code: kOk, or kFailed if an expectation failed.
int report_run(const System& sys, const Executor& ex, const RunEnd& end,
               const std::vector<ExpectResult>& results, bool quiet);
// The summary `tactus run --summary FILE.json` writes (docs/schedules.md, "Output files"), as
// one line of JSON: `complete` if the run reached its duration, `signal` the one that stopped
// it (0: none), `results` its expectations (empty unless complete).
std::string summary_json(const System& sys, const Executor& ex, double wall_s, int64_t overruns,
                         const std::vector<ExpectResult>& results, bool complete, int signal);
// A digest as 16 hex digits.
std::string hex(uint64_t v);
// `--until TEXT` ("" = the end) as a time within a run of duration `end`; SpecError if not.
Time parse_until(const std::string& text, Duration end);

// `tactus view SCHEDULE`: the run in a GLFW window (docs/rendering.md).
struct ViewArgs {
  std::string schedule;
  std::optional<uint64_t> seed;
  std::vector<std::string> impls;  // "instance=IMPL"
  std::vector<std::string> sets;   // "PATH=VALUE"
  std::string size;                // window WIDTHxHEIGHT ("" = 1280x720)
  std::string screenshot;          // --screenshot FILE.png: save a frame and exit (tests)
  std::string until;               // with --screenshot: the simulated time to show
};
int view(const ViewArgs& args);

struct EmulateArgs {
  std::string device;       // cyberglove | fastrak
  std::string script;       // keyframes file; "" holds the open hand
  std::string calibration;  // cyberglove: angles -> counts; "" = the default calibration
  std::string settings;     // hw/emulator_host.h words: sensors=, stations=, faults
  double for_s = 0;         // 0: until Ctrl-C
};
int emulate(const EmulateArgs& args);

struct ProbeArgs {
  std::string port, type;
  int baud = 0;  // 0: the device's usual rate
};
int devices_probe(const ProbeArgs& args);

struct CalibrateArgs {
  std::string port, output, hand = "right";
  int baud = 115200;
  double seconds = 10;
};
int devices_calibrate(const CalibrateArgs& args);
int validate(const std::vector<std::string>& files, const std::vector<std::string>& sets);
int graph(const std::string& file, const std::string& out);
int list(const std::vector<std::string>& names);
int trace_diff(const std::string& a, const std::string& b);
// `tactus plot TRACE --ports ... -o FILE.png` (docs/traces.md, "Plots").
struct PlotArgs {
  std::string trace;
  std::vector<std::string> ports;  // "instance.port" or "instance.port[field]"
  std::optional<double> from_s, to_s;
  std::string events;  // a run's --summary JSON: its events drawn as marks; "" = none
  std::string output;  // FILE.png; FILE.gp and FILE.dat are written beside it
  std::string title;
};
int plot(const PlotArgs& args);
// `tactus grasp FILE.json` (or - for standard input): docs/grasp.md.
int grasp(const std::string& file);

}  // namespace tactus::cli
