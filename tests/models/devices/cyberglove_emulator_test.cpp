// The byte-level CGIU emulator, answered command by command against the brief's bytes.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "models/devices/cyberglove_emulator.h"

namespace tactus::devices {
namespace {

namespace cg = cyberglove;
using B = std::vector<uint8_t>;

B bytes(std::string_view s) {
  return {s.begin(), s.end()};
}
B nul(std::string_view s) {
  B b = bytes(s);
  b.push_back(0);
  return b;
}
constexpr Time ms(int64_t m) {
  return Time{m * 1'000'000};
}

// Sensor i reads 10 + i; the wrist switch is whatever `switch_on` says.
struct Glove {
  explicit Glove(CyberGloveEmulator::Options o = {})
      : emu(o, [this, n = o.sensors](Time t) {
          times.push_back(t);
          GloveReading r;
          for (int i = 0; i < n; ++i) r.counts.push_back(uint8_t(10 + i));
          r.wrist_switch = switch_on;
          return r;
        }) {}
  B send(const B& in, Time t = {}) {
    B out;
    emu.receive(in, t, out);
    return out;
  }
  B advance(Time t) {
    B out;
    emu.advance(t, out);
    return out;
  }
  bool switch_on = false;
  std::vector<Time> times;
  CyberGloveEmulator emu;
};

// 'h' 10 11 .. (10 + n - 1) [extra..] NUL
B record(uint8_t h, int n, const B& extra = {}) {
  B r{h};
  for (int i = 0; i < n; ++i) r.push_back(uint8_t(10 + i));
  r.insert(r.end(), extra.begin(), extra.end());
  r.push_back(0);
  return r;
}

TEST(CyberGloveEmulator, AnswersEveryQueryAtPowerUp) {
  Glove g;
  EXPECT_EQ(g.send(cg::query('G')), (B{'?', 'G', 3, 0}));
  EXPECT_EQ(g.send(cg::query('P')), (B{'?', 'P', 0x01, 0xD8, 0x02, 0}));
  EXPECT_EQ(g.send(cg::query('K')), (B{'?', 'K', 0x3F, 0xBB, 0x7B, 0}));
  EXPECT_EQ(g.send(cg::query('M')), (B{'?', 'M', 0x3F, 0xBB, 0x7B, 0}));
  EXPECT_EQ(g.send(cg::query('S')), (B{'?', 'S', 18, 0}));
  EXPECT_EQ(g.send(cg::query('N')), (B{'?', 'N', 18, 0}));
  EXPECT_EQ(g.send(cg::query('R')), (B{'?', 'R', 1, 0}));
  EXPECT_EQ(g.send(cg::query('T')), (B{'?', 'T', 0x04, 0x80, 0x00, 0x01, 0}));
  EXPECT_EQ(g.send(cg::query('A')), (B{'?', 'A', 0, 0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(g.send(cg::query('V')), (B{'?', 'V', 2, 1, 1, 3, 0}));
  EXPECT_EQ(g.send(cg::query('F')), (B{'?', 'F', 1, 0}));
  EXPECT_EQ(g.send(cg::query('J')), (B{'?', 'J', 1, 0}));
  for (char c : std::string("UDLWQY")) EXPECT_EQ(g.send(cg::query(c)), (B{'?', uint8_t(c), 0, 0}));
  EXPECT_EQ(g.send(cg::query('B')), (B{'?', 'B', 0, 0}));
  const B info = g.send(cg::query('i'));
  ASSERT_GE(info.size(), 3u);
  EXPECT_EQ(info.back(), 0);
  EXPECT_NE(std::string(info.begin(), info.end()).find("CyberGlove"), std::string::npos);
  B c{'?', 'C'};
  c.insert(c.end(), 18, 0);
  c.insert(c.end(), 18, 128);
  c.push_back(0);
  EXPECT_EQ(g.send(cg::query('C')), c);
  EXPECT_EQ(g.send(cg::query('Z')), (B{'e', '?', 0}));
  EXPECT_EQ(g.send({'Z'}), (B{'e', '?', 0}));
}

TEST(CyberGloveEmulator, LeftHanded22SensorGloveWithoutCyberTouch) {
  Glove g({.sensors = 22, .cybertouch = false, .right_handed = false});
  EXPECT_EQ(g.send(cg::query('P')), (B{'?', 'P', 0x01, 0x98, 0x00, 0}));
  EXPECT_EQ(g.send(cg::query('K')), (B{'?', 'K', 0x7F, 0xFF, 0x7F, 0}));
  EXPECT_EQ(g.send(cg::query('S')), (B{'?', 'S', 22, 0}));
  EXPECT_EQ(g.send(cg::query('R')), (B{'?', 'R', 0, 0}));
  EXPECT_EQ(g.send(cg::query('A')), (B{'e', '?', 0}));
  EXPECT_EQ(g.send(cg::actuators_all({1, 2, 3, 4, 5, 6})), (B{'e', '?', 0}));
  EXPECT_EQ(g.send({'G'}), record('G', 22));
  EXPECT_EQ(g.send({'G'}).size(), 24u);
}

TEST(CyberGloveEmulator, SetCommandsEchoTheirLetter) {
  Glove g;
  for (char c : std::string("UDFLJWQY")) {
    EXPECT_EQ(g.send({uint8_t(c), 1}), (B{uint8_t(c), 0})) << c;
    EXPECT_EQ(g.send({uint8_t(c), 2}), (B{'e', 'n', 0})) << c;
  }
  EXPECT_EQ(g.send(cg::query('P')), (B{'?', 'P', 0x07, 0xFD, 0x03, 0}));
  EXPECT_EQ(g.send({'N', 10}), (B{'N', 0}));
  EXPECT_EQ(g.send({'N', 19}), (B{'e', 'n', 0}));
  EXPECT_EQ(g.send({'N', 0}), (B{'e', 'n', 0}));
  EXPECT_EQ(g.send({'M', 0x80, 0x00, 0x00}), (B{'e', 'n', 0}));  // bit 7: no sensor
  EXPECT_EQ(g.send({'T', 0x0A, 0x00, 0x00, 0x01}), (B{'T', 0}));
  EXPECT_EQ(g.send(cg::query('T')), (B{'?', 'T', 0x0A, 0x00, 0x00, 0x01, 0}));
  EXPECT_EQ(g.emu.period_ticks(), 2560u);
  EXPECT_EQ(g.send({'T', 0, 0, 0, 1}), (B{'e', 'n', 0}));
  EXPECT_EQ(g.send({'B', 0x08}), (B{'B', 0}));
  EXPECT_EQ(g.send(cg::query('B')), (B{'?', 'B', 0, 0}));
  EXPECT_EQ(g.send({'P', 0x00, 0x10, 0x00}), (B{'P', 0}));
  EXPECT_EQ(g.send(cg::query('P')), (B{'?', 'P', 0x01, 0xD0, 0x02, 0}));
  EXPECT_EQ(g.emu.format().values, 10);
  EXPECT_FALSE(g.emu.format().status);
}

TEST(CyberGloveEmulator, AsciiForms) {
  Glove g;
  EXPECT_EQ(g.send(bytes("u 1\r")), nul("u"));
  EXPECT_EQ(g.send(bytes("t 2560 1\r")), nul("t"));
  EXPECT_EQ(g.send(cg::query('T')), (B{'?', 'T', 0x0A, 0x00, 0x00, 0x01, 0}));
  EXPECT_EQ(g.send(bytes("f 0\r")), nul("f"));
  EXPECT_EQ(g.send(cg::query('F')), (B{'?', 'F', 0, 0}));
  EXPECT_EQ(g.send(bytes("y 1\r")), nul("y"));  // ASCII external sync
  EXPECT_EQ(g.send(cg::query('P'))[3], 0x42 | 0x04 | 0x08 | 0x80);
  EXPECT_EQ(g.send(bytes("u 2\r")), nul("en"));
  EXPECT_EQ(g.send(bytes("n 30\r")), nul("en"));
  EXPECT_EQ(g.send(bytes("t 1152\r")), nul("en"));
  EXPECT_EQ(g.send(bytes("l x\r")), nul("en"));
  EXPECT_EQ(g.send(bytes("x 1\r")), nul("e?"));
  EXPECT_EQ(g.send(bytes("n 3\r")), nul("n"));
  EXPECT_EQ(g.send(bytes("g\r")), nul("g 10 11 12 129"));  // 3 values, status 0x81
  EXPECT_EQ(g.send(bytes("m 7\r")), nul("m"));
  EXPECT_EQ(g.send(cg::query('M')), (B{'?', 'M', 7, 0, 0, 0}));
}

TEST(CyberGloveEmulator, CommandsSplitAcrossReceives) {
  Glove g;
  const B cmds = [] {
    B c = cg::set_period(1152, 1);
    const B a = cg::actuators_all({1, 2, 3, 4, 5, 6});
    c.insert(c.end(), a.begin(), a.end());
    c.insert(c.end(), {'?', 'A', 'C', 'O', 0, 5, '^', 'c'});
    return c;
  }();
  B out;
  for (uint8_t b : cmds) {
    const B r = g.send({b});
    out.insert(out.end(), r.begin(), r.end());
  }
  EXPECT_EQ(out, (B{'t', 0, 'A', 0, '?', 'A', 1, 2, 3, 4, 5, 6, 0, 'C', 'O', 0}));
}

TEST(CyberGloveEmulator, CyberTouchActuators) {
  Glove g;
  EXPECT_EQ(g.send({0x41, 0x02, 0x01, 0xC8, 0x05, 0x40}), (B{'A', 0}));
  EXPECT_EQ(g.emu.actuators(), (std::array<uint8_t, 6>{0, 200, 0, 0, 0, 64}));
  EXPECT_EQ(g.send(cg::query('A')), (B{'?', 'A', 0, 200, 0, 0, 0, 64, 0}));
  EXPECT_EQ(g.send({'A', 0xFF, 1, 2, 3, 4, 5, 6}), (B{'A', 0}));
  EXPECT_EQ(g.emu.actuators(), (std::array<uint8_t, 6>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(g.send({'A', 0x01, 0x06, 0x10}), (B{'e', 'n', 0}));
  EXPECT_EQ(g.send({'A', 0x00}), (B{'A', 0}));
  EXPECT_EQ(g.emu.actuators(), (std::array<uint8_t, 6>{1, 2, 3, 4, 5, 6}));
}

TEST(CyberGloveEmulator, PolledRecordsWithStatusAndTimestamp) {
  Glove g;
  EXPECT_EQ(g.send({'G'}, ms(5)), record('G', 18));
  EXPECT_EQ(g.send({'G'}, ms(5)).size(), 20u);
  g.send({'U', 1});
  EXPECT_EQ(g.send({'G'}), record('G', 18, {0x81}));
  g.send({'D', 1});
  // 1 s = 115200 ticks = 0x0001C200: bytes 00 C2 01 00 -> flag 0x80 | bit0 | bit3.
  const B r = g.send({'G'}, ms(1000));
  EXPECT_EQ(r, record('G', 18, {0x89, 0x01, 0xC2, 0x01, 0x01, 0x81}));
  EXPECT_EQ(r.size(), 26u);
  EXPECT_EQ(g.times.back(), ms(1000));  // sampled at the command's time
  g.switch_on = true;
  EXPECT_EQ(g.send({'G'}, ms(1000)).at(24), 0x87);  // switch on lights the light (J=1)
  g.send({'J', 0});
  EXPECT_EQ(g.send({'G'}, ms(1000)).at(24), 0x83);
  g.send({'L', 1});
  EXPECT_EQ(g.send({'G'}, ms(1000)).at(24), 0x87);
  g.send({'W', 0});  // set switch state; the sampled switch has not changed since
  EXPECT_EQ(g.send({'G'}, ms(1000)).at(24), 0x85);
}

TEST(CyberGloveEmulator, MaskAndCountSelectValuesInBitOrder18) {
  Glove g;
  // Thumb group (bits 0..3) and carpus (bits 20..22): sensors 0..3 and 15..17.
  EXPECT_EQ(g.send(cg::set_mask(0x70000F)), (B{'M', 0}));
  EXPECT_EQ(g.send({'G'}), (B{'G', 10, 11, 12, 13, 25, 26, 27, 0}));
  EXPECT_EQ(g.emu.format().values, 7);
  g.send({'N', 5});
  EXPECT_EQ(g.send({'G'}), (B{'G', 10, 11, 12, 13, 25, 0}));
  // DIP bits (6, 10, 14, 18) do not exist on an 18-sensor glove: only bit 2 (thumb IJ).
  g.send({'N', 18});
  g.send(cg::set_mask(0x044444));
  EXPECT_EQ(g.send({'G'}), (B{'G', 12, 0}));
  // Middle group (bits 8, 9, 11 -> sensors 6, 7, 8) and wrist yaw (bit 22 -> sensor 17).
  g.send(cg::set_mask(0x400B00));
  EXPECT_EQ(g.send({'G'}), (B{'G', 16, 17, 18, 27, 0}));
}

TEST(CyberGloveEmulator, MaskAndCountSelectValuesInBitOrder22) {
  Glove g({.sensors = 22});
  g.send(cg::set_mask(0x044444));  // thumb IJ, index DIJ, middle DIJ, ring DIJ, pinky DIJ
  EXPECT_EQ(g.send({'G'}), (B{'G', 12, 16, 19, 23, 27, 0}));
  g.send(cg::set_mask(0x700080 | 0x0F00));  // bit 7 absent; middle group; carpus
  EXPECT_EQ(g.send({'G'}), (B{'G', 17, 18, 19, 20, 29, 30, 31, 0}));
  g.send({'N', 2});
  EXPECT_EQ(g.send({'G'}), (B{'G', 17, 18, 0}));
}

TEST(CyberGloveEmulator, HardwareOffsetAndGain) {
  Glove g;
  EXPECT_EQ(g.send(cg::hw_offset(0, 4)), (B{'C', 'O', 0}));   // 10 - 4 = 6
  EXPECT_EQ(g.send(cg::hw_gain(1, 64)), (B{'C', 'G', 0}));    // 11 * 64 / 128 = 5
  EXPECT_EQ(g.send(cg::hw_offset(2, 50)), (B{'C', 'O', 0}));  // 12 - 50 < 1 -> 1
  EXPECT_EQ(g.send(cg::hw_gain(3, 255)), (B{'C', 'G', 0}));   // 13 * 255 / 128 = 25
  EXPECT_EQ(g.send(cg::hw_gain(18, 1)), (B{'e', 'n', 0}));
  EXPECT_EQ(g.send({'C', 'X'}), (B{'e', '?', 0}));
  const B r = g.send({'G'});
  EXPECT_EQ(B(r.begin(), r.begin() + 6), (B{'G', 6, 5, 1, 25, 14}));
  const B q = g.send(cg::query('C'));
  ASSERT_EQ(q.size(), 2u + 36u + 1u);
  EXPECT_EQ(q[2], 4);
  EXPECT_EQ(q[4], 50);
  EXPECT_EQ(q[2 + 18 + 1], 64);
  EXPECT_EQ(q[2 + 18 + 3], 255);
  B offsets(18, 0), gains(18, 128);
  offsets[17] = 7;
  gains[16] = 0;
  EXPECT_EQ(g.send(cg::hw_calibration(offsets, gains)), (B{'C', 'A', 0}));
  const B r2 = g.send({'G'});
  EXPECT_EQ(r2[1], 10);
  EXPECT_EQ(r2[17], 1);  // gain 0 -> clamped to 1
  EXPECT_EQ(r2[18], 27 - 7);
}

TEST(CyberGloveEmulator, StreamsAtThePeriodFromInjectedTime) {
  Glove g;
  EXPECT_TRUE(g.send({'S'}, ms(3)).empty());
  EXPECT_TRUE(g.emu.streaming());
  EXPECT_EQ(g.emu.next_due(), ms(13));  // 1152 * 1 / 115200 s = 10 ms after S
  EXPECT_TRUE(g.advance(ms(12)).empty());
  B want;
  for (int k = 0; k < 3; ++k) {
    const B r = record('S', 18);
    want.insert(want.end(), r.begin(), r.end());
  }
  EXPECT_EQ(g.advance(ms(42)), want);
  EXPECT_EQ(g.times, (std::vector<Time>{ms(13), ms(23), ms(33)}));
  EXPECT_EQ(g.emu.next_due(), ms(43));
  // Stop with ^C: nothing more, even far later.
  EXPECT_EQ(g.send({cg::kAbort}, ms(50)), record('S', 18));  // the 43 ms record first
  EXPECT_FALSE(g.emu.streaming());
  EXPECT_EQ(g.emu.next_due(), kTimeMax);
  EXPECT_TRUE(g.advance(ms(10'000)).empty());
}

TEST(CyberGloveEmulator, StreamingPeriodIsExactFromK) {
  Glove g;
  g.send(cg::set_period_binary(2560, 1));  // 45 Hz: 22.222... ms
  g.send({'S'});
  g.advance(ms(1000));
  ASSERT_EQ(g.times.size(), 45u);
  EXPECT_EQ(g.times[0], Time{22'222'222});
  EXPECT_EQ(g.times[8], ms(200));  // 9 * 2560 / 115200 s exactly
  EXPECT_EQ(g.times[44], ms(1000));
}

TEST(CyberGloveEmulator, FastestStreamIsOneRecordTransmissionTime) {
  Glove g;
  g.send(cg::set_period(1152, 0));
  g.send({'S'});
  // 20 bytes * 10 bits at 115200 baud = 200 / 115200 s.
  EXPECT_EQ(g.emu.next_due(), Time{1'736'111});
  g.advance(ms(1000));
  EXPECT_EQ(g.times.size(), 576u);
}

TEST(CyberGloveEmulator, WhileStreamingOnlyActuatorsAndControlBytesAreHandled) {
  Glove g;
  g.send({'S'});
  EXPECT_TRUE(g.send({'?', 'G', 'G', 'U', 0x01}, ms(5)).empty());  // dropped
  B out = g.send({'A', 0x01, 0x00}, ms(15));                       // split 'A'
  EXPECT_EQ(out, record('S', 18));
  out = g.send({0xFF}, ms(15));
  EXPECT_EQ(out, (B{'A', 0}));
  EXPECT_EQ(g.emu.actuators()[0], 0xFF);
  EXPECT_FALSE(g.emu.format().status);
  EXPECT_EQ(g.send(bytes("^c"), ms(16)), B{});
  EXPECT_FALSE(g.emu.streaming());
  EXPECT_EQ(g.send({'?', 'G'}, ms(16)), (B{'?', 'G', 3, 0}));
}

TEST(CyberGloveEmulator, AsciiStream) {
  Glove g;
  g.send({'N', 2});
  g.send(bytes("s"));
  EXPECT_EQ(g.advance(ms(10)), nul("s 10 11"));
}

TEST(CyberGloveEmulator, Unplugged) {
  Glove g;
  g.emu.set_plugged(false);
  EXPECT_EQ(g.send(cg::query('G')), (B{'?', 'G', 1, 0}));
  EXPECT_EQ(g.send({'G'}), (B{'e', 'g', 0}));
  EXPECT_EQ(g.send({'S'}), (B{'e', 'g', 0}));
  EXPECT_FALSE(g.emu.streaming());
  EXPECT_EQ(g.send(cg::query('P')), (B{'?', 'P', 0x00, 0x58, 0x02, 0}));
  g.emu.set_plugged(true);
  g.send({'U', 1});
  g.send({'S'});
  g.emu.set_plugged(false);
  EXPECT_EQ(g.advance(ms(10)), (B{'e', 'g', 0}));
  g.emu.set_plugged(true);
  EXPECT_EQ(g.advance(ms(20)), record('S', 18, {0x81}));
}

// unplugged=record: a whole record, plugged-in bit clear, with 'e' 'g' before its NUL (VTi's and
// asr's form); the stream keeps running. ASCII records still get the bare error.
TEST(CyberGloveEmulator, UnpluggedAsAWholeRecord) {
  CyberGloveEmulator::Options o;
  o.variant.unplugged_record = true;
  Glove g(o);
  g.send({'U', 1});
  g.emu.set_plugged(false);
  EXPECT_EQ(g.send({'G'}), record('G', 18, {0x80, 'e', 'g'}));
  EXPECT_EQ(g.send(bytes("g")), (B{'e', 'g', 0}));
  g.send({'S'});
  EXPECT_TRUE(g.emu.streaming());
  EXPECT_EQ(g.advance(ms(10)), record('S', 18, {0x80, 'e', 'g'}));
}

// reply=: an ASCII set command acknowledged with its letter (default), echoed, or not at all;
// binary commands keep their letter.
TEST(CyberGloveEmulator, AsciiAcknowledgementForms) {
  using AsciiAck = CyberGloveEmulator::Variant::AsciiAck;
  const auto glove = [](AsciiAck a) {
    CyberGloveEmulator::Options o;
    o.variant.ascii_ack = a;
    return o;
  };
  Glove letter(glove(AsciiAck::kLetter)), echo(glove(AsciiAck::kEcho)),
      none(glove(AsciiAck::kNone));
  EXPECT_EQ(letter.send(bytes("t 1152 1\r")), nul("t"));
  EXPECT_EQ(echo.send(bytes("t 1152 1\r")), nul("t 1152 1\r"));
  EXPECT_EQ(none.send(bytes("t 1152 1\r")), B{});
  EXPECT_EQ(none.emu.period_ticks(), 1152u);
  EXPECT_EQ(none.send(bytes("t 0 1\r")), (B{'e', 'n', 0})) << "errors are still reported";
  EXPECT_EQ(echo.send({'U', 1}), nul("U"));
}

// extra=2: the CyberGlove II's two unexplained bytes after the status byte; t_order=lsb: binary
// T and ?T least significant byte first.
TEST(CyberGloveEmulator, ExtraBytesAndPeriodByteOrder) {
  CyberGloveEmulator::Options o;
  o.variant.extra_bytes = 2;
  o.variant.period_lsb_first = true;
  Glove g(o);
  EXPECT_EQ(g.send({'G'}), record('G', 18)) << "only with the status byte";
  g.send({'U', 1});
  EXPECT_EQ(g.send({'G'}), record('G', 18, {0x81, 0x01, 0x01}));
  EXPECT_EQ(g.send(cg::set_period_binary(0x0100, 0x0200)), nul("T"));
  EXPECT_EQ(g.emu.period_ticks(), 1u * 2u);  // read LSB first: w1 = 1, w2 = 2
  g.send(bytes("t 1152 1\r"));
  EXPECT_EQ(g.send(cg::query('T')), (B{'?', 'T', 0x80, 0x04, 0x01, 0x00, 0}));
}

TEST(CyberGloveEmulator, RebootBothFormsRestorePowerUp) {
  Glove g;
  g.send({'U', 1});
  g.send({'N', 4});
  g.send({'A', 0xFF, 9, 9, 9, 9, 9, 9});
  g.send({'S'});
  EXPECT_TRUE(g.send({cg::kReboot}, ms(5)).empty());
  EXPECT_FALSE(g.emu.streaming());
  EXPECT_TRUE(g.emu.rebooting());
  EXPECT_EQ(g.emu.next_due(), ms(1755));
  EXPECT_TRUE(g.send({'?', 'G'}, ms(1000)).empty());  // not listening
  EXPECT_EQ(g.advance(ms(1755)), (B{0x12, 0x0D, 0x0A, 0x00}));
  EXPECT_EQ(g.send({'G'}, ms(1755)), record('G', 18));  // N 18, no status
  EXPECT_EQ(g.emu.actuators(), (std::array<uint8_t, 6>{}));

  g.send({'D', 1});
  EXPECT_TRUE(g.send(bytes("^R"), ms(2000)).empty());
  EXPECT_EQ(g.advance(ms(3750)), (B{'^', 'R', 0x0D, 0x0A, 0x00}));
  EXPECT_FALSE(g.emu.format().timestamp);
  // The time stamp counts from the end of the reboot.
  g.send({'D', 1}, ms(3750));
  const B r = g.send({'G'}, ms(3750));
  EXPECT_EQ(B(r.begin() + 19, r.begin() + 24), (B{0x8F, 1, 1, 1, 1}));
}

TEST(CyberGloveEmulator, ReinitAndWhitespaceHaveNoReply) {
  Glove g;
  EXPECT_TRUE(g.send({cg::kReinit, '\r', '\n', ' '}).empty());
  EXPECT_TRUE(g.send(bytes("^i")).empty());
  EXPECT_EQ(g.send(bytes("^x")), (B{'e', '?', 0}));
}

// VTi's library: ^R, ?G, ?P, ?K, M = hardware mask, ?S, N.
TEST(CyberGloveEmulator, VtiInitSequence) {
  Glove g;
  cg::Parser p;
  std::vector<cg::Frame> f;
  auto exchange = [&](const B& cmd, Time t) {
    B out;
    g.emu.advance(t, out);
    g.emu.receive(cmd, t, out);
    p.feed(out, f);
  };
  exchange({cg::kReboot}, ms(0));
  exchange({}, ms(2500));
  p.expect_query('G');
  exchange(cg::query('G'), ms(2500));
  p.expect_query('P');
  exchange(cg::query('P'), ms(2501));
  p.expect_query('K');
  exchange(cg::query('K'), ms(2502));
  exchange(cg::set_mask(cg::kMask18), ms(2503));
  p.expect_query('S');
  exchange(cg::query('S'), ms(2504));
  exchange(cg::set('N', 18), ms(2505));
  ASSERT_EQ(f.size(), 7u);
  EXPECT_EQ(f[0].kind, cg::Frame::kRebooted);
  EXPECT_EQ(f[1].data, (B{3}));
  EXPECT_EQ(f[2].data, (B{0x01, 0xD8, 0x02}));
  EXPECT_TRUE(cg::decode_flags(std::span<const uint8_t, 3>(f[2].data.data(), 3)).cybertouch);
  EXPECT_EQ(cg::decode_mask(std::span<const uint8_t, 3>(f[3].data.data(), 3)), cg::kMask18);
  EXPECT_EQ(f[4].letters, "M");
  EXPECT_EQ(f[5].data, (B{18}));
  EXPECT_EQ(f[6].letters, "N");
  EXPECT_EQ(p.corrupt(), 0u);
}

// ViSTA: ^R, ?i, ?G, ?S, F1 J1 M N18 U1 D0 T S, then streamed records.
TEST(CyberGloveEmulator, VistaInitSequenceAndStream) {
  Glove g;
  B out;
  g.emu.receive(B{cg::kReboot}, ms(0), out);
  g.emu.advance(ms(1750), out);
  EXPECT_EQ(out, (B{0x12, 0x0D, 0x0A, 0x00}));
  out.clear();
  B cmds;
  for (const B& c : {cg::query('i'), cg::query('G'), cg::query('S'), cg::set('F', 1),
                     cg::set('J', 1), cg::set_mask(cg::kMask18), cg::set('N', 18), cg::set('U', 1),
                     cg::set('D', 0), cg::set_period_binary(1152, 1), B{'S'}}) {
    cmds.insert(cmds.end(), c.begin(), c.end());
  }
  g.emu.receive(cmds, ms(2000), out);
  g.emu.advance(ms(2050), out);
  cg::Parser p({.values = 18, .status = true});
  p.expect_query('i');
  p.expect_query('G');
  p.expect_query('S');
  std::vector<cg::Frame> f;
  p.feed(out, f);
  ASSERT_EQ(f.size(), 3u + 7u + 5u);
  EXPECT_EQ(f[0].kind, cg::Frame::kText);
  EXPECT_NE(std::string(f[0].data.begin(), f[0].data.end()).find("CyberGlove"), std::string::npos);
  EXPECT_EQ(f[1].data, (B{3}));
  EXPECT_EQ(f[2].data, (B{18}));
  std::string acks;
  for (int i = 3; i < 10; ++i) acks += f[size_t(i)].letters;
  EXPECT_EQ(acks, "FJMNUDT");
  const B want = record('S', 18);
  for (size_t i = 10; i < f.size(); ++i) {
    EXPECT_EQ(f[i].kind, cg::Frame::kRecord);
    EXPECT_EQ(f[i].record.header, 'S');
    EXPECT_EQ(f[i].record.values, B(want.begin() + 1, want.end() - 1));
    EXPECT_EQ(f[i].record.status, 0x81);
  }
  EXPECT_EQ(g.times.front(), ms(2010));
  EXPECT_EQ(p.corrupt(), 0u);
}

}  // namespace
}  // namespace tactus::devices
