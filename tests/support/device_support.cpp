#include "tests/support/device_support.h"

#include <gtest/gtest.h>

#include <cmath>

#include "components/devices/types.h"
#include "components/kernel/executor.h"

namespace tactus::test {

TracedRun run_traced(const std::string& rel_path, const std::string& trace_name) {
  const std::string file = source_path(rel_path), trace = temp_path(trace_name);
  System sys = make_system(file_text(file), file);
  TracedRun out;
  out.result = run_system(sys, trace);
  out.trace = read_trace(trace);
  return out;
}

double event_field(const Event& e, const std::string& name) {
  for (const Field& f : e.values)
    if (f.name == name) return f.value;
  ADD_FAILURE() << "event " << e.type << " has no field " << name;
  return NAN;
}

size_t first_at(const Series& s, Time t) {
  for (size_t k = 0; k < s.t.size(); ++k)
    if (s.t[k] >= t) return k;
  ADD_FAILURE() << "no sample at " << t.ns;
  return 0;
}

Release release_at(const TraceData& trace, const std::string& object_port, Time t) {
  const Series& v = trace.ports.at("hand.v_m_s");
  const Series& w = trace.ports.at("hand.w_rad_s");
  const Series& wrist = trace.ports.at("hand.wrist");
  const Series& body = trace.ports.at(object_port);
  const auto vh = v.at<std::array<double, 3>>(first_at(v, t));
  const auto wh = w.at<std::array<double, 3>>(first_at(w, t));
  const auto pw = wrist.at<devices::Pose>(first_at(wrist, t)).p_m;
  const auto before = body.at<physics::BodyState>(first_at(body, t));
  std::array<double, 3> d{};
  for (size_t k = 0; k < 3; ++k) d[k] = before.p_m[k] - pw[k];
  Release r;
  r.v_hand_m_s = {vh[0] + wh[1] * d[2] - wh[2] * d[1], vh[1] + wh[2] * d[0] - wh[0] * d[2],
                  vh[2] + wh[0] * d[1] - wh[1] * d[0]};
  r.w_hand_rad_s = wh;
  r.after = body.at<physics::BodyState>(first_at(body, t + Duration::millis(5)));
  return r;
}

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

Ended run_to_end(System& sys, const std::string& trace_file) {
  ExecOptions opts;
  opts.trace_file = trace_file;
  opts.profile = "test";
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
