// CyberGlove codec and host parser, checked against the brief's facts written as literal bytes.
#include <gtest/gtest.h>

#include <numeric>
#include <string>
#include <vector>

#include "components/devices/cyberglove_protocol.h"

namespace tactus::devices::cyberglove {
namespace {

using B = std::vector<uint8_t>;

B bytes(std::string_view s) {
  return {s.begin(), s.end()};
}

// 'G' 1 2 .. n [stamp] [status] NUL, built by hand.
B raw_record(uint8_t header, int n, uint8_t first = 1) {
  B r{header};
  for (int i = 0; i < n; ++i) r.push_back(uint8_t(first + i));
  r.push_back(0);
  return r;
}

std::vector<Frame> parse(Parser& p, const B& in) {
  std::vector<Frame> out;
  p.feed(in, out);
  return out;
}

TEST(CyberGloveProtocol, RecordSizesMatchTheBrief) {
  EXPECT_EQ(record_size({.values = 18}), 20);
  EXPECT_EQ(record_size({.values = 18, .status = true}), 21);
  EXPECT_EQ(record_size({.values = 18, .status = true, .timestamp = true}), 26);
  EXPECT_EQ(record_size({.values = 22}), 24);
  EXPECT_EQ(record_size({.values = 22, .status = true, .timestamp = true}), 30);
}

TEST(CyberGloveProtocol, EncodeRecordLayout) {
  Record r;
  r.header = 'S';
  r.status = 0x81;
  r.timestamp = 0x04030201;
  r.errors = "s";
  for (int i = 1; i <= 18; ++i) r.values.push_back(uint8_t(i));
  B out{0xAA};  // appends
  encode_record(r, out);
  B want{0xAA, 'S'};
  for (int i = 1; i <= 18; ++i) want.push_back(uint8_t(i));
  want.insert(want.end(), {0x80, 0x01, 0x02, 0x03, 0x04, 0x81, 'e', 's', 0x00});
  EXPECT_EQ(out, want);
  EXPECT_EQ(out.size() - 1, 26u + 2u);

  B plain;
  Record p;
  p.values = B(18, 100);
  encode_record(p, plain);
  EXPECT_EQ(plain.size(), 20u);
  EXPECT_EQ(plain.front(), 0x47);
  EXPECT_EQ(plain.back(), 0x00);
}

TEST(CyberGloveProtocol, EncodeAsciiRecord) {
  B out;
  Record r;
  r.header = 'g';
  r.values = {1, 76, 255};
  r.status = 0x83;
  encode_ascii_record(r, out);
  EXPECT_EQ(out, bytes(std::string("g 1 76 255 131") + '\0'));
}

TEST(CyberGloveProtocol, TimestampStuffsZeroBytes) {
  // 0x00120034: bytes LSB first 34 00 12 00 -> 34 01 12 01, flag bits 1 and 3 plus 0x80.
  const std::array<uint8_t, 5> want{0x8A, 0x34, 0x01, 0x12, 0x01};
  EXPECT_EQ(encode_timestamp(0x00120034), want);
  EXPECT_EQ(decode_timestamp(want), 0x00120034u);
  EXPECT_EQ(encode_timestamp(0), (std::array<uint8_t, 5>{0x8F, 1, 1, 1, 1}));
  EXPECT_EQ(encode_timestamp(0x01010101), (std::array<uint8_t, 5>{0x80, 1, 1, 1, 1}));
  EXPECT_EQ(decode_timestamp(std::array<uint8_t, 5>{0x8F, 1, 1, 1, 1}), 0u);
  EXPECT_EQ(decode_timestamp(std::array<uint8_t, 5>{0x80, 1, 1, 1, 1}), 0x01010101u);
  // Another constant bit (hardware may use one) decodes the same.
  EXPECT_EQ(decode_timestamp(std::array<uint8_t, 5>{0x1A, 0x34, 0x01, 0x12, 0x01}), 0x00120034u);
  EXPECT_FALSE(decode_timestamp(std::array<uint8_t, 5>{0x00, 1, 2, 3, 4}));
  EXPECT_FALSE(decode_timestamp(std::array<uint8_t, 5>{0x80, 1, 0, 3, 4}));
  for (uint32_t c : {0u, 1u, 0xFFu, 0x100u, 0xFF00FF00u, 0x00FF00FFu, 0xFFFFFFFFu, 123456789u}) {
    const auto e = encode_timestamp(c);
    for (uint8_t b : e) EXPECT_NE(b, 0);
    EXPECT_EQ(decode_timestamp(e), c);
  }
}

TEST(CyberGloveProtocol, StatusByte) {
  const GloveStatus s = decode_status(0x83);
  EXPECT_TRUE(s.connected);
  EXPECT_TRUE(s.wrist_switch);
  EXPECT_FALSE(s.light);
  EXPECT_TRUE(decode_status(0x84).light);
  EXPECT_EQ(encode_status({.connected = true, .wrist_switch = false, .light = true}), 0x85);
  EXPECT_EQ(encode_status({}), 0x80);
}

TEST(CyberGloveProtocol, ParameterFlags) {
  // Power-up, right-handed CyberTouch, glove in: byte0 bit0; byte1 switch-controls-light
  // (bit3), filter (bit4), right hand (bit6), valid (bit7); byte2 CyberTouch (bit1).
  const std::array<uint8_t, 3> power_up{0x01, 0xD8, 0x02};
  const ParamFlags f = decode_flags(power_up);
  EXPECT_TRUE(f.glove_in && f.switch_controls_light && f.filter && f.right_handed &&
              f.glove_valid && f.cybertouch);
  EXPECT_FALSE(f.switch_on || f.light_on || f.ext_sync_binary || f.ext_sync_ascii ||
               f.status_byte || f.timestamp || f.quantized);
  EXPECT_EQ(encode_flags(f), power_up);

  struct One {
    bool ParamFlags::*field;
    int byte, bit;
  };
  const One table[] = {{&ParamFlags::glove_in, 0, 0},
                       {&ParamFlags::switch_on, 0, 1},
                       {&ParamFlags::light_on, 0, 2},
                       {&ParamFlags::ext_sync_binary, 1, 0},
                       {&ParamFlags::ext_sync_ascii, 1, 1},
                       {&ParamFlags::status_byte, 1, 2},
                       {&ParamFlags::switch_controls_light, 1, 3},
                       {&ParamFlags::filter, 1, 4},
                       {&ParamFlags::timestamp, 1, 5},
                       {&ParamFlags::right_handed, 1, 6},
                       {&ParamFlags::glove_valid, 1, 7},
                       {&ParamFlags::quantized, 2, 0},
                       {&ParamFlags::cybertouch, 2, 1}};
  for (const One& o : table) {
    ParamFlags one;
    one.*o.field = true;
    std::array<uint8_t, 3> want{};
    want[size_t(o.byte)] = uint8_t(1 << o.bit);
    EXPECT_EQ(encode_flags(one), want) << o.byte << "." << o.bit;
    EXPECT_EQ(decode_flags(want), one);
  }
}

TEST(CyberGloveProtocol, MasksAndJointOrder) {
  EXPECT_EQ(encode_mask(kMask18), (std::array<uint8_t, 3>{0x3F, 0xBB, 0x7B}));
  EXPECT_EQ(encode_mask(kMask22), (std::array<uint8_t, 3>{0x7F, 0xFF, 0x7F}));
  EXPECT_EQ(decode_mask(std::array<uint8_t, 3>{0x3F, 0xBB, 0x7B}), kMask18);
  const std::vector<int> j18 = mask_joints(kMask18, 18);
  EXPECT_EQ(j18, std::vector<int>(kGlove18Sensors.begin(), kGlove18Sensors.end()));
  std::vector<int> all(22);
  std::iota(all.begin(), all.end(), 0);
  EXPECT_EQ(mask_joints(kMask22, 22), all);
  EXPECT_EQ(mask_joints(0xFFFFFF, 30), all);  // bits 7 and 23 never map to a joint
  EXPECT_EQ(mask_joints(kMask22, 3), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(joint_of_bit(7), -1);
  EXPECT_EQ(joint_of_bit(8), 7);    // middle MCP
  EXPECT_EQ(joint_of_bit(22), 21);  // wrist yaw
}

TEST(CyberGloveProtocol, CommandEncoders) {
  EXPECT_EQ(query('S'), (B{'?', 'S'}));
  EXPECT_EQ(set('F', 0), (B{'F', 0x00}));
  EXPECT_EQ(set_mask(kMask18), (B{'M', 0x3F, 0xBB, 0x7B}));
  EXPECT_EQ(set_period(1152, 1), bytes("t 1152 1\r"));
  EXPECT_EQ(set_period_binary(1152, 1), (B{'T', 0x04, 0x80, 0x00, 0x01}));
  EXPECT_EQ(ascii('u', {1}), bytes("u 1\r"));
  const std::pair<uint8_t, uint8_t> some[] = {{1, 200}, {5, 64}};
  EXPECT_EQ(actuators_some(some), (B{0x41, 0x02, 0x01, 0xC8, 0x05, 0x40}));
  EXPECT_EQ(actuators_all({0, 1, 2, 3, 4, 255}), (B{'A', 0xFF, 0, 1, 2, 3, 4, 255}));
  EXPECT_EQ(set_flags(decode_flags(std::array<uint8_t, 3>{0x01, 0xD8, 0x02})),
            (B{'P', 0x01, 0xD8, 0x02}));
  EXPECT_EQ(hw_offset(3, 10), (B{'C', 'O', 3, 10}));
  EXPECT_EQ(hw_gain(3, 64), (B{'C', 'G', 3, 64}));
  const uint8_t off[] = {1, 2}, gain[] = {3, 4};
  EXPECT_EQ(hw_calibration(off, gain), (B{'C', 'A', 1, 2, 3, 4}));
}

TEST(CyberGloveProtocol, ParserReadsRecordsWithOptions) {
  Parser p({.values = 18, .status = true, .timestamp = true});
  B in{'S'};
  for (int i = 0; i < 18; ++i) in.push_back(uint8_t(200 + i));
  in.insert(in.end(), {0x8A, 0x34, 0x01, 0x12, 0x01, 0x83, 0x00});
  const auto f = parse(p, in);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].kind, Frame::kRecord);
  EXPECT_EQ(f[0].record.header, 'S');
  ASSERT_EQ(f[0].record.values.size(), 18u);
  EXPECT_EQ(f[0].record.values[17], 217);
  EXPECT_EQ(f[0].record.timestamp, 0x00120034u);
  EXPECT_EQ(f[0].record.status, 0x83);
  EXPECT_EQ(p.corrupt(), 0u);
  EXPECT_EQ(p.resyncs(), 0u);
}

TEST(CyberGloveProtocol, ParserErrorPairs) {
  Parser p;
  B in = raw_record('G', 18);
  in.pop_back();
  in.insert(in.end(), {'e', 's', 'e', 'g', 0});  // record with two error pairs
  in.insert(in.end(), {'e', 'g', 0});            // plain error reply
  in.insert(in.end(), {'G', 'e', 'g', 0});       // header followed by an error only
  in.insert(in.end(), {'e', '?', 'e', 'n', 0});
  const auto f = parse(p, in);
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(f[0].kind, Frame::kRecord);
  EXPECT_EQ(f[0].record.errors, "sg");
  EXPECT_EQ(f[0].record.values.size(), 18u);
  EXPECT_EQ(f[1].kind, Frame::kError);
  EXPECT_EQ(f[1].letters, "g");
  EXPECT_EQ(f[2].kind, Frame::kError);
  EXPECT_EQ(f[2].letters, "g");
  EXPECT_EQ(f[3].letters, "?n");
  EXPECT_EQ(p.corrupt(), 0u);
}

TEST(CyberGloveProtocol, ParserToleratesTwoUnexplainedBytes) {
  Parser p({.values = 18, .status = true});
  B in = raw_record('S', 18);
  in.back() = 0x81;                      // status
  in.insert(in.end(), {0x7E, 0x33, 0});  // CyberGlove II: two unexplained bytes
  B three = in;
  three.insert(three.end() - 1, 0x44);
  auto f = parse(p, in);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].record.status, 0x81);
  EXPECT_TRUE(parse(p, three).empty());
  EXPECT_EQ(p.corrupt(), 1u);

  Parser strict({.values = 18, .status = true}, 0);
  EXPECT_TRUE(parse(strict, in).empty());
  EXPECT_EQ(strict.corrupt(), 1u);
}

