// The FASTRAK emulator engine driven with injected time, checked through the host-side parser and
// against facts from the brief (factory defaults, VRPN's init sequence, reply layouts).
#include "models/devices/fastrak_emulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace tactus::devices {
namespace {

namespace fk = fastrak;

constexpr int64_t kPeriod = 1'000'000'000 / 120;

std::vector<uint8_t> bytes(std::string_view s) {
  return {s.begin(), s.end()};
}
std::string text(const std::vector<uint8_t>& b) {
  return {b.begin(), b.end()};
}

// Station s sits at (0.1 s, 0.2, -0.3) m plus 1 cm per second along x, yawed by 10 deg * s.
struct World {
  std::vector<std::pair<int, Time>> calls;
  TrackerReading operator()(int station, Time t) {
    calls.emplace_back(station, t);
    TrackerReading r;
    r.pose_T.p_m = {0.1 * station + 0.01 * t.to_seconds(), 0.2, -0.3};
    const double half = 10.0 * station * 3.14159265358979323846 / 360.0;
    r.pose_T.q = {std::cos(half), 0, 0, std::sin(half)};
    return r;
  }
};

struct Rig {
  explicit Rig(int stations, bool divide = true) {
    FastrakEmulator::Options o;
    o.stations = stations;
    o.divide_rate = divide;
    o.reinit_delay = Duration::seconds(2);
    emu = std::make_unique<FastrakEmulator>(o, [this](int s, Time t) { return world(s, t); });
  }
  std::string send(std::string_view s, Time t) {
    std::vector<uint8_t> out;
    emu->receive(bytes(s), t, out);
    return text(out);
  }
  World world;
  std::unique_ptr<FastrakEmulator> emu;
};

TEST(FastrakEmulator, FactoryDefaultsAnswerAPollInAsciiInches) {
  Rig rig(2);
  EXPECT_FALSE(rig.emu->continuous());
  EXPECT_EQ(rig.emu->next_due(), kTimeMax);
  const std::string out = rig.send("P", Time{0});
  ASSERT_EQ(out.size(), 2u * 47);  // one 2,4,1 ASCII record per active station
  EXPECT_EQ(out.substr(0, 3), "01 ");
  EXPECT_EQ(out.substr(47, 3), "02 ");
  EXPECT_EQ(out.substr(45, 2), "\r\n");
  fk::Parser p;
  p.set_format(1, {});
  p.set_format(2, {});
  std::vector<fk::Record> recs;
  p.feed(bytes(out), recs);
  ASSERT_EQ(recs.size(), 2u);
  EXPECT_NEAR((*recs[0].position)[0], 0.1 / 0.0254, 0.005);  // inches
  EXPECT_NEAR((*recs[1].position)[2], -0.3 / 0.0254, 0.005);
  EXPECT_NEAR((*recs[1].euler_deg)[0], 20.0, 0.005);  // degrees
}

TEST(FastrakEmulator, VrpnInitSequenceThenContinuousRecordsDividedAmongStations) {
  Rig rig(2);
  EXPECT_EQ(rig.send("c", Time{0}), "");
  const std::string status = rig.send("S", Time{2'000'000'000});
  ASSERT_EQ(status.size(), 55u);
  EXPECT_EQ(status.front(), '2');
  EXPECT_EQ(status.back(), '\n');
  const auto st = fk::decode_status(status);
  ASSERT_TRUE(st);
  EXPECT_FALSE(st->binary);
  EXPECT_FALSE(st->continuous);
  EXPECT_FALSE(st->centimetres);
  EXPECT_EQ(st->station_map, 3);
  std::string replies;
  for (const char* cmd :
       {"O1,2,11,0\r", "O2,2,11,0\r", "x0.2,0.2,0.8,0.8\r", "v0.2,0.2,0.8,0.8\r", "f", "C"})
    replies += rig.send(cmd, Time{3'000'000'000});
  EXPECT_EQ(replies, "");
  EXPECT_TRUE(rig.emu->binary());
  EXPECT_TRUE(rig.emu->continuous());
  EXPECT_EQ(rig.emu->format(2).items, (std::vector<int>{2, 11, 0}));
  EXPECT_EQ(rig.emu->position_filter(), (std::array<double, 4>{0.2, 0.2, 0.8, 0.8}));

  const Time start{3'000'000'000};
  EXPECT_GT(rig.emu->next_due(), start);
  EXPECT_LE(rig.emu->next_due(), start + Duration{kPeriod});
  rig.world.calls.clear();
  std::vector<uint8_t> out;
  for (int64_t ms = 1; ms <= 1000; ++ms) rig.emu->advance(start + Duration::millis(ms), out);
  ASSERT_EQ(out.size(), 120u * 32);  // 120 records per second in all, 32 bytes each
  ASSERT_EQ(rig.world.calls.size(), 120u);
  for (size_t i = 0; i < rig.world.calls.size(); ++i) {
    EXPECT_EQ(rig.world.calls[i].first, 1 + static_cast<int>(i % 2));
    EXPECT_EQ(rig.world.calls[i].second.ns % kPeriod, 0);
    if (i > 0) {
      EXPECT_EQ((rig.world.calls[i].second - rig.world.calls[i - 1].second).ns, kPeriod);
    }
  }
  fk::Parser p;
  p.set_format(1, {true, false, {2, 11, 0}});
  p.set_format(2, {true, false, {2, 11, 0}});
  std::vector<fk::Record> recs;
  p.feed(out, recs);
  ASSERT_EQ(recs.size(), 120u);
  EXPECT_EQ(p.corrupt(), 0u);
  for (size_t i = 0; i < recs.size(); ++i) {
    const TrackerReading truth = rig.world(recs[i].station, rig.world.calls[i].second);
    const TrackerSample s = fk::to_sample(recs[i], false);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(s.p_m[k], truth.pose_T.p_m[k], 1e-6);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(s.q[k], truth.pose_T.q[k], 1e-6);
  }
}

TEST(FastrakEmulator, AllStationsEveryFrameWithoutRateDivision) {
  Rig rig(2, false);
  rig.send("fO1,2,0\rO2,2,0\rC", Time{0});
  std::vector<uint8_t> out;
  rig.emu->advance(Time{kPeriod * 10}, out);
  EXPECT_EQ(out.size(), 2u * 10 * 16);
}

TEST(FastrakEmulator, CommandsSplitAcrossCallsAndReadBacks) {
  Rig rig(1);
  const std::string cmd = "O1,2,1\r";
  for (size_t i = 0; i < cmd.size(); ++i) EXPECT_EQ(rig.send(cmd.substr(i, 1), Time{0}), "");
  EXPECT_EQ(rig.emu->format(1).items, (std::vector<int>{2, 1}));
  EXPECT_EQ(rig.send("O1", Time{1}), "");
  EXPECT_EQ(rig.send("\r", Time{2}), "21O  2  1\r\n");
  EXPECT_EQ(rig.send("P", Time{3}).size(), 3u + 21 + 2);
  EXPECT_EQ(rig.send("l1\r", Time{4}), "21l1000\r\n");  // 9 bytes: stations 1..4
}

// olist=: the O<st> readback in 3-character fields (default), 2-character fields (the IS-900
// guide's form) or blank-separated.
TEST(FastrakEmulator, OutputListReadbackForms) {
  const auto readback = [](fastrak::OutputListForm form) {
    FastrakEmulator::Options o;
    o.olist = form;
    FastrakEmulator emu(o, [](int, Time) { return TrackerReading{}; });
    std::vector<uint8_t> out;
    emu.receive(bytes("O1,2,4,11,1\rO1\r"), Time{0}, out);
    return text(out);
  };
  EXPECT_EQ(readback(fastrak::OutputListForm::kThreeChar), "21O  2  4 11  1\r\n");
  EXPECT_EQ(readback(fastrak::OutputListForm::kTwoChar), "21O 2 411 1\r\n");
  EXPECT_EQ(readback(fastrak::OutputListForm::kBlanks), "21O 2 4 11 1\r\n");
}

TEST(FastrakEmulator, StationOnOff) {
  Rig rig(2);
  EXPECT_EQ(rig.send("l1\r", Time{0}), "21l1100\r\n");
  rig.send("l2,0\r", Time{0});
  EXPECT_FALSE(rig.emu->active(2));
  const std::string out = rig.send("P", Time{0});
  ASSERT_EQ(out.size(), 47u);
  EXPECT_EQ(out.substr(0, 2), "01");
  rig.send("l3,1\r", Time{0});  // no receiver on station 3
  EXPECT_FALSE(rig.emu->active(3));
}

TEST(FastrakEmulator, ErrorRecords) {
  Rig rig(1);
  const std::string unknown = rig.send("Z", Time{0});
  EXPECT_EQ(unknown.substr(0, 10), "2 E*ERROR*");
  auto e = fk::decode_command_error(unknown);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code, -99);
  EXPECT_EQ(e->command, "Z");
  e = fk::decode_command_error(rig.send("O1,2,abc\r", Time{0}));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code, -2);
  EXPECT_EQ(e->field, 3);
  EXPECT_EQ(e->position, 6);
  e = fk::decode_command_error(rig.send("O5,2\r", Time{0}));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code, -3);
  e = fk::decode_command_error(rig.send("O1,2,9\r", Time{0}));  // 9 is not an item
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code, -3);
  e = fk::decode_command_error(rig.send("x0.2,0.2\r", Time{0}));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code, -1);
  e = fk::decode_command_error(rig.send("v0.2,0.2,0.8,1.5\r", Time{0}));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code, -3);
  EXPECT_EQ(rig.emu->format(1).items, (std::vector<int>{2, 4, 1}));  // unchanged
  EXPECT_EQ(rig.emu->error_records(), 6u);
  // Accepted and stored.
  EXPECT_EQ(
      rig.send("H1,0,0,-1\rA1,0,0,0,1,0,0,0,1,0\rB1\rG0,0,0\re1,0\rD\ry1o192,N,8,0\r", Time{0}),
      "");
  EXPECT_EQ(rig.emu->hemisphere(1), (std::array<double, 3>{0, 0, -1}));
  EXPECT_TRUE(rig.emu->boresight(1));
  EXPECT_TRUE(rig.emu->compensation());
  EXPECT_EQ(rig.emu->sync_mode(), 1);
  EXPECT_EQ(rig.emu->baud_code(), 192);
}

