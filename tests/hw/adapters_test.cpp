// The real adapters against the byte-level emulators over real pseudo-terminals, and the same
// schedule with the simulated devices and with the replay of the adapter run's journal.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "components/devices/calibration.h"
#include "models/devices/virtual_user.h"
#include "tests/support/device_support.h"

namespace tactus::test {
namespace {

using devices::JointAngles;

// One device instance: its implementation, and the variants of each kind (the simulated
// model noise-free, the adapter against a run-started emulator, the replay of `journal`).
std::string device(const std::string& name, const std::string& impl, const std::string& rate,
                   const std::string& contract, const std::string& sim, const std::string& hw,
                   const std::string& journal, const std::string& params = "") {
  return "  - name: " + name + "\n    impl: " + impl + "\n    rate: " + rate + "\n    params: {" +
         params + "}\n    variants:\n      " + contract + ".sim: {" + sim + "}\n      " + contract +
         ".hw." + hw + ": {port: emulator}\n      " + contract + ".replay: {file: " + journal +
         "}\n";
}

// A virtual user who moves the hand and the wrist; the glove, the tracker and the CyberTouch
// are chosen with `--impl`-style substitution of the three implementation names.
std::string schedule(const std::string& glove, const std::string& tracker,
                     const std::string& haptic, const std::string& journal_dir,
                     const std::string& extra_glove = "") {
  return R"(
run: {duration: 1.5 s}
instances:
  - name: user
    impl: user.scripted
    rate: 100 Hz
    params:
      keyframes:
        - {at: 0.1 s, posture: open}
        - {at: 0.5 s, posture: power, wrist: {p_m: [0.30, 0.10, -0.20], rpy_rad: [0.1, 0.2, 0.3]}}
        - {at: 0.8 s, posture: power}
        - {at: 1.1 s, posture: pinch, wrist: {p_m: [0.40, -0.05, -0.10], rpy_rad: [0, -0.3, 1.0]}}
)" +
         device("glove", glove, "100 Hz", "glove", "noise_counts: 0, lag_s: 0", "cyberglove",
                journal_dir + "/glove.journal", extra_glove) +
         device("tracker", tracker, "60 Hz", "tracker", "noise_m: 0, noise_rad: 0", "fastrak",
                journal_dir + "/tracker.journal") +
         device("touch", haptic, "100 Hz", "haptic", "", "cybertouch",
                journal_dir + "/touch.journal") +
         R"(connections:
  - user.hand_rad -> glove.hand_rad
  - user.wrist -> tracker.pose1
timeline:
  - {at: 0.3 s, set: touch.amplitude, value: [0, 0.5, 0, 0, 0, 1]}
  - {at: 1.0 s, set: touch.amplitude, value: [0, 0, 0, 0, 0, 0]}
expect:
  # The hand held still at a keyframe reads the same whichever glove measures it.
  - {name: power, port: glove.angles_rad, field: "[4]", during: [0.55 s, 0.8 s], min: 0.89, max: 0.91}
  - {name: pinch, port: glove.angles_rad, field: "[4]", during: [1.2 s, 1.45 s], min: 0.74, max: 0.76}
  - {name: wrist x, port: tracker.station1, field: "p_m[0]", during: [1.2 s, 1.45 s], min: 0.395, max: 0.405}
  - {name: palm on, port: touch.acknowledged, field: "[5]", during: [0.5 s, 0.95 s], min: 0.99, max: 1.0}
  - {name: palm off, port: touch.acknowledged, field: "[5]", during: [1.2 s, 1.45 s], min: 0, max: 0.001}
)";
}

// The test's own temporary directory (temp_path creates it).
std::string journal_dir() {
  return std::filesystem::path(temp_path("x")).parent_path().string();
}

// The glove adapter alone with the user, for `duration`, with extra glove parameters and
// without the timeline and expectations (they need the other devices).
std::string glove_alone(const std::string& duration, const std::string& params) {
  std::string yaml =
      schedule("glove.hw.cyberglove", "tracker.null", "haptic.null", journal_dir(), params);
  yaml.replace(yaml.find("duration: 1.5 s"), 15, "duration: " + duration);
  yaml.resize(yaml.find("timeline:"));
  return yaml;
}

void expect_all_pass(const RunResult& r, const std::string& what) {
  ASSERT_EQ(r.expects.size(), 5u) << what;
  for (const auto& e : r.expects)
    EXPECT_TRUE(e.passed) << what << ": " << e.name << ": " << e.detail;
}

