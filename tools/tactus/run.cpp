// `tactus run`: elaborate, run, check expectations, print and write the summary.
#include <cstdio>
#include <filesystem>
#include <optional>

#include "components/kernel/executor.h"
#include "components/kernel/file_roles.h"
#include "components/kernel/output_file.h"
#include "tools/app/registry.h"
#include "tools/tactus/commands.h"
#include "tools/tactus/json.h"
#include "tools/tactus/pacer.h"
#include "tools/tactus/profile.h"

#ifndef TACTUS_PROFILE
#define TACTUS_PROFILE "unknown"
#endif

namespace tactus::cli {

const Registry& registry() {
  static const Registry reg = app::make_registry();
  return reg;
}

namespace {

// Applies `fn` to the instance named before '=' in "INSTANCE=VALUE", with the value.
template <class F>
void for_instance(Schedule& s, const std::string& arg, const char* flag, const char* value, F fn) {
  const auto eq = arg.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == arg.size())
    throw SpecError(std::string(flag) + ": expected INSTANCE=" + value + ", got '" + arg + "'");
  const std::string name = arg.substr(0, eq);
  for (auto& in : s.instances)
    if (in.name == name) return fn(in, arg.substr(eq + 1));
  throw SpecError(std::string(flag) + ": no instance named '" + name + "' in " + s.file);
}

}  // namespace

System load_system(const std::string& file, const Overrides& o) {
  std::vector<Override> sets;
  for (const auto& arg : o.sets) sets.push_back(parse_override(arg));
  Schedule s = load_schedule(file, sets);
  if (o.seed) s.seed = *o.seed;
  for (const auto& j : o.journals)
    for_instance(s, j, "--journal", "FILE", [](InstanceSpec& in, const std::string& v) {
      in.journal = std::filesystem::absolute(v).string();
    });
  for (const auto& i : o.impls)
    for_instance(s, i, "--impl", "IMPL", [](InstanceSpec& in, const std::string& v) {
      in.impl = v;
      in.impl_loc = SourceLoc{"--impl " + in.name + "=" + v, 0, 0};
    });
  if (o.frames) viz::add_frames(s, *o.frames, app::scene_loaders());
  s.measures.insert(s.measures.end(), o.measures.begin(), o.measures.end());
  System sys = elaborate(std::move(s), registry());
  check_file_overrides_applied();
  return sys;
}

