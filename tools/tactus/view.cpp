// `tactus view`: a schedule run in a window, paced to the wall clock, the viewpoint under the
// mouse (docs/rendering.md, "The window").
//
// The run is the one `tactus run` makes: the renderer only observes, and pacing only chooses
// how far to run before each displayed frame, so the results do not depend on the display.
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "tools/tactus/commands.h"
#include "components/kernel/executor.h"
#include "tools/tactus/pacer.h"
#include "viz/frames.h"
#include "viz/orbit.h"
#include "viz/png.h"
#include "viz/window.h"

#ifndef TACTUS_PROFILE
#define TACTUS_PROFILE "unknown"
#endif

namespace tactus::cli {

namespace {

using Clock = std::chrono::steady_clock;

constexpr double kFrameInterval_s = 1.0 / 60;  // at most 60 frames a second
constexpr double kTitleInterval_s = 0.5;       // real-time factor measured over this
constexpr Duration kMaxStep{100'000'000};      // simulated time per frame at most: 0.1 s

double seconds_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// One run of the schedule: the elaborated system, its executor, and the renderer it shows.
struct Session {
  System sys;
  std::unique_ptr<Executor> ex;
  viz::Frames* frames = nullptr;
  int frames_instance = -1;
  std::vector<viz::HandSkin> skins;  // the window's copies of the renderer's
  bool files_closed = false;

  Time end() const { return Time{sys.schedule.duration.ns}; }
  // Runs up to `t` (at most the end); false if Ctrl-C stopped it. A fault aborts the files.
  bool advance(Time t, RunHooks& hooks) {
    ex->set_hooks(&hooks);
    try {
      return ex->run_until(std::min(t, end()));
    } catch (const std::exception& e) {
      ex->abort(e.what());
      files_closed = true;
      throw;
    }
  }
  // The time just after the renderer's next activation (or the end): one displayed frame on.
  Time next_frame() const {
    const Rate& rate = sys.instances[static_cast<size_t>(frames_instance)].rate;
    return std::min(rate.activation(ex->activations(frames_instance)) + Duration{1}, end());
  }
  bool at_end() const { return ex->reached() >= end(); }
  // Ends the files: complete at the end, else marked as stopped by `why`.
  void close_files(const char* why) {
    if (files_closed) return;
    if (at_end())
      ex->close_files();
    else
      ex->abort(why);
    files_closed = true;
  }
};

// Elaborates the schedule with the renderer wired for a window (no files written).
std::unique_ptr<Session> load(const ViewArgs& a) {
  auto s = std::make_unique<Session>();
  s->sys = load_system(a.schedule, Overrides{a.seed, {}, a.impls, viz::FramesRequest{}, a.sets});
  for (size_t i = 0; i < s->sys.instances.size(); ++i)
    if (auto* f = dynamic_cast<viz::Frames*>(s->sys.instances[i].component.get())) {
      s->frames = f;
      s->frames_instance = static_cast<int>(i);
      s->skins = f->skins();
      break;
    }
  if (s->frames == nullptr) throw SpecError("tactus view: " + a.schedule + " has nothing to draw");
  return s;
}

// Creates the executor and initialises the components (devices open here).
void begin(Session& s) {
  ExecOptions opts;
  opts.profile = TACTUS_PROFILE;
  s.ex = std::make_unique<Executor>(s.sys, opts);
  s.ex->initialize();
}

// The user's requests, gathered while the window's events are processed.
struct Controls final : viz::WindowEvents {
  Controls(const viz::Camera& c, const viz::Overlays& o) : mouse(c), overlays(o) {}
  viz::MouseCamera mouse;
  viz::Overlays overlays;
  int height_px = 1;
  bool paused = false, restart = false, save_frame = false, quit = false;
  int steps = 0;