TEST(CyberGloveProtocol, ParserAcksRebootAndText) {
  Parser p;
  B in{'A', 0, 'F', 0, 'C', 'A', 0, 't', 0, 0x12, 0x0D, 0x0A, 0, '^', 'R', 0x0D, 0x0A, 0};
  in.insert(in.end(), {'?', 'i', 'C', 'y', 'b', 'e', 'r', 'G', 'l', 'o', 'v', 'e', 0});
  const auto f = parse(p, in);
  ASSERT_EQ(f.size(), 7u);
  EXPECT_EQ(f[0].kind, Frame::kAck);
  EXPECT_EQ(f[0].letters, "A");
  EXPECT_EQ(f[1].letters, "F");
  EXPECT_EQ(f[2].letters, "CA");
  EXPECT_EQ(f[3].letters, "t");
  EXPECT_EQ(f[4].kind, Frame::kRebooted);
  EXPECT_EQ(f[5].kind, Frame::kRebooted);
  EXPECT_EQ(f[6].kind, Frame::kText);
  EXPECT_EQ(f[6].data, bytes("CyberGlove"));
  EXPECT_EQ(p.corrupt(), 0u);
}

TEST(CyberGloveProtocol, ParserQueryRepliesWithZeroData) {
  Parser p;
  p.expect_query('A');
  p.expect_query('P');
  p.expect_query('C', 4);
  const B in{'?',  'A', 0,   200, 0, 0, 0,   64,  0, '?', 'P', 0x01, 0xD8,
             0x00, 0,   '?', 'C', 0, 0, 128, 128, 0, '?', 'S', 18,   0};
  const auto f = parse(p, in);
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(f[0].kind, Frame::kQuery);
  EXPECT_EQ(f[0].letters, "A");
  EXPECT_EQ(f[0].data, (B{0, 200, 0, 0, 0, 64}));
  EXPECT_EQ(f[1].data, (B{0x01, 0xD8, 0x00}));
  EXPECT_EQ(f[2].data, (B{0, 0, 128, 128}));
  EXPECT_EQ(f[3].letters, "S");  // not announced, but its one data byte is non-zero
  EXPECT_EQ(f[3].data, (B{18}));
  EXPECT_EQ(p.corrupt(), 0u);
}

