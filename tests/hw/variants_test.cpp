// The adapters against every reply form the emulators can produce (docs/devices.md, "Emulators",
// the reply-form switches), over real ptys: the forms the public sources disagree on, the
// stations a FASTRAK has, a damaged CyberGlove terminator, and replies no form explains. The
// wall-clock timeouts here only bound a wait for something that should come; none of the
// outcomes depends on how long a reply takes.
#include <gtest/gtest.h>

#include <functional>

#include "components/devices/calibration.h"
#include "hw/emulator_host.h"
#include "models/devices/cyberglove_emulator.h"
#include "models/devices/fastrak_emulator.h"
#include "tests/support/device_support.h"

namespace tactus::test {
namespace {

using devices::Health;

// A user moving the hand and the wrist, and one adapter (`impl`, `params` a YAML map body).
std::string run_with(const std::string& impl, const std::string& params,
                     const std::string& duration = "0.3 s") {
  return "run: {duration: " + duration + R"(}
instances:
  - name: user
    impl: user.scripted
    rate: 100 Hz
    params:
      keyframes:
        - {at: 0 s, posture: open, wrist: {p_m: [0.3, 0.1, -0.2], rpy_rad: [0, 0, 0]}}
        - {at: 0.3 s, posture: fist, wrist: {p_m: [0.4, -0.1, -0.1], rpy_rad: [0.2, 0.1, 0.3]}}
  - name: dev
    impl: )" +
         impl + R"(
    rate: 100 Hz
    params: {)" +
         params + R"(}
connections:
  - )" +
         (impl == "tracker.hw.fastrak" ? "user.wrist -> dev.pose1"
                                       : "user.hand_rad -> dev.hand_rad") +
         "\n";
}

TraceData run_trace(const std::string& yaml) {
  const std::string trace = temp_path("run.trace");
  System sys = make_system(yaml);
  EXPECT_EQ(run_to_end(sys, trace).fault, "");
  return read_trace(trace);
}

Health last_health(const TraceData& d) {
  const Series& h = d.ports.at("dev.health");
  return h.at<Health>(h.t.size() - 1);
}

// The message of a SpecError from the adapter's port, after its location.
std::string port_error(const std::string& yaml) {
  const std::string e = spec_error(yaml);
  const std::string tag = "parameter 'port': ";
  EXPECT_TRUE(e.starts_with("test.yaml:")) << e;
  return e.find(tag) == std::string::npos ? e : e.substr(e.find(tag) + tag.size());
}

// The same, after the device and its pty ("FASTRAK on /dev/pts/4: "), for a run-started emulator.
std::string emulated_port_error(const std::string& yaml) {
  const std::string e = port_error(yaml);
  return e.find(": ") == std::string::npos ? e : e.substr(e.find(": ") + 2);
}

// Poll mode delivers, at activation k, the counts of the hand fed at k - 1.
void expect_exact_counts(const TraceData& d) {
  const Series& hand = d.ports.at("user.hand_rad");
  const Series& raw = d.ports.at("dev.raw_counts");
  const devices::GloveCalibration cal(18, devices::Hand::kRight);
  ASSERT_EQ(raw.t.size(), 30u);
  for (size_t k = 1; k < raw.t.size(); ++k)
    EXPECT_EQ(raw.at<std::vector<uint8_t>>(k), cal.counts(hand.at<devices::JointAngles>(k - 1)))
        << "activation " << k;
}

// The period set with ASCII `t` is acknowledged with the letter, echoed or not acknowledged,
// and ?T reads it back in either byte order: streaming starts with each.
TEST(Variants, GloveStreamsWhateverFormTheUnitAcknowledgesThePeriodIn) {
  for (const char* reply : {"letter", "echo", "none"})
    for (const char* order : {"msb", "lsb"}) {
      SCOPED_TRACE(std::string(reply) + " " + order);
      const TraceData d = run_trace(
          run_with("glove.hw.cyberglove",
                   "port: emulator, mode: stream, period: 10 ms, timeout: 1 s, emulator: \"reply=" +
                       std::string(reply) + " t_order=" + order + "\"",
                   "0.2 s"));
      const Health h = last_health(d);
      EXPECT_GT(h.samples, 0u);
      EXPECT_EQ(h.corrupt, 0u);
    }
}

// Poll mode sends binary commands only: the ASCII forms change nothing there.
TEST(Variants, GlovePollsWithEveryAsciiAcknowledgementForm) {
  for (const char* reply : {"letter", "echo", "none"}) {
    SCOPED_TRACE(reply);
    expect_exact_counts(run_trace(
        run_with("glove.hw.cyberglove",
                 "port: emulator, timeout: 1 s, emulator: \"reply=" + std::string(reply) + "\"")));
  }
}