  void mouse_button(viz::MouseButton b, bool down, bool shift, double x, double y) override {
    if (!down) return mouse.release();
    const bool pan = b != viz::MouseButton::kLeft || shift;
    mouse.press(pan ? viz::Drag::kPan : viz::Drag::kOrbit, x, y);
  }
  void cursor(double x, double y) override { mouse.move(x, y, height_px); }
  void scroll(double wheel_steps) override { mouse.scroll(wheel_steps); }
  void key(int k, bool repeat) override {
    if (k == 'N' || k == viz::kKeyRight) ++steps;
    if (repeat) return;
    if (k == ' ') paused = !paused;
    if (k == 'R') restart = true;
    if (k == 'S') save_frame = true;
    if (k == 'Q' || k == viz::kKeyEscape) quit = true;
    if (k == 'C') overlays.contacts = overlays.normals = !(overlays.contacts || overlays.normals);
    if (k == 'V') overlays.vibration = !overlays.vibration;
    if (k == 'T') overlays.time = !overlays.time;
    if (k == 'G') overlays.grasps = !overlays.grasps;
  }
};

// The first tactus-view-NNN.png that does not exist yet in the current directory.
std::string next_screenshot_name() {
  for (int n = 0;; ++n) {
    char name[32];
    std::snprintf(name, sizeof name, "tactus-view-%03d.png", n);
    if (!std::filesystem::exists(name)) return std::filesystem::absolute(name).string();
  }
}

void save(viz::Window& w, const std::string& path) {
  viz::write_png_rgba_bottom_up(path, w.read_rgba(), w.width_px(), w.height_px());
}

// Draws the renderer's latest frame from `camera` into the window's back buffer.
void draw(viz::Window& w, Session& s, const viz::Camera& camera, const viz::Overlays& o) {
  w.make_current();
  viz::render_frame(w.gl(), s.frames->drawer(), camera, w.width_px(), w.height_px(),
                    s.frames->latest(), o, s.skins);
}

std::string title(const ViewArgs& a, const Session& s, const char* state) {
  return "tactus view — " + a.schedule + " — t = " + format_time(s.frames->latest().t) + " — " +
         state;
}

std::array<int64_t, 2> window_size(const ViewArgs& a) {
  return a.size.empty() ? std::array<int64_t, 2>{1280, 720} : viz::parse_size(a.size);
}

// --screenshot FILE: run unpaced to --until, draw that frame once, save it.
int screenshot(const ViewArgs& a) {
  auto s = load(a);
  const Time until = parse_until(a.until, s->sys.schedule.duration);
  const auto size = window_size(a);
  viz::Window w("tactus view — " + a.schedule, static_cast<int>(size[0]), static_cast<int>(size[1]),
                nullptr);
  begin(*s);
  Pacer hooks(false, false, s->ex->reached(), until);
  install_interrupt_handler();
  const bool finished = s->advance(until, hooks);
  if (finished) {
    draw(w, *s, s->frames->camera_at(s->frames->latest()), s->frames->overlays());
    save(w, a.screenshot);
    std::printf("tactus: screenshot at t = %s: %s\n", format_time(s->frames->latest().t).c_str(),
                a.screenshot.c_str());
  }
  s->close_files("interrupted");
  const bool complete = finished && s->at_end();
  return report_run(s->sys, *s->ex, {finished, complete, hooks.wall_s()},
                    complete ? s->ex->expectations() : std::vector<ExpectResult>{}, false);
}

}  // namespace

int view(const ViewArgs& a) {
  if (!a.screenshot.empty()) return screenshot(a);
  auto s = load(a);
  const auto size = window_size(a);
  Controls controls(s->frames->camera_at(s->frames->latest()), s->frames->overlays());
  viz::Window w("tactus view — " + a.schedule, static_cast<int>(size[0]), static_cast<int>(size[1]),
                &controls);
  begin(*s);
  install_interrupt_handler();
  auto hooks = std::make_unique<Pacer>(false, false, s->ex->reached(), s->end());
  viz::Camera followed = s->frames->camera_at(s->frames->latest());  // the schedule's camera
  bool stopped = false;                                              // by Ctrl-C
  double running_wall_s = 0;
  // While running, the run is advanced to anchor_sim + the wall time since anchor_wall. The
  // real-time factor in the title is measured from (title_sim, title_wall).
  Clock::time_point anchor_wall = Clock::now(), title_wall = anchor_wall, last_frame = anchor_wall,
                    tick = anchor_wall;
  Time anchor_sim = s->ex->reached(), title_sim = anchor_sim;
  std::string rtf = "running";
  while (!w.should_close() && !controls.quit && !stopped) {
    const bool was_running = !controls.paused && !s->at_end();
    w.poll(was_running ? std::max(0.0, kFrameInterval_s - seconds_between(last_frame, Clock::now()))
                       : kTitleInterval_s);
    controls.height_px = w.height_px();
    const bool restart = std::exchange(controls.restart, false);
    if (restart) {
      s->close_files("restarted");
      s.reset();  // first: the old run's devices close before the new run opens them
      s = load(a);
      begin(*s);
      hooks = std::make_unique<Pacer>(false, false, s->ex->reached(), s->end());
      running_wall_s = 0;
    }
    const auto now = Clock::now();
    if (was_running) running_wall_s += seconds_between(tick, now);
    tick = now;
    const bool running = !controls.paused && !s->at_end();
    if (!running || !was_running || restart) {  // paused, finished, resumed: pacing starts again
      anchor_sim = title_sim = s->ex->reached();
      anchor_wall = title_wall = now;
      rtf = "running";
    }
    if (controls.paused)
      for (; controls.steps > 0 && !s->at_end() && !stopped; --controls.steps)
        stopped = !s->advance(s->next_frame(), *hooks);
    controls.steps = 0;
    if (running) {
      Time to =
          anchor_sim + Duration{static_cast<int64_t>(seconds_between(anchor_wall, now) * 1e9)};
      if (to - s->ex->reached() > kMaxStep) {  // slower than real time: lag, never catch up
        to = s->ex->reached() + kMaxStep;
        anchor_sim = to;
        anchor_wall = now;
      }
      stopped = !s->advance(to, *hooks);
    }
    if (s->at_end()) s->close_files("");
    // The schedule's camera may follow a body: the user's camera moves with it.
    const viz::Camera scheduled = s->frames->camera_at(s->frames->latest());
    controls.mouse.set_camera(viz::translate(
        controls.mouse.camera(),
        {scheduled.target_m[0] - followed.target_m[0], scheduled.target_m[1] - followed.target_m[1],
         scheduled.target_m[2] - followed.target_m[2]}));
    followed = scheduled;
    draw(w, *s, controls.mouse.camera(), controls.overlays);
    if (std::exchange(controls.save_frame, false)) {
      const std::string path = next_screenshot_name();
      save(w, path);
      std::printf("tactus: screenshot at t = %s: %s\n", format_time(s->frames->latest().t).c_str(),
                  path.c_str());
      std::fflush(stdout);
    }
    w.swap();
    last_frame = Clock::now();
    if (running && seconds_between(title_wall, last_frame) >= kTitleInterval_s) {
      char text[48];
      std::snprintf(
          text, sizeof text, "%.2fx real time",
          (s->ex->reached() - title_sim).to_seconds() / seconds_between(title_wall, last_frame));
      rtf = text;
      title_sim = s->ex->reached();
      title_wall = last_frame;
    }
    w.set_title(title(a, *s, s->at_end() ? "finished" : controls.paused ? "paused" : rtf.c_str()));
    stopped = stopped || interrupted();
  }
  const bool finished = s->at_end();
  s->close_files("the window was closed before the end");
  return report_run(s->sys, *s->ex, {finished, finished, running_wall_s},
                    finished ? s->ex->expectations() : std::vector<ExpectResult>{}, false);
}

}  // namespace tactus::cli