TEST(CyberGloveProtocol, ParserUnannouncedReplyNeverSwallowsARecord) {
  Parser p;
  B in{'?', 'A', 0, 200, 0, 0, 0, 64, 0};  // not announced: read to the first NUL, rejected
  const B rec = raw_record('S', 18);
  in.insert(in.end(), rec.begin(), rec.end());
  const auto f = parse(p, in);
  ASSERT_FALSE(f.empty());
  EXPECT_EQ(f.back().kind, Frame::kRecord);
  EXPECT_EQ(f.back().record.values.size(), 18u);
  EXPECT_GE(p.corrupt(), 1u);
}

TEST(CyberGloveProtocol, ParserAnnouncedReplyWithBadTerminatorResyncs) {
  Parser p;
  p.expect_query('A');
  B in{'?', 'A', 1, 2, 3, 4, 5, 6, 'x', 7, 0};  // terminator missing: skip to the next NUL
  const B rec = raw_record('S', 18);
  in.insert(in.end(), rec.begin(), rec.end());
  const auto f = parse(p, in);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].kind, Frame::kRecord);
  EXPECT_EQ(p.corrupt(), 1u);
  EXPECT_EQ(p.resyncs(), 11u);
}

TEST(CyberGloveProtocol, ParserAsciiRecord) {
  Parser p({.values = 22});
  std::string s = "g";
  for (int i = 0; i < 22; ++i) s += " " + std::to_string(i + 1);
  B in = bytes(s);
  in.push_back(0);
  const auto f = parse(p, in);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].record.header, 'g');
  EXPECT_EQ(f[0].record.values.size(), 22u);
  EXPECT_EQ(f[0].record.values[21], 22);
  const B bad{'g', ' ', '1', ' ', '0', ' ', '3', 0};  // a value of 0, and too few
  EXPECT_TRUE(parse(p, bad).empty());
  EXPECT_EQ(p.corrupt(), 1u);
}