std::string hex(uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

Time parse_until(const std::string& text, Duration end) {
  if (text.empty()) return Time{end.ns};
  Time t;
  try {
    t = Time{parse_duration(text).ns};
  } catch (const std::invalid_argument& e) {
    throw SpecError(std::string("--until: ") + e.what());
  }
  if (t > Time{end.ns})
    throw SpecError("--until " + text + " is past the end of the run (" + format_duration(end) +
                    "); raise run.duration in the schedule");
  return t;
}

namespace {

// "measure NAME (STAT of PORT:FIELD during [A, B]) = V", or "= no samples".
std::string describe(const MeasureSpec& m, Duration run, const MeasureResult& r) {
  const Time to = m.windowed ? m.to : Time{run.ns};
  return "measure " + r.name + " (" + r.stat + " of " + m.port.str() +
         (m.field.empty() ? "" : ":" + m.field) + " during [" + format_time(m.from) + ", " +
         format_time(to) + "]) = " + (r.samples > 0 ? format_number(r.value) : "no samples");
}

}  // namespace

int report_run(const System& sys, const Executor& ex, const RunEnd& end,
               const std::vector<ExpectResult>& results, bool quiet) {
  const double sim_s = (ex.reached() - Time{}).to_seconds();
  bool all_passed = true;
  for (const auto& r : results) all_passed = all_passed && r.passed;
  if (!quiet) {
    std::printf("tactus: %s: %s simulated in %.3f s wall (%.1fx real time), %llu instants%s\n",
                sys.schedule.file.c_str(), format_time(ex.reached()).c_str(), end.wall_s,
                end.wall_s > 0 ? sim_s / end.wall_s : 0.0,
                static_cast<unsigned long long>(ex.instants()),
                end.finished ? "" : " — interrupted");
    if (end.overruns > 0)
      std::printf("  real time: %lld overruns, worst %.3f ms late\n",
                  static_cast<long long>(end.overruns), end.max_lateness_s * 1e3);
    for (const auto& in : sys.instances)
      for (const std::string& line : in.component->report())
        std::printf("  %s: %s\n", in.name.c_str(), line.c_str());
    if (!end.complete && !sys.schedule.expects.empty())
      std::printf("  expectations not checked: the run stopped before %s\n",
                  format_duration(sys.schedule.duration).c_str());
    for (const auto& r : results)
      std::printf("  expect %-4s %s: %s\n", r.passed ? "ok" : "FAIL", r.name.c_str(),
                  r.detail.c_str());
    if (end.complete) {
      const std::vector<MeasureResult> measures = ex.measures();  // in the schedule's order
      for (size_t i = 0; i < measures.size(); ++i)
        std::printf("  %s\n",
                    describe(sys.schedule.measures[i], sys.schedule.duration, measures[i]).c_str());
    }
    for (const auto& f : ex.output_files()) std::printf("  wrote %s\n", f.c_str());
  }
  std::printf("digest %s\n", hex(ex.digest()).c_str());
  return all_passed ? kOk : kFailed;
}

std::string summary_json(const System& sys, const Executor& ex, double wall_s, int64_t overruns,
                         const std::vector<ExpectResult>& results, bool complete, int signal) {
  const double sim_s = ex.reached().to_seconds();
  Json j;
  j.begin_object();
  j.key("schedule").value(sys.schedule.file);
  j.key("seed").value(sys.schedule.seed);
  j.key("overrides").begin_array();
  for (const auto& o : sys.schedule.overrides) j.value(o);
  j.end_array();
  j.key("profile").value(TACTUS_PROFILE);
  j.key("digest").value(hex(ex.digest()));
  j.key("complete").value(complete);
  j.key("interrupted").value(signal != 0);
  if (signal != 0) j.key("signal").value(signal_name(signal));
  j.key("sim_time_s").value(sim_s);
  j.key("instants").value(ex.instants());
  j.key("wall_time_s").value(wall_s);
  j.key("realtime_factor").value(wall_s > 0 ? sim_s / wall_s : 0.0);
  j.key("overruns").value(overruns);
  j.key("instances").begin_array();
  for (size_t i = 0; i < sys.instances.size(); ++i) {
    const Instance& in = sys.instances[i];
    j.begin_object();
    j.key("name").value(in.name);
    j.key("impl").value(in.impl);
    j.key("rate").value(in.rate.to_string());
    j.key("activations").value(ex.activations(static_cast<int>(i)));
    j.key("digest").value(hex(ex.instance_digest(static_cast<int>(i))));
    j.end_object();
  }
  j.end_array();
  j.key("events").begin_array();
  for (const auto& e : ex.events()) {
    j.begin_object();
    j.key("t_s").value(e.t.to_seconds());
    j.key("type").value(e.type);
    j.key("source").value(e.source);
    for (const auto& f : e.values) j.key(f.name).value(f.value);
    j.end_object();
  }
  j.end_array();
  j.key("expectations").begin_array();
  for (const auto& r : results) {
    j.begin_object();
    j.key("name").value(r.name);
    j.key("kind").value(r.kind);
    j.key("passed").value(r.passed);
    j.key("detail").value(r.detail);
    j.key("where").value(r.loc.str());
    j.end_object();
  }
  j.end_array();
  j.key("measures").begin_array();
  if (complete)
    for (const auto& m : ex.measures()) {
      j.begin_object();
      j.key("name").value(m.name);
      j.key("stat").value(m.stat);
      j.key("value").value(m.value);  // null when there were no samples (NaN)
      j.key("samples").value(m.samples);
      j.key("where").value(m.loc.str());
      j.end_object();
    }
  j.end_array();
  j.end_object();
  return j.str();
}

int run(const RunArgs& a) {
  // From here a signal stops the run at the next instant, with every file whole.
  install_interrupt_handler();
  if (!a.video.empty() && std::filesystem::is_directory(a.video))
    throw SpecError(SourceLoc{a.video},
                    "--video: this is a directory; give the video file to write, e.g. out/run.mp4");
  Overrides o{a.seed, a.journals, a.impls, {}, a.sets};
  if (!a.frames.empty() || !a.video.empty())
    o.frames =
        viz::FramesRequest{a.frames, a.video, a.backend, a.fps,
                           a.size.empty() ? std::nullopt : std::optional(viz::parse_size(a.size))};
  else
    for (const auto& [flag, given] : {std::pair{"--fps", a.fps.has_value()},
                                      {"--size", !a.size.empty()},
                                      {"--backend", !a.backend.empty()}})
      if (given) throw SpecError(std::string(flag) + " needs --frames DIR or --video FILE");
  System sys = load_system(a.schedule, o);
  const Time end{sys.schedule.duration.ns};
  const Time until = parse_until(a.until, sys.schedule.duration);
  std::optional<Checkpoint> resume;
  if (!a.resume.empty()) {
    resume = read_checkpoint(a.resume);
    check_checkpoint(sys, *resume, a.resume, TACTUS_PROFILE);  // before any output is opened
    if (until < Time{resume->reached_ns})
      throw SpecError(SourceLoc{a.resume}, "the checkpoint is at " +
                                               format_time(Time{resume->reached_ns}) +
                                               ", after --until " + format_time(until) +
                                               ": give a later --until, or none");
  }
  ExecOptions opts;
  opts.trace_file = a.trace;
  opts.profile = TACTUS_PROFILE;
  // No output onto an input or onto another output; checked before anything is written.
  std::vector<FileRole> inputs = files_read(sys), outputs = files_written(sys, opts);
  if (!a.resume.empty()) inputs.push_back({a.resume, "the checkpoint being resumed (--resume)"});
  for (const auto& [path, role] : {std::pair{&a.summary, "the summary (--summary)"},
                                   {&a.checkpoint, "the checkpoint (--checkpoint)"},
                                   {&a.video, "the video (--video)"}})
    if (!path->empty()) outputs.push_back({*path, role});
  refuse_clobbering(inputs, outputs);
  // Created now, so that an unwritable path stops the run before it starts; written at the end.
  std::optional<OutputFile> summary, checkpoint;
  if (!a.summary.empty()) summary.emplace(a.summary, OutputFile::Mode::kWhole, "summary");
  if (!a.checkpoint.empty())
    checkpoint.emplace(a.checkpoint, OutputFile::Mode::kWhole, "checkpoint");
  Profiler profiler(sys.instances.size());
  if (a.profile) opts.calls = &profiler;
  Executor ex(sys, opts);
  ex.initialize();
  if (resume) ex.load_checkpoint(*resume, a.resume);
  profiler.start();
  // The pacer's clock starts after initialisation (device opening) and checkpoint loading.
  Pacer pacer(a.realtime || sys.schedule.realtime, a.progress && !a.quiet, ex.reached(), until);
  ex.set_hooks(&pacer);
  bool finished;
  try {
    finished = ex.run_until(until);
  } catch (const std::exception& e) {
    ex.abort(e.what());
    throw;
  }
  pacer.finish_progress();
  const bool complete = finished && until == end;
  const int signal = finished ? 0 : interrupt_signal();
  try {
    // Observers flush here (the last frames, the video), also when a signal stopped the run.
    ex.close_files(signal != 0 ? std::string("interrupted by ") + signal_name(signal) : "");
  } catch (const std::exception& e) {
    ex.abort(e.what());
    throw;
  }
  if (checkpoint) write_checkpoint(*checkpoint, ex.checkpoint());
  std::vector<ExpectResult> results;
  if (complete) results = ex.expectations();
  if (summary) {
    summary->append(
        summary_json(sys, ex, pacer.wall_s(), pacer.overruns(), results, complete, signal) + "\n");
    summary->close();
  }

  if (a.profile) profiler.print(sys, ex, pacer.wall_s());
  const int code = report_run(
      sys, ex, {finished, complete, pacer.wall_s(), pacer.overruns(), pacer.max_lateness_s()},
      results, a.quiet);
  if (signal == 0) return code;
  std::fprintf(stderr, "tactus: interrupted by %s at t = %s; the files written are whole\n",
               signal_name(signal), format_time(ex.reached()).c_str());
  return 128 + signal;
}

}  // namespace tactus::cli
