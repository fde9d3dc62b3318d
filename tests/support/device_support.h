// Helpers for the device tests that run schedules against emulators over real ptys.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "components/kernel/trace.h"
#include "components/kernel/value.h"
#include "components/physics/types.h"
#include "tests/support/run_helpers.h"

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

// A schedule of the source tree run to its end with every port traced, as the schedule tests
// read it: the run's result and its trace.
struct TracedRun {
  RunResult result;
  TraceData trace;
};
TracedRun run_traced(const std::string& rel_path, const std::string& trace_name);

// An event's field by name; fails the test (and gives NaN) if the event has none.
double event_field(const Event& e, const std::string& name);
// The index of the first sample of `s` at or after `t`; fails the test (and gives 0) if none.
size_t first_at(const Series& s, Time t);

// What a release at `t` should do, from a trace with hand.v_m_s, hand.w_rad_s and hand.wrist:
// the hand's velocity at the object's centre, v_wrist + w × (p − p_wrist), its angular
// velocity, and the object's state one 5 ms physics step later (the first after the release).
struct Release {
  std::array<double, 3> v_hand_m_s, w_hand_rad_s;
  physics::BodyState after;
};
Release release_at(const TraceData& trace, const std::string& object_port, Time t);

// How a run ended, for tests that expect device faults.
struct Ended {
  RunResult result;
  std::string fault;  // the RunError's message, "" if the run completed
};
// Like run_system, but a RunError aborts the run the way `tactus run` does (trace and
// journals get their fault record) and is returned instead of thrown. As fast as possible: an
// emulator the run starts follows the run's time, streaming included (hw/line_link.h).
Ended run_to_end(System& sys, const std::string& trace_file);

}  // namespace tactus::test
