// Device faults over real ptys: corrupted and dropped bytes, a device that goes silent, is
// unplugged or disconnects, and bad device parameters reported before the run starts.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "components/devices/calibration.h"
#include "components/devices/contracts.h"
#include "hw/serial.h"
#include "tests/support/device_support.h"
#include "tools/app/registry.h"

namespace tactus::test {
namespace {

using devices::Health;

// A user closing and opening the hand, and a glove adapter on an emulator with `emulator`
// settings and `params` (a YAML map body, may be empty). The run steps the emulator with its
// own time, so each fault happens at the same activation and has the same effect on every run,
// however loaded the machine (hw/line_link.h).
std::string glove_run(const std::string& emulator, const std::string& params,
                      const std::string& journal = "") {
  return R"(
run: {duration: 1 s}
instances:
  - name: user
    impl: user.scripted
    rate: 100 Hz
    params:
      keyframes:
        - {at: 0 s, posture: open}
        - {at: 0.4 s, posture: fist}
        - {at: 0.8 s, posture: open}
  - name: glove
    impl: glove.hw.cyberglove
    rate: 100 Hz
)" + (journal.empty() ? "" : "    journal: " + journal + "\n") +
         R"(    params: {port: emulator, emulator: ")" + emulator + "\"" +
         (params.empty() ? "" : ", " + params) + R"(}
connections:
  - user.hand_rad -> glove.hand_rad
)";
}

struct GloveTrace {
  TraceData d;
  const Series& hand() const { return d.ports.at("user.hand_rad"); }
  const Series& raw() const { return d.ports.at("glove.raw_counts"); }
  const Series& time() const { return d.ports.at("glove.sample_time_ns"); }
  Health health(size_t k) const { return d.ports.at("glove.health").at<Health>(k); }
};

GloveTrace run_glove(const std::string& emulator, const std::string& params = "",
                     std::string* fault = nullptr, const std::string& journal = "") {
  const std::string trace = temp_path("run.trace");
  System sys = make_system(glove_run(emulator, params, journal));
  const Ended e = run_to_end(sys, trace);
  if (fault)
    *fault = e.fault;
  else
    EXPECT_EQ(e.fault, "");
  return {read_trace(trace)};
}

// A dropped byte always breaks a record's framing (its length or its terminator), so no
// record the emulator sent is ever delivered changed: each delivered record is the counts of
// the hand the adapter fed with the poll before.
TEST(Faults, DroppedBytesNeverDeliverACorruptGloveRecord) {
  const GloveTrace g = run_glove("drop=0.01 seed=3");
  const devices::GloveCalibration cal(18, devices::Hand::kRight);
  size_t fresh = 0;
  for (size_t k = 1; k < g.raw().t.size(); ++k) {
    if (g.time().at<int64_t>(k) == g.time().at<int64_t>(k - 1)) continue;  // held
    ++fresh;
    EXPECT_EQ(g.raw().at<std::vector<uint8_t>>(k),
              cal.counts(g.hand().at<devices::JointAngles>(k - 1)))
        << "activation " << k << " delivered a record nobody sent";
  }
  const Health h = g.health(g.raw().t.size() - 1);
  EXPECT_GT(h.corrupt, 0u);
  EXPECT_GT(fresh, 50u) << "most records still arrive";
  // The first activation has none: the run's emulator is polled once it has been fed.
  EXPECT_EQ(h.samples, fresh);
}

// Random replaced bytes: rejected records are counted, and the stream recovers at the next
// record (never more than a few activations without a fresh sample).
TEST(Faults, CorruptedBytesResynchroniseWithinARecord) {
  const GloveTrace g = run_glove("corrupt=0.01 seed=5");
  size_t run = 0, longest = 0;
  for (size_t k = 1; k < g.raw().t.size(); ++k) {
    run = g.time().at<int64_t>(k) == g.time().at<int64_t>(k - 1) ? run + 1 : 0;
    longest = std::max(longest, run);
    for (uint8_t v : g.raw().at<std::vector<uint8_t>>(k)) ASSERT_NE(v, 0);
  }
  const Health h = g.health(g.raw().t.size() - 1);
  EXPECT_GT(h.corrupt, 0u);
  EXPECT_LE(longest, 4u);
}

size_t index_at(const Series& s, Time t) {
  size_t k = 0;
  while (k + 1 < s.t.size() && s.t[k + 1] <= t) ++k;
  return k;
}

// Silent from 500 ms: the last record is the one polled at 490 ms and delivered at 500 ms; the
// timeout counts from its arrival, on the run's time (the emulator's clock).
TEST(Faults, SilentGloveHoldsTheLastSampleAndTurnsFaulty) {
  const GloveTrace g = run_glove("silent_at=500ms", "timeout: 20 ms, on_timeout: hold");
  ASSERT_EQ(g.raw().t.size(), 100u);
  const size_t last = index_at(g.raw(), Time{500'000'000}), end = g.raw().t.size() - 1;
  EXPECT_EQ(g.health(last).state, Health::kOk);
  EXPECT_EQ(g.health(last + 1).state, Health::kStale) << "20 ms since the last record";
  EXPECT_EQ(g.health(last + 2).state, Health::kFault) << "30 ms since the last record";
  EXPECT_EQ(g.health(end).state, Health::kFault);
  EXPECT_EQ(g.health(end).timeouts, end - last - 1);
  EXPECT_EQ(g.health(end).samples, last) << "one per activation from the second to 500 ms";
  // Held: the last delivered record stays.
  EXPECT_EQ(g.raw().at<std::vector<uint8_t>>(end), g.raw().at<std::vector<uint8_t>>(last));
  EXPECT_EQ(g.time().at<int64_t>(end), 490'000'000);
}