// Five streamed records, values 1..18 with header 'S'; record k's first value is 10 * k + 1.
B five_records() {
  B s;
  for (int k = 0; k < 5; ++k) {
    const B r = raw_record('S', 18, uint8_t(10 * k + 1));
    s.insert(s.end(), r.begin(), r.end());
  }
  return s;
}

std::vector<int> firsts(const std::vector<Frame>& f) {
  std::vector<int> v;
  for (const Frame& x : f) {
    EXPECT_EQ(x.kind, Frame::kRecord);
    EXPECT_EQ(x.record.values.size(), 18u);
    v.push_back(x.record.values[0]);
  }
  return v;
}

TEST(CyberGloveProtocol, ParserResyncInsertedZero) {
  B s = five_records();
  s.insert(s.begin() + 20 * 2 + 6, 0);  // inside record 2, after its 5th value
  Parser p;
  EXPECT_EQ(firsts(parse(p, s)), (std::vector<int>{1, 11, 31, 41}));
  EXPECT_EQ(p.corrupt(), 2u);  // the head and the tail of record 2
  EXPECT_EQ(p.resyncs(), 21u);
}

TEST(CyberGloveProtocol, ParserResyncClobberedHeader) {
  B s = five_records();
  s[20 * 3] = 0x05;
  Parser p;
  EXPECT_EQ(firsts(parse(p, s)), (std::vector<int>{1, 11, 21, 41}));
  EXPECT_EQ(p.corrupt(), 1u);
  EXPECT_EQ(p.resyncs(), 20u);
}