TEST(Adapters, SameScheduleWithSimulatedDevicesAdaptersOverPtysAndReplay) {
  const std::string dir = journal_dir();
  System sim = make_system(schedule("glove.sim", "tracker.sim", "haptic.sim", dir));
  expect_all_pass(run_system(sim), "simulated devices");

  // The adapters against emulators the run starts, journaling what they delivered.
  std::string hil =
      schedule("glove.hw.cyberglove", "tracker.hw.fastrak", "haptic.hw.cybertouch", dir);
  for (const char* inst : {"glove", "tracker", "touch"}) {
    const std::string key = "  - name: " + std::string(inst) + "\n";
    hil.replace(hil.find(key), key.size(), key + "    journal: " + dir + "/" + inst + ".journal\n");
  }
  const auto run_adapters = [&] {
    System sys = make_system(hil);
    return run_system(sys);
  };
  const RunResult adapters = run_adapters();
  expect_all_pass(adapters, "adapters against emulators");
  // The run steps its emulators with its own time: what the adapters deliver, sample times
  // and health included, does not depend on how fast the machine answers.
  EXPECT_EQ(run_adapters().digest, adapters.digest) << "a second adapter run is the same run";

  System replay = make_system(schedule("glove.replay", "tracker.replay", "haptic.replay", dir));
  const RunResult replayed = run_system(replay);
  expect_all_pass(replayed, "replay of the journals");
  EXPECT_EQ(replayed.digest, adapters.digest) << "the replay reproduces the recorded run";
}

// Poll mode with `wait`: every activation delivers the record polled after the previous one,
// so raw_counts[k] is exactly the calibration's counts of the hand fed at activation k-1.
TEST(Adapters, GloveDeliversExactlyTheCountsOfTheHandFedToTheEmulator) {
  const std::string trace = temp_path("glove.trace");
  System sys =
      make_system(schedule("glove.hw.cyberglove", "tracker.null", "haptic.null", journal_dir()));
  run_system(sys, trace);
  const TraceData d = read_trace(trace);
  const Series& hand = d.ports.at("user.hand_rad");
  const Series& raw = d.ports.at("glove.raw_counts");
  const Series& angles = d.ports.at("glove.angles_rad");
  const devices::GloveCalibration cal(18, devices::Hand::kRight);
  ASSERT_EQ(hand.t.size(), 150u);
  ASSERT_EQ(raw.t.size(), 150u);
  for (size_t k = 1; k < raw.t.size(); ++k) {
    const auto fed = hand.at<JointAngles>(k - 1);
    const auto got = raw.at<std::vector<uint8_t>>(k);
    ASSERT_EQ(got, cal.counts(fed)) << "activation " << k;
    // And the angles are the fed ones to within half a count of each sensor's gain.
    const auto a = angles.at<std::vector<double>>(k);
    for (int i = 0; i < cal.sensors(); ++i) {
      const double truth = fed[cal.sensor_joints()[i]];
      const double half = 0.5 * cal.map(i).gain_rad_per_count + 1e-12;
      if (got[i] > 1 && got[i] < 255) {
        EXPECT_NEAR(a[i], truth, half) << "sensor " << i;
      }
    }
  }
}

// Binary float records in centimetres: the delivered position is the fed one rounded to
// float32 in cm (relative 2^-24), and the quaternion the fed one to float32.
TEST(Adapters, TrackerDeliversThePoseFedToTheEmulatorToFloat32) {
  const std::string trace = temp_path("tracker.trace");
  System sys =
      make_system(schedule("glove.null", "tracker.hw.fastrak", "haptic.null", journal_dir()));
  run_system(sys, trace);
  const TraceData d = read_trace(trace);
  const Series& wrist = d.ports.at("user.wrist");
  const Series& st = d.ports.at("tracker.station1");
  ASSERT_EQ(st.t.size(), 90u);
  for (size_t k = 1; k < st.t.size(); ++k) {
    // The user runs at 100 Hz, the tracker at 60 Hz: find the user's value at t_{k-1}.
    size_t j = 0;
    while (j + 1 < wrist.t.size() && wrist.t[j + 1] <= st.t[k - 1]) ++j;
    const auto fed = wrist.at<devices::Pose>(j);
    const auto got = st.at<devices::TrackerSample>(k);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(got.p_m[a], fed.p_m[a], 1e-7) << "k " << k;
    const double dot =
        got.q[0] * fed.q[0] + got.q[1] * fed.q[1] + got.q[2] * fed.q[2] + got.q[3] * fed.q[3];
    EXPECT_NEAR(std::abs(dot), 1.0, 1e-6) << "k " << k;
    EXPECT_EQ(got.error, ' ');
  }
}

// The hand of user.scripted at run time `t` (the schedule above runs it at 100 Hz).
std::vector<uint8_t> counts_at(const Series& hand, size_t k) {
  return devices::GloveCalibration(18, devices::Hand::kRight)
      .counts(hand.at<devices::JointAngles>(k));
}

// Stream mode: the unit streams at its period on its own clock, here the run's time (the
// stream started at 0 s during the init sequence); each activation delivers the newest record,
// the one the unit sent at that instant, sampling the hand the adapter fed it one activation
// before.
TEST(Adapters, GloveStreamModeDeliversTheNewestRecord) {
  const std::string trace = temp_path("stream.trace");
  System sys = make_system(glove_alone("0.6 s", "mode: stream, period: 10 ms"));
  ASSERT_EQ(run_to_end(sys, trace).fault, "");
  const TraceData d = read_trace(trace);
  const Series& raw = d.ports.at("glove.raw_counts");
  const Series& time = d.ports.at("glove.sample_time_ns");
  ASSERT_EQ(raw.t.size(), 60u);
  EXPECT_EQ(time.at<int64_t>(0), -1) << "the first record is streamed at 10 ms";
  for (size_t k = 1; k < raw.t.size(); ++k) {
    EXPECT_EQ(time.at<int64_t>(k), raw.t[k].ns) << "activation " << k;
    EXPECT_EQ(raw.at<std::vector<uint8_t>>(k), counts_at(d.ports.at("user.hand_rad"), k - 1))
        << "activation " << k;
  }
}