TEST(Faults, SilentGloveDeliversZerosWhenThePolicySaysZero) {
  const GloveTrace g = run_glove("silent_at=500ms", "timeout: 20 ms, on_timeout: zero");
  const auto last = g.raw().at<std::vector<uint8_t>>(g.raw().t.size() - 1);
  EXPECT_EQ(last, std::vector<uint8_t>(18, 0));
  EXPECT_EQ(g.health(g.raw().t.size() - 1).state, Health::kFault);
}

TEST(Faults, SilentGloveStopsTheRunWithTheTraceAndJournalOnDisk) {
  std::string fault;
  const std::string journal = temp_path("glove.journal");
  const GloveTrace g =
      run_glove("silent_at=500ms", "timeout: 20 ms, on_timeout: stop", &fault, journal);
  EXPECT_EQ(fault,
            "glove 'glove': no sample for 0.03 s (timeout 0.02 s); check power, cable and baud "
            "rate, or set on_timeout: hold");
  ASSERT_TRUE(g.d.fault.has_value());
  EXPECT_EQ(*g.d.fault, "at 0.52 s: " + fault) << "dated by the instant that faulted";
  EXPECT_EQ(g.raw().t.size(), 52u) << "every instant before the fault at 520 ms is there";
  const TraceData j = read_trace(journal);
  ASSERT_TRUE(j.fault.has_value());
  EXPECT_EQ(j.ports.at("raw_counts").t.size(), g.raw().t.size());
}

TEST(Faults, DisconnectEndsTheRunWithTheTraceAndJournalComplete) {
  std::string fault;
  const std::string journal = temp_path("glove.journal");
  const GloveTrace g = run_glove("disconnect_at=300ms", "timeout: 50 ms", &fault, journal);
  EXPECT_TRUE(fault.starts_with("glove 'glove': the line /dev/pts/")) << fault;
  EXPECT_TRUE(
      fault.ends_with(" hung up (the device was disconnected or switched off); reconnect "
                      "the device and run again, or set on_disconnect: hold"))
      << fault;
  ASSERT_TRUE(g.d.fault.has_value());
  EXPECT_EQ(*g.d.fault, "at 0.3 s: " + fault);
  EXPECT_EQ(g.raw().t.size(), 30u) << "every instant before the hang-up at 300 ms is there";
  const TraceData j = read_trace(journal);
  ASSERT_TRUE(j.fault.has_value());
  EXPECT_EQ(j.ports.at("raw_counts").t.size(), g.raw().t.size());
}

TEST(Faults, DisconnectDegradesWhenThePolicySaysHold) {
  const GloveTrace g = run_glove("disconnect_at=300ms", "timeout: 50 ms, on_disconnect: hold");
  ASSERT_EQ(g.raw().t.size(), 100u);
  EXPECT_EQ(g.health(29).state, Health::kOk);
  EXPECT_EQ(g.health(30).state, Health::kFault) << "at 300 ms";
  EXPECT_EQ(g.health(99).state, Health::kFault);
  EXPECT_EQ(g.time().at<int64_t>(99), 290'000'000) << "the last sample, polled at 290 ms, held";
}

// Unplugged at 500 ms: the poll after that activation is answered `e g`, a fault at once.
TEST(Faults, UnpluggedGloveReportsItselfDisconnected) {
  const GloveTrace g = run_glove("unplug_at=500ms", "timeout: 20 ms");
  const auto& status = g.d.ports.at("glove.status");
  const size_t at = index_at(status, Time{500'000'000});
  EXPECT_TRUE(status.at<devices::GloveStatus>(at).connected);
  EXPECT_EQ(g.health(at).state, Health::kOk);
  EXPECT_FALSE(status.at<devices::GloveStatus>(at + 1).connected);
  EXPECT_EQ(g.health(at + 1).state, Health::kFault);
  EXPECT_FALSE(status.at<devices::GloveStatus>(status.t.size() - 1).connected);
  EXPECT_EQ(g.health(g.raw().t.size() - 1).state, Health::kFault);
}