// A damaged terminator costs its own record only: the next clean record is still delivered.
TEST(CyberGloveProtocol, ParserResyncLostTerminator) {
  B s = five_records();
  s[20 * 1 + 19] = 0x2A;  // record 1 and 2 merge
  Parser p;
  EXPECT_EQ(firsts(parse(p, s)), (std::vector<int>{1, 21, 31, 41}));
  EXPECT_EQ(p.corrupt(), 1u);
  EXPECT_EQ(p.resyncs(), 20u);  // record 1 and its stand-in terminator
}

TEST(CyberGloveProtocol, ParserResyncDroppedTerminator) {
  B s = five_records();
  s.erase(s.begin() + 20 * 2 + 19);  // record 2 loses its NUL
  Parser p;
  EXPECT_EQ(firsts(parse(p, s)), (std::vector<int>{1, 11, 31, 41}));
  EXPECT_EQ(p.corrupt(), 1u);
  EXPECT_EQ(p.resyncs(), 19u);
}

// The terminator damaged into a header letter: of the two records the segment could end with,
// the shortest is the real one (the longer would pass with one "unexplained" byte).
TEST(CyberGloveProtocol, ParserResyncTerminatorDamagedIntoAHeader) {
  B s = five_records();
  s[20 * 0 + 19] = 'S';
  Parser p;
  const auto f = parse(p, s);
  EXPECT_EQ(firsts(f), (std::vector<int>{11, 21, 31, 41}));
  EXPECT_EQ(f[0].record.values.back(), 28);
  EXPECT_EQ(p.corrupt(), 1u);
}

// With the status byte on, and a header-like value byte ('G' = 71) inside the record that
// follows the damage: that byte starts no record (too short), the real header does.
TEST(CyberGloveProtocol, ParserResyncWithStatusByteAndHeaderLikeValues) {
  B s;
  Record r;
  r.header = 'G';
  r.status = 0x81;
  for (uint8_t first : {uint8_t(60), uint8_t(70), uint8_t(80)}) {
    r.values.resize(18);
    std::iota(r.values.begin(), r.values.end(), first);  // 70..87 holds 'G'
    encode_record(r, s);
  }
  s[20] = 0x47;  // record 0's terminator damaged into 'G'
  Parser p({.values = 18, .status = true});
  const auto f = parse(p, s);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].record.values.front(), 70);
  EXPECT_EQ(f[0].record.status, 0x81);
  EXPECT_EQ(f[1].record.values.front(), 80);
  EXPECT_EQ(p.corrupt(), 1u);
}

// Only a record is recovered from a damaged segment: a reply merged into a record stays lost
// (a value byte could look like an acknowledgement).
TEST(CyberGloveProtocol, ParserResyncRecoversRecordsOnly) {
  B s = raw_record('S', 18);
  s.back() = 0x2A;
  s.insert(s.end(), {'C', 'A', 0});  // more than the two unexplained bytes a record may carry
  Parser p;
  EXPECT_TRUE(parse(p, s).empty());
  EXPECT_EQ(p.corrupt(), 1u);
}

// VTi and asr read "glove unplugged" as 'e' 'g' after a whole record, before its NUL: the
// parser delivers the record with the error, and the host decides it is not a sample.
TEST(CyberGloveProtocol, ParserRecordWithGloveUnplugged) {
  Record r;
  r.header = 'G';
  r.values = B(18, 9);
  r.status = 0x80;  // plugged-in bit clear
  r.errors = "g";
  B in;
  encode_record(r, in);
  Parser p({.values = 18, .status = true});
  const auto f = parse(p, in);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].kind, Frame::kRecord);
  EXPECT_EQ(f[0].record.errors, "g");
  EXPECT_FALSE(decode_status(*f[0].record.status).connected);
}