// Two stations in continuous mode, in inches, with the 16-bit items: the device's 120 Hz is
// shared by the stations, and the 16-bit resolution is 300 cm / 8192 per count.
TEST(Adapters, TrackerTwoStationsContinuousInInchesWithSixteenBitItems) {
  const std::string trace = temp_path("tracker16.trace");
  System sys = make_system(R"(
run: {duration: 0.5 s}
instances:
  - name: tracker
    impl: tracker.hw.fastrak
    rate: 60 Hz
    params: {port: emulator, stations: 2, mode: continuous, units: inches, items: [18, 20, 1]}
    defaults:
      pose1: [0.30, -0.20, 0.10, 0.9238795325112867, 0, 0, 0.3826834323650898]
      pose2: [-0.45, 0.05, 0.25, 1, 0, 0, 0]
)");
  ASSERT_EQ(run_to_end(sys, trace).fault, "");
  const TraceData d = read_trace(trace);
  const size_t last = d.ports.at("tracker.health").t.size() - 1;
  const auto s1 = d.ports.at("tracker.station1").at<devices::TrackerSample>(last);
  const auto s2 = d.ports.at("tracker.station2").at<devices::TrackerSample>(last);
  const double count_m = 3.0 / 8192, count_q = 1.0 / 8192;
  const std::array<double, 3> p1{0.30, -0.20, 0.10}, p2{-0.45, 0.05, 0.25};
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(s1.p_m[a], p1[a], count_m) << a;
    EXPECT_NEAR(s2.p_m[a], p2[a], count_m) << a;
  }
  EXPECT_NEAR(s1.q[0], 0.9238795325112867, count_q);
  EXPECT_NEAR(s1.q[3], 0.3826834323650898, count_q);
  EXPECT_NEAR(s1.euler_rad[0], M_PI / 4, 2 * count_q);  // 45 degrees of azimuth
  EXPECT_NEAR(s2.q[0], 1.0, count_q);
  // Frames every 1/120 s from 0 s, stations taking turns: at each 60 Hz activation after the
  // first, each station has sent one record since the last.
  const auto h = d.ports.at("tracker.health").at<devices::Health>(last);
  EXPECT_EQ(h.samples, last);
  EXPECT_EQ(h.corrupt, 0u);
}

// latency=30ms delays every byte the glove sends by 30 ms of the emulator's clock, which is the
// run's time: the record polled after activation k (at k * 10 ms) arrives at activation k + 3,
// and until the first one comes the adapter has nothing fresh (stale, within its timeout).
TEST(Adapters, EmulatorLatencyDelaysEveryReply) {
  const std::string trace = temp_path("latency.trace");
  System sys = make_system(glove_alone("0.2 s", "emulator: \"latency=30ms\""));
  ASSERT_EQ(run_to_end(sys, trace).fault, "");
  const TraceData d = read_trace(trace);
  const Series& raw = d.ports.at("glove.raw_counts");
  const Series& time = d.ports.at("glove.sample_time_ns");
  const Series& health = d.ports.at("glove.health");
  ASSERT_EQ(time.t.size(), 20u);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(time.at<int64_t>(k), -1) << "activation " << k;
    EXPECT_EQ(health.at<devices::Health>(k).state, devices::Health::kStale) << "activation " << k;
  }
  for (size_t k = 3; k < time.t.size(); ++k) {
    EXPECT_EQ(time.at<int64_t>(k), raw.t[k - 3].ns + 30'000'000) << "activation " << k;
    EXPECT_EQ(raw.at<std::vector<uint8_t>>(k), counts_at(d.ports.at("user.hand_rad"), k - 3))
        << "activation " << k;
    EXPECT_EQ(health.at<devices::Health>(k).state, devices::Health::kOk) << "activation " << k;
  }
}

// Without a calibration file the adapter uses the default calibration of the hand the glove
// reports: a left glove's abduction sensors read the mirrored counts.
TEST(Adapters, ALeftGloveGetsTheLeftCalibrationByDefault) {
  const std::string trace = temp_path("left.trace");
  System sys = make_system(glove_alone("0.2 s", "emulator: \"hand=left\""));
  run_system(sys, trace);
  const TraceData d = read_trace(trace);
  const auto fed = d.ports.at("user.hand_rad").at<JointAngles>(0);
  const auto got = d.ports.at("glove.raw_counts").at<std::vector<uint8_t>>(1);
  const devices::GloveCalibration left(18, devices::Hand::kLeft), right(18, devices::Hand::kRight);
  EXPECT_EQ(got, left.counts(fed));
  EXPECT_NE(got, right.counts(fed)) << "the open hand's abductions are not zero";
}

}  // namespace
}  // namespace tactus::test
