// `tactus run --profile`: wall time spent in each instance's calls (initialize excluded), printed
// after the run. Like the pacer it only watches: it reads the clock around each call and never
// changes a result.
#pragma once

#include <chrono>
#include <cstdint>
#include <vector>

#include "components/kernel/executor.h"

namespace tactus::cli {

class Profiler final : public CallHooks {
 public:
  explicit Profiler(size_t instances) : ns_(instances, 0) {}
  // Calls before this (initialisation, checkpoint loading) are not counted.
  void start() { counting_ = true; }
  void enter(int instance) override;
  void leave(int instance) override;
  // The table: per instance its activations, total time, time per activation and share of
  // `wall_s`, busiest first, then what the kernel and everything else took.
  void print(const System& sys, const Executor& ex, double wall_s) const;

 private:
  using Clock = std::chrono::steady_clock;
  std::vector<int64_t> ns_;
  Clock::time_point entered_;
  bool counting_ = false;
};

}  // namespace tactus::cli
