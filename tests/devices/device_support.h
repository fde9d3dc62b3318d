// Helpers for the device tests that run schedules against emulators over real ptys.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "kernel/trace.h"
#include "kernel/value.h"
#include "support/run_helpers.h"

namespace tactus::test {

// One traced port: its value at every instant it was recorded.
struct Series {
  std::vector<Time> t;
  std::vector<std::vector<uint8_t>> bytes;
  template <class T>
  T at(size_t i) const {
    T v{};
    ByteReader r(bytes[i]);
    type_of<T>().decode(r, &v);
    return v;
  }
};

struct TraceData {
  std::map<std::string, Series> ports;  // by "instance.port"
  std::optional<std::string> fault;     // how the run ended, if by a fault
  bool finished = false;                // the footer of a completed run is there
};
TraceData read_trace(const std::string& path);

// How a run ended, for tests that expect device faults.
struct Ended {
  RunResult result;
  std::string fault;  // the RunError's message, "" if the run completed
};
// Like run_system, but a RunError aborts the run the way `tactus run` does (trace and
// journals get their fault record) and is returned instead of thrown. With `realtime`, each
// instant waits for its wall-clock time, as `tactus run --realtime` does (streaming devices).
Ended run_to_end(System& sys, const std::string& trace_file, bool realtime = false);

}  // namespace tactus::test