// The tracker's ASCII records survive dropped bytes the same way: what is delivered is the pose
// fed with the previous poll, to the 0.01 cm of the ASCII fields.
TEST(Faults, TrackerAsciiRecordsWithDroppedBytesAreNeverDeliveredChanged) {
  const std::string trace = temp_path("tracker.trace");
  System sys = make_system(R"(
run: {duration: 1 s}
instances:
  - name: user
    impl: user.scripted
    rate: 60 Hz
    params:
      keyframes:
        - {at: 0 s, wrist: {p_m: [0.2, 0.1, -0.1], rpy_rad: [0, 0, 0]}}
        - {at: 1 s, wrist: {p_m: [0.5, -0.2, -0.3], rpy_rad: [0.3, 0.2, 0.1]}}
  - name: tracker
    impl: tracker.hw.fastrak
    rate: 60 Hz
    params: {port: emulator, emulator: "drop=0.005 seed=2", format: ascii}
connections:
  - user.wrist -> tracker.pose1
)");
  const Ended e = run_to_end(sys, trace);
  ASSERT_EQ(e.fault, "");
  const TraceData d = read_trace(trace);
  const Series& wrist = d.ports.at("user.wrist");
  const Series& st = d.ports.at("tracker.station1");
  size_t fresh = 0;
  for (size_t k = 1; k < st.t.size(); ++k) {
    const auto got = st.at<devices::TrackerSample>(k);
    if (got.sample_time_ns == st.at<devices::TrackerSample>(k - 1).sample_time_ns) continue;
    ++fresh;
    const auto fed = wrist.at<devices::Pose>(k - 1);  // polled with the previous activation
    for (int a = 0; a < 3; ++a)
      EXPECT_NEAR(got.p_m[a], fed.p_m[a], 0.5e-4) << "activation " << k << ", axis " << a;
  }
  EXPECT_GT(d.ports.at("tracker.health").at<Health>(st.t.size() - 1).corrupt, 0u);
  EXPECT_GT(fresh, 30u);
}

// Problems with the port are found while the schedule is elaborated, before anything runs.
std::string glove_on(const std::string& port) {
  return "run: {duration: 1 s}\ninstances:\n  - name: glove\n    impl: glove.hw.cyberglove\n"
         "    rate: 100 Hz\n    params: {port: " +
         port + "}\n";
}

TEST(Faults, AMissingPortIsReportedBeforeTheRun) {
  EXPECT_EQ(spec_error(glove_on("/dev/ttyNOPE9")),
            "test.yaml:6:20: instance 'glove', parameter 'port': no serial port /dev/ttyNOPE9: is "
            "the device plugged in and powered? USB adapters appear as /dev/ttyUSB0 or "
            "/dev/ttyACM0 (ls /dev/tty*)");
}

TEST(Faults, AFileThatIsNotASerialLineIsReportedBeforeTheRun) {
  const std::string file = temp_path("not-a-tty");
  std::ofstream(file) << "x";
  EXPECT_EQ(spec_error(glove_on(file)),
            "test.yaml:6:20: instance 'glove', parameter 'port': " + file +
                " is not a serial line (Inappropriate "
                "ioctl for device)");
}

// A port the user may not open. Root may open anything, so the check runs in a child that
// has given up root (as `nobody`) when the tests run as root.
TEST(Faults, APermissionProblemSaysHowToFixIt) {
  const std::string file = temp_path("locked-port");
  std::ofstream(file) << "x";
  ASSERT_EQ(chmod(file.c_str(), 0600), 0);
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    if (geteuid() == 0) {
      if (setgid(65534) != 0 || setuid(65534) != 0) _exit(2);
    } else if (chmod(file.c_str(), 0) != 0) {
      _exit(2);
    }
    std::string what;
    try {
      hw::SerialPort port(file, 115200);
    } catch (const hw::DeviceError& e) {
      what = e.what();
    }
    (void)!write(fds[1], what.data(), what.size());
    _exit(0);
  }
  close(fds[1]);
  std::string what;
  char buf[512];
  for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;) what.append(buf, n);
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_EQ(what, "permission denied opening " + file +
                      ": add yourself to the port's group (sudo usermod -aG dialout $USER) and "
                      "log in again");
}

TEST(Faults, EmulatorSettingsAreCheckedBeforeTheRun) {
  EXPECT_EQ(spec_error(glove_on("emulator, emulator: \"corrupt=2\"")),
            "test.yaml:6:40: instance 'glove', parameter 'emulator': fault 'corrupt=2': "
            "expected a probability 0..1; the settings are sensors=N hand=H stations=N corrupt=P "
            "drop=P latency=D silent_at=T unplug_at=T disconnect_at=T seed=N "
            "reply=letter|echo|none unplugged=error|record extra=0|1|2 t_order=msb|lsb "
            "olist=3char|2char|blanks");
  EXPECT_EQ(spec_error(glove_on("/dev/null, emulator: \"drop=0.1\"")),
            "test.yaml:6:41: instance 'glove', parameter 'emulator': applies only to an "
            "emulator; set `port: emulator`");
}

TEST(Faults, ACalibrationForAnotherSensorCountIsRejected) {
  const std::string cal = temp_path("cal22.yaml");
  std::ofstream(cal) << "sensors: 22\n";
  EXPECT_EQ(spec_error(glove_on("emulator, calibration: " + cal)),
            "test.yaml:6:43: instance 'glove', parameter 'calibration': " + cal +
                " is for 22 sensors but the glove on emulator has 18");
}

}  // namespace
}  // namespace tactus::test
