// tactus — the command line. See `tactus --help` and docs/schedules.md.
#include <cstdio>
#include <limits>

#include <CLI/CLI.hpp>

#include "tools/sweep/sweep_cli.h"
#include "tools/tactus/commands.h"
#include "tools/tactus/options.h"
#include "tools/tactus/trace_export.h"

using namespace tactus;
using namespace tactus::cli;

namespace {

// "a.y,b.z" -> {"a.y", "b.z"} (empty items dropped).
std::vector<std::string> comma_list(const std::string& text) {
  std::vector<std::string> out;
  for (size_t b = 0; b < text.size();) {
    size_t e = text.find(',', b);
    if (e == std::string::npos) e = text.size();
    if (e > b) out.push_back(text.substr(b, e - b));
    b = e + 1;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"tactus: physics-based virtual grasping as a deterministic component model"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Show help for every subcommand");
  app.failure_message(parse_failure);
  // The range of run.seed (docs/schedules.md); seconds of a device session up to 11.6 days.
  const CLI::Validator seed = integer_from(0, std::numeric_limits<int64_t>::max());
  const CLI::Validator session = seconds_up_to(1e6);
  const CLI::Validator baud = integer_from(1, std::numeric_limits<int>::max());

  RunArgs ra;
  auto* run_cmd = app.add_subcommand("run", "Run a schedule; check its expectations");
  run_cmd->add_option("schedule", ra.schedule, "Schedule file (YAML)")->required();
  run_cmd->add_option("--until", ra.until, "Stop at this simulated time, e.g. '5 s'");
  run_cmd->add_option("--seed", ra.seed, "Master seed (overrides run.seed)")->check(seed);
  run_cmd->add_option("--trace", ra.trace, "Write the trace to FILE (overrides trace.file)");
  run_cmd->add_option("--summary", ra.summary, "Write a JSON summary to FILE");
  run_cmd->add_option("--journal", ra.journals, "Record INSTANCE's outputs: INSTANCE=FILE");
  run_cmd->add_option("--impl", ra.impls,
                      "Use another implementation for INSTANCE: INSTANCE=IMPL (its `variants:` "
                      "entry supplies the parameters)");
  const char* set_help =
      "Change the schedule before it is checked: PATH=VALUE, VALUE in YAML; PATH is "
      "INSTANCE.PARAM or a schedule key, then .KEY, [INDEX] or [NAME] (the item whose name: "
      "is NAME), and goes on into a scene file a parameter names: "
      "world.scene.materials[skin].mu=0.8 (docs/schedules.md, Overrides). Repeatable";
  run_cmd->add_option("--set", ra.sets, set_help);
  run_cmd->add_option("--checkpoint", ra.checkpoint, "Save the run state to FILE at the end");
  run_cmd->add_option("--resume", ra.resume, "Continue from a checkpoint FILE");
  run_cmd->add_option("--frames", ra.frames,
                      "Render PNG frames into DIR (headless; docs/rendering.md)");
  run_cmd->add_option("--video", ra.video, "Render a video FILE (e.g. run.mp4) through ffmpeg");
  run_cmd->add_option("--fps", ra.fps, "Frames per simulated second (default 30)")
      ->check(integer_from(1, 1000));  // viz.frames' fps
  run_cmd->add_option("--size", ra.size, "Frame size WIDTHxHEIGHT (default 1280x720)");
  run_cmd->add_option("--backend", ra.backend, "Headless OpenGL: osmesa (default) or egl")
      ->check(CLI::IsMember({"osmesa", "egl"}));
  run_cmd->add_flag("--realtime", ra.realtime, "Pace simulated time to the wall clock");
  run_cmd->add_flag("--quiet", ra.quiet, "Print only the digest");
  run_cmd->add_flag("--profile", ra.profile, "Print the wall time spent in each instance");
  bool no_progress = false;
  run_cmd->add_flag("--no-progress", no_progress, "Do not print progress lines");

  ViewArgs va;
  auto* view_cmd = app.add_subcommand(
      "view", "Run a schedule in a window; the mouse moves the viewpoint (docs/rendering.md)");
  view_cmd->add_option("schedule", va.schedule, "Schedule file (YAML)")->required();
  view_cmd->add_option("--seed", va.seed, "Master seed (overrides run.seed)")->check(seed);
  view_cmd->add_option("--impl", va.impls, "Use another implementation: INSTANCE=IMPL");
  view_cmd->add_option("--set", va.sets, set_help);
  view_cmd->add_option("--size", va.size, "Window size WIDTHxHEIGHT (default 1280x720)");
  auto* shot_opt = view_cmd->add_option(
      "--screenshot", va.screenshot, "Save the window's frame as PNG FILE at --until, then exit");
  view_cmd->add_option("--until", va.until, "With --screenshot: simulated time of the frame")
      ->needs(shot_opt);

  std::vector<std::string> validate_files, validate_sets;
  auto* validate_cmd = app.add_subcommand("validate", "Check schedules without running them");
  validate_cmd->add_option("schedules", validate_files, "Schedule files")->required();
  validate_cmd->add_option("--set", validate_sets, set_help);

  std::string graph_file, graph_out;
  auto* graph_cmd = app.add_subcommand("graph", "Print the wiring as Graphviz DOT");
  graph_cmd->add_option("schedule", graph_file, "Schedule file")->required();
  graph_cmd->add_option("-o,--output", graph_out, "Write to FILE instead of standard output");

  std::vector<std::string> list_names;
  auto* list_cmd = app.add_subcommand("list", "List implementations: ports, parameters, help");
  list_cmd->add_option("names", list_names, "Only these implementations");

  auto* trace_cmd = app.add_subcommand("trace", "Compare and export trace files");
  trace_cmd->require_subcommand(1);
  std::string diff_a, diff_b;
  auto* diff_cmd = trace_cmd->add_subcommand("diff", "Name the first divergent time and port");
  diff_cmd->add_option("a", diff_a, "First trace")->required();
  diff_cmd->add_option("b", diff_b, "Second trace")->required();
  ExportArgs xa;
  std::string export_ports;
  auto* export_cmd = trace_cmd->add_subcommand(
      "export", "Export a trace as CSV (wide, or long for a list port) or HDF5, every number");
  export_cmd->add_option("file", xa.file, "Trace file")->required();
  auto* csv_flag = export_cmd->add_flag("--csv", xa.csv, "CSV (the default for -o FILE.csv)");
  export_cmd->add_flag("--hdf5", xa.hdf5, "HDF5 (the default for -o FILE.h5); needs -o")
      ->excludes(csv_flag);
  export_cmd
      ->add_option("--layout", xa.layout,
                   "CSV: wide (a row per instant; lists padded to their longest) or long (a row "
                   "per element of one list port's list; docs/traces.md)")
      ->check(CLI::IsMember({"wide", "long"}));
  export_cmd->add_option("--ports", export_ports, "Comma-separated instance.port list");
  export_cmd->add_option("-o,--output", xa.out, "Write to FILE instead of standard output");

  PlotArgs pl;
  std::string plot_ports;
  auto* plot_cmd =
      app.add_subcommand("plot", "Draw trace port fields against simulated time (gnuplot, PNG)");
  plot_cmd->add_option("trace", pl.trace, "Trace file")->required();
  plot_cmd
      ->add_option("--ports", plot_ports,
                   "Comma-separated instance.port or instance.port[field], e.g. "
                   "haptics.amplitude[1]")
      ->required();
  plot_cmd->add_option("--from", pl.from_s, "Start of the time range, in seconds");
  plot_cmd->add_option("--to", pl.to_s, "End of the time range, in seconds");
  plot_cmd->add_option("--events", pl.events,
                       "A run's summary (tactus run --summary FILE.json): its events as marks");
  plot_cmd->add_option("--title", pl.title, "The figure's title (default: the trace's path)");
  plot_cmd->add_option("-o,--output", pl.output, "FILE.png (FILE.gp, FILE.dat beside it)")
      ->required();

  EmulateArgs ea;
  auto* emulate_cmd = app.add_subcommand(
      "emulate", "Run a byte-level device emulator on a pseudo-terminal; print its path");
  emulate_cmd->add_option("device", ea.device, "cyberglove or fastrak")
      ->required()
      ->check(CLI::IsMember({"cyberglove", "fastrak"}));
  emulate_cmd->add_option("--script", ea.script, "Keyframes file that moves the virtual hand");
  emulate_cmd->add_option("--calibration", ea.calibration,
                          "CyberGlove: calibration that turns angles into counts");
  emulate_cmd->add_option("--emulator", ea.settings,
                          "What to emulate and which faults, e.g. 'sensors=22 corrupt=0.01' "
                          "(docs/devices.md)");
  emulate_cmd
      ->add_option("--for", ea.for_s, "Stop after this many seconds, at most 1e6 (default: Ctrl-C)")
      ->check(session);

  auto* devices_cmd = app.add_subcommand("devices", "Probe and calibrate real devices");
  devices_cmd->require_subcommand(1);
  ProbeArgs pa;
  auto* probe_cmd = devices_cmd->add_subcommand("probe", "Print what a device reports");
  probe_cmd->add_option("port", pa.port, "Serial port, e.g. /dev/ttyUSB0")->required();
  probe_cmd->add_option("--type", pa.type, "cyberglove or fastrak")
      ->required()
      ->check(CLI::IsMember({"cyberglove", "fastrak"}));
  probe_cmd->add_option("--baud", pa.baud, "Line speed (default 115200 glove, 9600 tracker)")
      ->check(baud);
  CalibrateArgs ca;
  auto* calibrate_cmd = devices_cmd->add_subcommand(
      "calibrate", "Record a glove's sensor ranges and write a calibration file");
  calibrate_cmd->add_option("port", ca.port, "Serial port of the glove")->required();
  calibrate_cmd->add_option("-o,--output", ca.output, "Calibration file to write")->required();
  calibrate_cmd
      ->add_option("--seconds", ca.seconds, "How long to record, at most 1e6 s (default 10)")
      ->check(session);
  calibrate_cmd->add_option("--hand", ca.hand, "right or left")
      ->check(CLI::IsMember({"right", "left"}));
  calibrate_cmd->add_option("--baud", ca.baud, "Line speed (default 115200)")->check(baud);

  std::string grasp_file;
  auto* grasp_cmd = app.add_subcommand(
      "grasp", "Force closure, epsilon and volume of a grasp: JSON in, one line of JSON out");
  grasp_cmd->add_option("file", grasp_file, "Grasp file (JSON, docs/grasp.md), or - for stdin")
      ->required();

  sweep::add_sweep_commands(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kOk : kBadInput;  // --help is a CLI::CallForHelp, exit code 0
  }
  ra.progress = !no_progress;
  try {
    if (const auto code = sweep::dispatch_sweep()) return *code;
    if (run_cmd->parsed()) return run(ra);
    if (view_cmd->parsed()) return view(va);
    if (validate_cmd->parsed()) return validate(validate_files, validate_sets);
    if (graph_cmd->parsed()) return graph(graph_file, graph_out);
    if (list_cmd->parsed()) return list(list_names);
    if (emulate_cmd->parsed()) return emulate(ea);
    if (probe_cmd->parsed()) return devices_probe(pa);
    if (calibrate_cmd->parsed()) return devices_calibrate(ca);
    if (diff_cmd->parsed()) return trace_diff(diff_a, diff_b);
    if (grasp_cmd->parsed()) return grasp(grasp_file);
    if (plot_cmd->parsed()) {
      pl.ports = comma_list(plot_ports);
      return plot(pl);
    }
    if (export_cmd->parsed()) {
      xa.ports = comma_list(export_ports);
      return trace_export(xa);
    }
  } catch (const SpecError& e) {
    std::fprintf(stderr, "tactus: error: %s\n", e.what());
    return kBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tactus: run-time fault: %s\n", e.what());
    return kFault;
  }
  return kOk;
}
