#include "tools/tactus/pacer.h"

#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <thread>

namespace tactus::cli {
namespace {
volatile std::sig_atomic_t g_signal = 0;
void on_signal(int sig) {
  g_signal = sig;
}
}  // namespace

void install_interrupt_handler() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;  // the same signal again ends the process at once
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool interrupted() {
  return g_signal != 0;
}

int interrupt_signal() {
  return g_signal;
}

const char* signal_name(int sig) {
  return sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "a signal";
}

Pacer::Pacer(bool realtime, bool progress, Time start, Time end)
    : realtime_(realtime),
      progress_(progress),
      tty_(isatty(STDERR_FILENO) == 1),
      start_(start),
      end_(end),
      wall0_(Clock::now()),
      next_report_(wall0_ + std::chrono::seconds(tty_ ? 1 : 10)) {}

double Pacer::wall_s() const {
  return std::chrono::duration<double>(Clock::now() - wall0_).count();
}

bool Pacer::before_instant(Time now) {
  if (g_signal != 0) return false;
  const auto due = wall0_ + std::chrono::nanoseconds((now - start_).ns);
  if (realtime_) {
    const auto t = Clock::now();
    if (t < due) {
      std::this_thread::sleep_until(due);
    } else {
      const double late = std::chrono::duration<double>(t - due).count();
      if (late > 1e-3) ++overruns_;
      if (late > max_lateness_s_) max_lateness_s_ = late;
    }
  }
  if (progress_) {
    const auto t = Clock::now();
    if (t >= next_report_) {
      const double sim = (now - start_).to_seconds(), total = (end_ - start_).to_seconds();
      const double wall = std::chrono::duration<double>(t - wall0_).count();
      std::fprintf(stderr, "%s  t = %.3f s of %.3f s (%.0f%%), %.1fx real time%s", tty_ ? "\r" : "",
                   now.to_seconds(), end_.to_seconds(), 100.0 * sim / total,
                   wall > 0 ? sim / wall : 0.0, tty_ ? "   " : "\n");
      std::fflush(stderr);
      next_report_ = t + std::chrono::seconds(tty_ ? 1 : 10);
    }
  }
  return true;
}

void Pacer::finish_progress() const {
  if (progress_ && tty_ && Clock::now() > wall0_ + std::chrono::seconds(1))
    std::fprintf(stderr, "\r%60s\r", "");
}

}  // namespace tactus::cli