// The CyberGlove II's two unexplained bytes before the NUL are tolerated: nothing is lost.
TEST(Variants, GloveRecordsWithTwoUnexplainedBytes) {
  const TraceData d =
      run_trace(run_with("glove.hw.cyberglove", "port: emulator, timeout: 1 s, emulator: extra=2"));
  expect_exact_counts(d);
  EXPECT_EQ(last_health(d).corrupt, 0u);
}

// VTi's and asr's "glove unplugged": a whole record with 'e' 'g' before its NUL. It is not a
// sample: the last counts are held, the status says disconnected, health is a fault at once.
TEST(Variants, GloveUnpluggedAsAWholeRecordIsNotASample) {
  const TraceData d = run_trace(
      run_with("glove.hw.cyberglove",
               "port: emulator, timeout: 1 s, emulator: \"unplugged=record unplug_at=150ms\""));
  const Series& time = d.ports.at("dev.sample_time_ns");
  const Series& status = d.ports.at("dev.status");
  const Series& health = d.ports.at("dev.health");
  ASSERT_EQ(time.t.size(), 30u);
  EXPECT_TRUE(status.at<devices::GloveStatus>(14).connected);
  EXPECT_EQ(health.at<Health>(14).state, Health::kOk);
  for (size_t k = 17; k < 30; ++k) {
    EXPECT_EQ(time.at<int64_t>(k), time.at<int64_t>(16)) << "held from the unplug on, " << k;
    EXPECT_FALSE(status.at<devices::GloveStatus>(k).connected) << k;
    EXPECT_EQ(health.at<Health>(k).state, Health::kFault) << k;
  }
  EXPECT_EQ(health.at<Health>(29).corrupt, 0u);
}

TEST(Variants, GloveUnpluggedAsAWholeRecordStopsTheRunWhenThePolicySays) {
  System sys = make_system(
      run_with("glove.hw.cyberglove",
               "port: emulator, timeout: 1 s, on_timeout: stop, emulator: \"unplugged=record "
               "unplug_at=150ms\""));
  EXPECT_EQ(run_to_end(sys, temp_path("stop.trace")).fault,
            "glove 'dev': the glove is unplugged from its interface unit, or set on_timeout: hold");
}

// A device of the test's own on a pty (wall clock), each reply passed through `edit` (which
// sees the host bytes that caused it).
class EditedDevice {
 public:
  using Edit = std::function<void(std::span<const uint8_t> in, std::vector<uint8_t>& reply)>;
  template <class Emulator>
  EditedDevice(Emulator& e, Edit edit)
      : host_(edited(hw::byte_device(e), std::move(edit)), hw::EmulatorSpec{}, false) {}
  const std::string& path() const { return host_.path(); }

 private:
  static hw::ByteDevice edited(hw::ByteDevice d, Edit edit) {
    d.receive = [inner = d.receive, edit](std::span<const uint8_t> in, Time t,
                                          std::vector<uint8_t>& out) {
      std::vector<uint8_t> reply;
      inner(in, t, reply);
      edit(in, reply);
      out.insert(out.end(), reply.begin(), reply.end());
    };
    return d;
  }
  hw::EmulatorHost host_;
};

// The terminator of two polled records is damaged: each costs its own record only, and the
// next one is delivered (the glove's sample k reads 1 + k in every sensor).
TEST(Variants, GloveDamagedTerminatorCostsOnlyItsOwnRecord) {
  int samples = 0, polls = 0;
  devices::CyberGloveEmulator emu({}, [&](Time) {
    return devices::GloveReading{std::vector<uint8_t>(18, uint8_t(1 + samples++)), false};
  });
  EditedDevice dev(emu, [&](std::span<const uint8_t> in, std::vector<uint8_t>& reply) {
    if (in.size() != 1 || in[0] != 'G') return;
    const int k = polls++;
    if (k == 5 || k == 12) reply.back() = 0x2A;
  });
  const TraceData d = run_trace(
      run_with("glove.hw.cyberglove", "port: " + dev.path() + ", timeout: 0.5 s", "0.2 s"));
  const Series& raw = d.ports.at("dev.raw_counts");
  const Series& time = d.ports.at("dev.sample_time_ns");
  ASSERT_EQ(raw.t.size(), 20u);
  for (size_t k = 0; k < 20; ++k) {
    if (k == 5 || k == 12) {
      EXPECT_EQ(time.at<int64_t>(k), time.at<int64_t>(k - 1)) << "lost, held: " << k;
    } else {
      EXPECT_EQ(raw.at<std::vector<uint8_t>>(k), std::vector<uint8_t>(18, uint8_t(1 + k))) << k;
    }
  }
  EXPECT_EQ(last_health(d).corrupt, 2u);
  EXPECT_EQ(last_health(d).resyncs, 42u);  // two records of 20 bytes and their damaged NULs
}