TEST(FastrakEmulator, UnitsAndFormats) {
  Rig rig(1);
  rig.send("uO1,2\r", Time{0});
  const std::string cm = rig.send("P", Time{0});
  EXPECT_EQ(cm, "01   10.00  20.00 -30.00");
  rig.send("U", Time{0});
  EXPECT_EQ(rig.send("P", Time{0}), "01    3.94   7.87 -11.81");
  rig.send("f", Time{0});
  const std::string bin = rig.send("P", Time{0});
  ASSERT_EQ(bin.size(), 15u);
  rig.send("F", Time{0});
  EXPECT_EQ(rig.send("P", Time{0}).size(), 24u);
}

TEST(FastrakEmulator, RelativePositionIsTheChangeSinceTheLastRecord) {
  Rig rig(1);
  rig.send("uO1,3\r", Time{0});
  EXPECT_EQ(rig.send("P", Time{0}), "01    0.00   0.00   0.00");
  EXPECT_EQ(rig.send("P", Time{Duration::seconds(2).ns}), "01    2.00   0.00   0.00");
}

TEST(FastrakEmulator, XoffHoldsRepliesAndDropsContinuousRecords) {
  Rig rig(1);
  rig.send("fO1,2,0\rC", Time{0});
  std::vector<uint8_t> out;
  rig.emu->advance(Time{kPeriod * 3}, out);
  EXPECT_EQ(out.size(), 3u * 16);
  EXPECT_EQ(rig.send("\x13", Time{kPeriod * 3 + 1}), "");
  EXPECT_TRUE(rig.emu->suspended());
  EXPECT_EQ(rig.emu->next_due(), kTimeMax);
  EXPECT_EQ(rig.send("P", Time{kPeriod * 5}), "");  // held
  out.clear();
  rig.emu->advance(Time{kPeriod * 10}, out);
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(rig.send("\x11", Time{kPeriod * 10 + 1}).size(), 16u);  // the held poll
  out.clear();
  rig.emu->advance(Time{kPeriod * 12}, out);
  EXPECT_EQ(out.size(), 2u * 16);  // frames 11 and 12
  rig.send("c", Time{kPeriod * 12});
  EXPECT_EQ(rig.emu->next_due(), kTimeMax);
}

