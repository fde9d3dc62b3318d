#include "tools/tactus/profile.h"

#include <algorithm>
#include <cstdio>
#include <numeric>

namespace tactus::cli {

void Profiler::enter(int) {
  entered_ = Clock::now();
}

void Profiler::leave(int instance) {
  if (counting_)
    ns_[static_cast<size_t>(instance)] +=
        std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - entered_).count();
}

void Profiler::print(const System& sys, const Executor& ex, double wall_s) const {
  std::vector<size_t> order(ns_.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return ns_[a] > ns_[b]; });
  const double wall_ms = wall_s * 1e3;
  const auto share = [&](double ms) { return wall_ms > 0 ? 100 * ms / wall_ms : 0.0; };
  std::printf("profile: wall time per instance over %.3f s wall (initialisation excluded)\n",
              wall_s);
  std::printf("  %-16s %-22s %11s %10s %14s %7s\n", "instance", "impl", "activations", "total ms",
              "us/activation", "share");
  double counted_ms = 0;
  for (size_t i : order) {
    const auto& in = sys.instances[i];
    const int64_t n = ex.activations(static_cast<int>(i));
    const double ms = static_cast<double>(ns_[i]) * 1e-6;
    counted_ms += ms;
    std::printf("  %-16s %-22s %11lld %10.1f %14.2f %6.1f%%\n", in.name.c_str(), in.impl.c_str(),
                static_cast<long long>(n), ms, n > 0 ? ms * 1e3 / static_cast<double>(n) : 0.0,
                share(ms));
  }
  std::printf("  %-39s %11s %10.1f %14s %6.1f%%\n", "kernel, trace, digests, pacing", "",
              std::max(0.0, wall_ms - counted_ms), "", share(std::max(0.0, wall_ms - counted_ms)));
}

}  // namespace tactus::cli