// A unit that answers in a form no source describes is reported as such, not as a cable fault.
TEST(Variants, GloveReplyNotUnderstoodDoesNotBlameTheCable) {
  devices::CyberGloveEmulator emu({}, [](Time) { return devices::GloveReading{}; });
  EditedDevice dev(emu, [](std::span<const uint8_t>, std::vector<uint8_t>& reply) {
    reply = {'#', '?', 0};
  });
  EXPECT_EQ(port_error(run_with("glove.hw.cyberglove", "port: " + dev.path())),
            "CyberGlove on " + dev.path() +
                ": the reply to '?G' is not one tactus understands ('#?\\x00'); the unit answers "
                "in a form docs/devices.md does not list");
}

// The output list read back in 3-character fields, in the IS-900 guide's 2-character fields,
// and as blank-separated tokens: each is the list sent.
TEST(Variants, TrackerReadsTheOutputListBackInEveryForm) {
  for (const char* olist : {"3char", "2char", "blanks"}) {
    SCOPED_TRACE(olist);
    const TraceData d = run_trace(
        run_with("tracker.hw.fastrak",
                 "port: emulator, timeout: 1 s, emulator: \"olist=" + std::string(olist) + "\""));
    const Series& st = d.ports.at("dev.station1");
    ASSERT_EQ(st.t.size(), 30u);
    EXPECT_NEAR(st.at<devices::TrackerSample>(1).p_m[0], 0.3, 1e-6);
    EXPECT_EQ(last_health(d).samples, 29u);
    EXPECT_EQ(last_health(d).corrupt, 0u);
  }
}

// A readback that is not the list sent names both and blames neither receiver nor cable.
TEST(Variants, TrackerOutputListMismatchNamesBothLists) {
  devices::FastrakEmulator emu({}, [](int, Time) { return devices::TrackerReading{}; });
  EditedDevice dev(emu, [](std::span<const uint8_t>, std::vector<uint8_t>& reply) {
    const std::string_view r(reinterpret_cast<const char*>(reply.data()), reply.size());
    if (r.starts_with("21O"))
      reply.assign({'2', '1', 'O', ' ', '2', ' ', '4', ' ', '1', '\r', '\n'});
  });
  EXPECT_EQ(port_error(run_with("tracker.hw.fastrak", "port: " + dev.path())),
            "FASTRAK on " + dev.path() +
                ": station 1 reads its output list back as '21O 2 4 1', not the list sent "
                "(2,4,11,1); the tracker did not take it: check `items` against the items it "
                "supports");
}

// Two stations read, one receiver plugged in: the run does not start, and the message names
// the station.
TEST(Variants, TrackerStationWithoutReceiverStopsTheRunBeforeItStarts) {
  EXPECT_EQ(emulated_port_error(run_with("tracker.hw.fastrak",
                                         "port: emulator, stations: 2, emulator: \"stations=1\"")),
            "station 2 is off (l1 reads 1000): no receiver is plugged into "
            "it; plug one in or read fewer `stations`");
}

// Three receivers plugged in, one read: the others are switched off, so no record of theirs
// arrives to be counted as corrupt.
TEST(Variants, TrackerReceiversBeyondStationsAreSwitchedOff) {
  const TraceData d = run_trace(
      run_with("tracker.hw.fastrak", "port: emulator, timeout: 1 s, emulator: \"stations=3\""));
  EXPECT_EQ(last_health(d).samples, 29u);
  EXPECT_EQ(last_health(d).corrupt, 0u);
  EXPECT_EQ(last_health(d).resyncs, 0u);
}

TEST(Variants, AnUnknownFormIsRefusedWithTheFormsAllowed) {
  const std::string e =
      spec_error(run_with("glove.hw.cyberglove", "port: emulator, emulator: \"reply=loud\""));
  EXPECT_NE(e.find("parameter 'emulator': fault 'reply=loud': expected letter, echo or none; "
                   "the settings are "),
            std::string::npos)
      << e;
}

}  // namespace
}  // namespace tactus::test