TEST(FastrakEmulator, ReinitRestoresTheSavedConfigurationAfterADelay) {
  Rig rig(1);
  rig.send("fO1,2\r", Time{0});
  rig.send("\x19", Time{1000});
  EXPECT_FALSE(rig.emu->binary());
  EXPECT_EQ(rig.emu->busy_until(), Time{1000} + Duration::seconds(2));
  EXPECT_EQ(rig.send("P", Time{Duration::seconds(1).ns}), "");  // still re-initialising
  EXPECT_EQ(rig.send("P", Time{Duration::seconds(3).ns}).size(), 47u);
  rig.send("uO1,2\r\x0b", Time{Duration::seconds(3).ns});  // change, ^K save
  rig.send("U", Time{Duration::seconds(3).ns});
  rig.send("\x19", Time{Duration::seconds(4).ns});
  EXPECT_TRUE(rig.emu->centimetres());
  EXPECT_EQ(rig.emu->format(1).items, (std::vector<int>{2}));
  rig.send("W", Time{Duration::seconds(7).ns});  // factory defaults
  EXPECT_FALSE(rig.emu->centimetres());
  EXPECT_EQ(rig.emu->format(1).items, (std::vector<int>{2, 4, 1}));
}

TEST(FastrakEmulator, ControlCharactersAndStrayBytes) {
  Rig rig(1);
  // Blanks, CR, LF and digits between commands are ignored; ^S inside a line acts at once.
  EXPECT_EQ(rig.send(" \r\n12", Time{0}), "");
  rig.send(
      "O1,\x13"
      "2\r",
      Time{0});
  EXPECT_TRUE(rig.emu->suspended());
  EXPECT_EQ(rig.emu->format(1).items, (std::vector<int>{2}));
  EXPECT_EQ(rig.send("\x11", Time{0}), "");
  const std::string t = rig.send("T", Time{0});
  EXPECT_EQ(t.substr(0, 3), "21T");
  EXPECT_EQ(t.substr(t.size() - 2), "\r\n");
  rig.send("Xlab rig 7\r", Time{0});
  EXPECT_EQ(rig.send("X\r", Time{0}), "21Xlab rig 7\r\n");
}

}  // namespace
}  // namespace tactus::devices
