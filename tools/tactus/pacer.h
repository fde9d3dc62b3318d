// Run hooks of the command line: real-time pacing, progress lines and Ctrl-C. With hw/ (device
// time stamps and timeouts) and the window's pacing (view.cpp) the only place that reads the
// wall clock; it sleeps and counts, and never changes a result.
#pragma once

#include <chrono>
#include <cstdint>

#include "components/kernel/executor.h"

namespace tactus::cli {

class Pacer final : public RunHooks {
 public:
  // `realtime`: sleep so that simulated time does not run ahead of the wall clock.
  // `progress`: print a progress line to stderr about once a second (TTY) or every 10 s.
  Pacer(bool realtime, bool progress, Time start, Time end);
  bool before_instant(Time now) override;
  // Instants that started later than 1 ms behind their wall-clock time (real time only).
  int64_t overruns() const { return overruns_; }
  double max_lateness_s() const { return max_lateness_s_; }
  double wall_s() const;
  void finish_progress() const;

 private:
  using Clock = std::chrono::steady_clock;
  bool realtime_, progress_, tty_;
  Time start_, end_;
  Clock::time_point wall0_, next_report_;
  int64_t overruns_ = 0;
  double max_lateness_s_ = 0;
};

// Installs a SIGINT/SIGTERM handler that asks running pacers (and `tactus emulate`) to stop
// before their next instant; the same signal a second time ends the process at once.
void install_interrupt_handler();
// True once SIGINT or SIGTERM arrived.
bool interrupted();
// The signal that arrived (SIGINT or SIGTERM), or 0.
int interrupt_signal();
// "SIGINT", "SIGTERM".
const char* signal_name(int sig);

}  // namespace tactus::cli
