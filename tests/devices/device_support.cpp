#include "devices/device_support.h"

#include <chrono>
#include <thread>

#include "kernel/executor.h"

namespace tactus::test {

TraceData read_trace(const std::string& path) {
  TraceReader r(path);
  TraceData d;
  TraceInstant in;
  while (r.next(in))
    for (auto& [port, bytes] : in.values) {
      Series& s = d.ports[r.header().ports[port].name];
      s.t.push_back(in.t);
      s.bytes.push_back(std::move(bytes));
    }
  d.fault = r.fault();
  d.finished = r.footer().has_value();
  return d;
}

namespace {

// Sleeps until each instant's wall-clock time.
class WallClock final : public RunHooks {
 public:
  bool before_instant(Time now) override {
    std::this_thread::sleep_until(start_ + std::chrono::nanoseconds(now.ns));
    return true;
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace

Ended run_to_end(System& sys, const std::string& trace_file, bool realtime) {
  WallClock wall;
  ExecOptions opts;
  opts.trace_file = trace_file;
  opts.profile = "test";
  if (realtime) opts.hooks = &wall;
  Executor ex(sys, opts);
  Ended e;
  try {
    ex.initialize();
    ex.run_until(Time{sys.schedule.duration.ns});
    ex.close_files();
    e.result.expects = ex.expectations();
  } catch (const RunError& err) {
    e.fault = err.what();
    ex.abort(e.fault);
  }
  e.result.digest = ex.digest();
  e.result.instants = ex.instants();
  return e;
}

}  // namespace tactus::test