// An ASCII set command is acknowledged with its letter, or echoed whole (with CR, CR LF or
// neither); 'g' / 's' / 'y' followed by a blank are ASCII records first.
TEST(CyberGloveProtocol, ParserAsciiCommandEchoes) {
  Parser p({.values = 2});
  B in = bytes("t 1152 1\r");
  in.push_back(0);
  for (std::string_view echo : {"u 1\r\n", "t 1152 1", "y 1\r", "t"}) {
    in.insert(in.end(), echo.begin(), echo.end());
    in.push_back(0);
  }
  in.insert(in.end(), {'y', ' ', '1', ' ', '2', 0});  // an ASCII external-sync record
  const auto f = parse(p, in);
  ASSERT_EQ(f.size(), 6u);
  for (size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(f[i].kind, Frame::kAck) << i;
    EXPECT_EQ(f[i].letters, std::string(1, "tutyt"[i]));
  }
  EXPECT_EQ(f[5].kind, Frame::kRecord);
  // Not an echo: a letter that is no set command, or other characters in it.
  EXPECT_TRUE(parse(p, bytes(std::string("v 1\r\0t 1x\0", 10))).empty());
  EXPECT_EQ(p.corrupt(), 2u);
}

TEST(CyberGloveProtocol, ParserStrayNulsAndGarbage) {
  B s{0, 0, 0x99, 0x98, 0};
  const B r = raw_record('S', 18);
  s.insert(s.end(), r.begin(), r.end());
  Parser p;
  EXPECT_EQ(parse(p, s).size(), 1u);
  EXPECT_EQ(p.corrupt(), 1u);
  EXPECT_EQ(p.resyncs(), 5u);
}

TEST(CyberGloveProtocol, ParserSplitFeedingAtEveryBoundary) {
  const RecordFormat fmt{.values = 18, .status = true, .timestamp = true};
  B s;
  Record r;
  r.header = 'S';
  r.values = B(18, 77);
  r.status = 0x85;
  r.timestamp = 0x00010000;
  encode_record(r, s);
  s.insert(s.end(), {'?', 'A', 0, 200, 0, 0, 0, 64, 0, 'A', 0, 'e', 'g', 0, 0x12, 0x0D, 0x0A, 0});
  r.errors = "s";
  r.header = 'G';
  encode_record(r, s);
  s.insert(s.end(), {'?', 'i', 'h', 'i', 0, 'C', 'O', 0});
  auto kinds = [](const std::vector<Frame>& f) {
    std::string k;
    for (const Frame& x : f) k += char('0' + x.kind);
    return k;
  };
  auto run_announced = [&](std::vector<size_t> cuts) {
    Parser p(fmt);
    p.expect_query('A');
    p.expect_query('i');
    std::vector<Frame> out;
    size_t at = 0;
    cuts.push_back(s.size());
    for (size_t c : cuts) {
      p.feed(std::span<const uint8_t>(s).subspan(at, c - at), out);
      at = c;
    }
    EXPECT_EQ(p.corrupt(), 0u);
    EXPECT_EQ(p.resyncs(), 0u);
    return out;
  };
  const auto whole = run_announced({});
  ASSERT_EQ(kinds(whole), "02134051");  // record, ?A, ack, error, reboot, record, ?i, ack
  EXPECT_EQ(whole[1].data, (B{0, 200, 0, 0, 0, 64}));
  EXPECT_EQ(whole[5].record.errors, "s");
  EXPECT_EQ(whole[5].record.timestamp, 0x00010000u);
  EXPECT_EQ(whole[7].letters, "CO");
  for (size_t cut = 1; cut < s.size(); ++cut) {
    const auto f = run_announced({cut});
    ASSERT_EQ(kinds(f), kinds(whole)) << "cut at " << cut;
    EXPECT_EQ(f[1].data, whole[1].data);
    EXPECT_EQ(f[5].record.values, whole[5].record.values);
  }
  std::vector<size_t> every(s.size() - 1);
  std::iota(every.begin(), every.end(), size_t(1));
  EXPECT_EQ(kinds(run_announced(every)), kinds(whole));
}

}  // namespace
}  // namespace tactus::devices::cyberglove
