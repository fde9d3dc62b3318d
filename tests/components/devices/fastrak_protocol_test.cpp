// The FASTRAK codec against the protocol's facts (docs/devices.md, "FASTRAK records" and
// "FASTRAK 16-bit items"): record sizes, the 16-bit worked example, ASCII and float layouts,
// the status record, the rotation convention, units, and the parser's resynchronisation.
#include "components/devices/fastrak_protocol.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace tactus::devices::fastrak {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<uint8_t> bytes(std::string_view s) {
  return {s.begin(), s.end()};
}
std::string text(const std::vector<uint8_t>& b) {
  return {b.begin(), b.end()};
}

TEST(FastrakProtocol, RecordSizesFromTheBrief) {
  EXPECT_EQ(record_size({false, false, {2, 4, 1}}), 47u);
  EXPECT_EQ(record_size({true, false, {2, 4, 1}}), 29u);
  EXPECT_EQ(record_size({true, false, {2, 11, 0}}), 32u);
  EXPECT_EQ(record_size({false, false, {2, 0, 4, 1}}), 48u);
  EXPECT_EQ(record_size({false, false, {2, 4, 16, 1}}), 3u + 21 + 21 + 2 + 2);
  EXPECT_EQ(record_size({true, false, {18, 19, 20, 1}}), 3u + 6 + 6 + 8 + 2);
  EXPECT_EQ(record_size({false, false, {52, 61, 51}}), 3u + 39 + 52 + 2);
  EXPECT_EQ(record_size({false, false, {5, 6, 7, 11}}), 3u + 21 * 3 + 28);
}

TEST(FastrakProtocol, SixteenBitWorkedExample) {
  // -1234 counts -> 14-bit 0x3B2E -> bytes 0x2E, 0x76 (0xAE when first) -> -45.19 cm.
  EXPECT_EQ(encode14(-1234, false), (std::array<uint8_t, 2>{0x2E, 0x76}));
  EXPECT_EQ(encode14(-1234, true), (std::array<uint8_t, 2>{0xAE, 0x76}));
  EXPECT_EQ(decode14(0x2E, 0x76), -1234);
  EXPECT_EQ(decode14(0xAE, 0x76), -1234);

  Parser parser;
  parser.set_format(1, {true, true, {18}});
  const std::vector<uint8_t> rec = {'0', '1', ' ', 0xAE, 0x76, 0x2E, 0x76, 0x00, 0x00};
  std::vector<Record> out;
  parser.feed(rec, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR((*out[0].position)[0], -45.19, 0.005);
  EXPECT_NEAR((*out[0].position)[1], -45.19, 0.005);
  EXPECT_EQ((*out[0].position)[2], 0.0);

  // Encoding -45.19 cm in cm mode gives back exactly those bytes.
  Record r;
  r.position = {-45.19, -45.19, 0};
  std::vector<uint8_t> enc;
  encode_record({true, true, {18}}, r, enc);
  EXPECT_EQ(enc, rec);
}

TEST(FastrakProtocol, SixteenBitSignExtensionAndScales) {
  EXPECT_EQ(decode14(0x00, 0x40), -8192);  // bit 13 is the sign
  EXPECT_EQ(decode14(0x7F, 0x3F), 8191);
  EXPECT_EQ(decode14(0x7F, 0x7F), -1);
  EXPECT_EQ(decode14(0x81, 0x00), 1);  // bit 7 is not data
  EXPECT_EQ(encode14(20000, false), encode14(8191, false));
  EXPECT_EQ(encode14(-20000, false), (std::array<uint8_t, 2>{0x00, 0x40}));

  // Full scale 8192 counts: 180 deg, 1.0, 300 cm, and 118.11 in in inch mode (ASSUMPTION: inch
  // mode keeps the physical range; docs/devices.md, "Assumptions and decisions").
  Record r;
  r.euler_deg = {90.0, -180.0, 0.0};
  r.quaternion = {0.5, -0.5, 0.25, 0};
  r.position = {118.11 / 2, 0, 0};
  std::vector<uint8_t> enc;
  encode_record({true, false, {18, 19, 20}}, r, enc);
  ASSERT_EQ(enc.size(), 3u + 6 + 6 + 8);
  EXPECT_EQ(decode14(enc[3], enc[4]), 4096);     // half of 118.11 in
  EXPECT_EQ(decode14(enc[9], enc[10]), 4096);    // 90 deg
  EXPECT_EQ(decode14(enc[11], enc[12]), -8192);  // -180 deg
  EXPECT_EQ(decode14(enc[15], enc[16]), 4096);   // 0.5
  EXPECT_EQ(decode14(enc[17], enc[18]), -4096);
  EXPECT_EQ(decode14(enc[19], enc[20]), 2048);
  EXPECT_GE(enc[3], 0x80);  // sync bit on the first 16-bit byte only
  for (size_t i = 4; i < enc.size(); ++i) EXPECT_LT(enc[i], 0x80) << i;
}

TEST(FastrakProtocol, AsciiFieldsAreSevenCharacters) {
  Record r;
  r.station = 2;
  r.position = {12.34, -5.6, 0.0};
  r.euler_deg = {-179.99, 0.5, 90.0};
  std::vector<uint8_t> enc;
  encode_record({false, false, {2, 4, 1}}, r, enc);
  EXPECT_EQ(text(enc), "02   12.34  -5.60   0.00-179.99   0.50  90.00\r\n");

  Record q;
  q.quaternion = {0.7071, -0.7071, 0.0, 1.0};
  enc.clear();
  encode_record({false, false, {11, 0}}, q, enc);
  EXPECT_EQ(text(enc), "01  0.7071-0.7071 0.0000 1.0000 ");  // W first

  // Values that do not fit the field saturate instead of widening it.
  Record big;
  big.position = {1234.5, -5000, 0};
  enc.clear();
  encode_record({false, false, {2}}, big, enc);
  EXPECT_EQ(text(enc), "01  999.99-999.99   0.00");
}

TEST(FastrakProtocol, AsciiParsedByWidthWhenFieldsTouch) {
  Parser parser;
  parser.set_format(1, {false, false, {2, 4, 11, 1}});
  // Sign in the first column, leading zeros and '+' are accepted as well.
  const auto rec =
      bytes("01x-123.45-100.00+012.34-179.99-090.00 180.00-0.5000 0.5000-1.0000+0.0001\r\n");
  std::vector<Record> out;
  parser.feed(rec, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].error, 'x');
  EXPECT_EQ(*out[0].position, (std::array<double, 3>{-123.45, -100.0, 12.34}));
  EXPECT_EQ(*out[0].euler_deg, (std::array<double, 3>{-179.99, -90.0, 180.0}));
  EXPECT_EQ(*out[0].quaternion, (std::array<double, 4>{-0.5, 0.5, -1.0, 0.0001}));
  EXPECT_FALSE(out[0].cosines);
  EXPECT_EQ(parser.corrupt(), 0u);

  // A field whose point is out of place is rejected.
  const auto bad =
      bytes("01 -12.345-100.00+012.34-179.99-090.00 180.00-0.5000 0.5000-1.0000+0.0001\r\n");
  parser.feed(bad, out);
  EXPECT_EQ(out.size(), 1u);
  EXPECT_EQ(parser.corrupt(), 1u);
}

TEST(FastrakProtocol, ExtendedAsciiField) {
  Record r;
  r.position = {12.5, -0.001234567, 0};
  std::vector<uint8_t> enc;
  encode_record({false, false, {52}}, r, enc);
  EXPECT_EQ(text(enc), "01  1.25000E+01 -1.23457E-03  0.00000E+00 ");
  Parser parser;
  parser.set_format(1, {false, false, {52}});
  std::vector<Record> out;
  parser.feed(enc, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_DOUBLE_EQ((*out[0].position)[0], 12.5);
  EXPECT_DOUBLE_EQ((*out[0].position)[1], -1.23457e-3);
}

TEST(FastrakProtocol, BinaryFloatsAreLittleEndianWithQuaternionWFirst) {
  Record r;
  r.position = {1.0, -2.0, 0.5};
  r.quaternion = {1.0, 0.0, 0.0, -2.0};
  std::vector<uint8_t> enc;
  encode_record({true, false, {2, 11, 0}}, r, enc);
  const std::vector<uint8_t> expect = {
      '0',  '1',  ' ',                                       // header
      0x00, 0x00, 0x80, 0x3F, 0x00, 0x00, 0x00, 0xC0,        // 1.0f, -2.0f
      0x00, 0x00, 0x00, 0x3F,                                // 0.5f
      0x00, 0x00, 0x80, 0x3F, 0x00, 0x00, 0x00, 0x00,        // w = 1, x = 0
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xC0, ' '};  // y = 0, z = -2, space
  EXPECT_EQ(enc, expect);

  Parser parser;
  parser.set_format(1, {true, false, {2, 11, 0}});
  std::vector<Record> out;
  parser.feed(enc, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0], r);
}

TEST(FastrakProtocol, NonFiniteFloatIsRejected) {
  Parser parser;
  parser.set_format(1, {true, false, {2, 0}});
  std::vector<uint8_t> rec = {'0', '1', ' ', 0, 0, 0xC0, 0x7F, 0, 0, 0, 0, 0, 0, 0, 0, ' '};
  std::vector<Record> out;
  parser.feed(rec, out);
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(parser.corrupt(), 1u);
  rec[6] = 0x3F;  // 1.5f
  parser.feed(rec, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ((*out[0].position)[0], 1.5);
}

TEST(FastrakProtocol, StatusRecordLayout) {
  Status s;
  s.station = 1;
  s.binary = true;
  s.continuous = true;
  s.station_map = 3;
  s.firmware = "3.00";
  s.system_id = "FASTRAK";
  const std::string enc = encode_status(s);
  ASSERT_EQ(enc.size(), 55u);
  //                 2 st S flags BIT  blank ID map 2 blanks firmware(6)  system ID (32)    CR LF
  EXPECT_EQ(enc, std::string("21S3F9") + "   " + " " + "F3" + "3" + "  " + "3.00  " + "FASTRAK" +
                     std::string(25, ' ') + "\r\n");
  const auto d = decode_status(enc);
  ASSERT_TRUE(d);
  EXPECT_TRUE(d->binary);
  EXPECT_FALSE(d->centimetres);
  EXPECT_FALSE(d->compensation);
  EXPECT_TRUE(d->continuous);
  EXPECT_EQ(d->station_map, 3);
  EXPECT_EQ(d->firmware, "3.00  ");
  EXPECT_EQ(d->system_id.substr(0, 7), "FASTRAK");
  s.binary = false;
  s.centimetres = true;
  s.compensation = true;
  s.continuous = false;
  EXPECT_EQ(encode_status(s).substr(3, 3), "3F6");
  EXPECT_FALSE(decode_status(enc.substr(0, 54)));
  EXPECT_FALSE(decode_status("2 S" + enc.substr(3)));
}

TEST(FastrakProtocol, FromPoseUsesDeviceUnitsAndTheManualsCosines) {
  Pose pose;
  pose.p_m = {0.0254, 0.254, -1.0};
  const double az = 30 * kPi / 180, el = 20 * kPi / 180, roll = -40 * kPi / 180;
  pose.q = to_quat(quat_from_euler({az, el, roll}, kTrackerEuler));
  for (double& c : pose.q) c = -c;  // same rotation, w < 0: reported with w >= 0
  const Record in = from_pose(pose, ' ', {false, false, {2, 4, 5, 6, 7, 11}});
  EXPECT_NEAR((*in.position)[0], 1.0, 1e-12);
  EXPECT_NEAR((*in.position)[1], 10.0, 1e-12);
  EXPECT_NEAR((*in.position)[2], -1.0 / 0.0254, 1e-9);
  EXPECT_NEAR((*in.euler_deg)[0], 30, 1e-9);
  EXPECT_NEAR((*in.euler_deg)[1], 20, 1e-9);
  EXPECT_NEAR((*in.euler_deg)[2], -40, 1e-9);
  EXPECT_GT((*in.quaternion)[0], 0);
  // Manual: X cosines = cA cE, sA cE, -sE; Z row third component = cE cR.
  const auto& c = *in.cosines;
  EXPECT_NEAR(c[0][0], std::cos(az) * std::cos(el), 1e-12);
  EXPECT_NEAR(c[0][1], std::sin(az) * std::cos(el), 1e-12);
  EXPECT_NEAR(c[0][2], -std::sin(el), 1e-12);
  EXPECT_NEAR(c[1][2], std::cos(el) * std::sin(roll), 1e-12);
  EXPECT_NEAR(c[2][2], std::cos(el) * std::cos(roll), 1e-12);

  const Record cm = from_pose(pose, ' ', {false, true, {2}});
  EXPECT_NEAR((*cm.position)[0], 2.54, 1e-12);
  EXPECT_NEAR((*cm.position)[2], -100.0, 1e-12);
  EXPECT_FALSE(cm.euler_deg);
}

TEST(FastrakProtocol, ToSampleConvertsInchesAndCentimetres) {
  Record r;
  r.error = 'x';
  r.position = {10.0, -20.0, 1.0};
  r.euler_deg = {90.0, 0.0, 0.0};
  const TrackerSample in = to_sample(r, false);
  EXPECT_NEAR(in.p_m[0], 0.254, 1e-15);
  EXPECT_NEAR(in.p_m[1], -0.508, 1e-15);
  EXPECT_NEAR(in.euler_rad[0], kPi / 2, 1e-15);
  EXPECT_NEAR(in.q[0], std::sqrt(0.5), 1e-15);  // from Euler: 90 deg about Z
  EXPECT_NEAR(in.q[3], std::sqrt(0.5), 1e-15);
  EXPECT_EQ(in.error, 'x');
  const TrackerSample cm = to_sample(r, true);
  EXPECT_NEAR(cm.p_m[0], 0.1, 1e-15);
  EXPECT_NEAR(cm.p_m[2], 0.01, 1e-15);

  Record q;  // VRPN's 2,11,0: quaternion only; it is normalised and gives the Euler angles
  q.quaternion = {0.0, 0.0, 0.0, 2.0};
  const TrackerSample s = to_sample(q, false);
  EXPECT_EQ(s.q, (std::array<double, 4>{0, 0, 0, 1}));
  EXPECT_NEAR(std::fabs(s.euler_rad[0]), kPi, 1e-12);
}

// A stream of binary 2,11,0 records for two stations.
std::vector<std::vector<uint8_t>> binary_records(int n, std::vector<Record>& truth) {
  std::vector<std::vector<uint8_t>> recs;
  for (int i = 0; i < n; ++i) {
    Record r;
    r.station = 1 + i % 2;
    r.position = {1.0 + i, -2.5 * i, 10.25};
    r.quaternion = {1.0, 0.0, 0.0, 0.0};
    truth.push_back(r);
    recs.emplace_back();
    encode_record({true, false, {2, 11, 0}}, r, recs.back());
  }
  return recs;
}

TEST(FastrakProtocol, ParserResynchronisesAfterCorruption) {
  std::vector<Record> truth;
  auto recs = binary_records(12, truth);
  recs[3][0] = 'X';                     // header byte clobbered
  recs[6].erase(recs[6].begin() + 10);  // a byte dropped
  std::vector<uint8_t> stream;
  for (size_t i = 0; i < recs.size(); ++i) {
    if (i == 9) stream.insert(stream.end(), {0x30, 0x31, 0xFF, 0x20, 0x0D, 0x0A, 0x32});  // garbage
    stream.insert(stream.end(), recs[i].begin(), recs[i].end());
  }
  std::vector<Record> expect;
  for (size_t i = 0; i < truth.size(); ++i)
    if (i != 3 && i != 6) expect.push_back(truth[i]);

  auto run = [&](const std::vector<std::vector<uint8_t>>& chunks) {
    Parser p;
    p.set_format(1, {true, false, {2, 11, 0}});
    p.set_format(2, {true, false, {2, 11, 0}});
    std::vector<Record> out;
    for (const auto& c : chunks) p.feed(c, out);
    EXPECT_EQ(out, expect);
    EXPECT_EQ(p.corrupt(), 3u);
    EXPECT_EQ(p.resyncs(), 32u + 31u + 7u);  // the two damaged records and the garbage
    EXPECT_EQ(p.records(), expect.size());
  };
  run({stream});
  for (size_t k = 0; k <= stream.size(); ++k)
    run({{stream.begin(), stream.begin() + k}, {stream.begin() + k, stream.end()}});
  std::vector<std::vector<uint8_t>> single;
  for (uint8_t b : stream) single.push_back({b});
  run(single);
}

TEST(FastrakProtocol, ParserResynchronisesAsciiAndDeliversReplies) {
  const Format f{false, false, {2, 4, 1}};
  std::vector<uint8_t> stream;
  std::vector<Record> truth;
  for (int i = 0; i < 6; ++i) {
    Record r;
    r.station = 1;
    r.position = {1.5 * i, -2.25, 0.0};
    r.euler_deg = {10.0 * i, 0.0, -5.0};
    truth.push_back(r);
    std::vector<uint8_t> rec;
    encode_record(f, r, rec);
    if (i == 2) rec[10] = 'q';              // a digit clobbered
    if (i == 4) rec[rec.size() - 1] = ' ';  // the LF clobbered
    stream.insert(stream.end(), rec.begin(), rec.end());
    if (i == 0) {
      const std::string err = encode_command_error({"Z", -99, 1, 0, 0});
      stream.insert(stream.end(), err.begin(), err.end());
    }
  }
  Parser p;
  p.set_format(1, f);
  std::vector<Record> out;
  std::vector<Reply> replies;
  for (size_t k = 0; k < stream.size(); k += 5)
    p.feed(std::span(stream).subspan(k, std::min<size_t>(5, stream.size() - k)), out, replies);
  ASSERT_EQ(out.size(), 4u);
  EXPECT_EQ(out[0], truth[0]);
  EXPECT_EQ(out[1], truth[1]);
  EXPECT_EQ(out[2], truth[3]);
  EXPECT_EQ(out[3], truth[5]);
  EXPECT_EQ(p.corrupt(), 2u);
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(replies[0].command, 'E');
  EXPECT_EQ(replies[0].station, ' ');
  const auto e = decode_command_error(replies[0].text);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code, -99);
  EXPECT_EQ(e->command, "Z");
}

TEST(FastrakProtocol, ParserRejectsUnconfiguredStationsAndBadSyncBits) {
  Parser p;
  p.set_format(1, {true, false, {18, 19, 1}});
  Record r;
  r.station = 1;
  r.position = {10, -20, 30};
  r.euler_deg = {45, -45, 90};
  std::vector<uint8_t> good;
  encode_record({true, false, {18, 19, 1}}, r, good);
  std::vector<uint8_t> bad_sync = good;
  bad_sync[6] |= 0x80;  // a non-first 16-bit byte with bit 7 set
  std::vector<uint8_t> no_sync = good;
  no_sync[3] &= 0x7F;  // the first 16-bit byte without its sync bit
  std::vector<uint8_t> station2 = good;
  station2[1] = '2';
  std::vector<Record> out;
  for (const auto* rec : {&bad_sync, &no_sync, &station2, &good}) p.feed(*rec, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR((*out[0].position)[1], -20, 300 / 2.54 / 8192);
  EXPECT_NEAR((*out[0].euler_deg)[2], 90, 180.0 / 8192);
  EXPECT_EQ(p.corrupt(), 1u);  // one loss of sync: the parser hunts until the good record
  EXPECT_THROW(p.set_format(5, {}), std::invalid_argument);
  EXPECT_THROW(p.set_format(1, {false, false, {2, 9}}), std::invalid_argument);
}

TEST(FastrakProtocol, ReplyLengthIsBounded) {
  Parser p;
  const std::string longest = "21X" + std::string(kMaxReplyBytes - 5, 'a') + "\r\n";
  const std::string too_long = "21X" + std::string(kMaxReplyBytes - 4, 'a') + "\r\n";
  std::vector<Record> out;
  std::vector<Reply> replies;
  p.feed(bytes(longest), out, replies);
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(replies[0].text, longest);
  p.feed(bytes(too_long), out, replies);
  EXPECT_EQ(replies.size(), 1u);
  EXPECT_EQ(p.corrupt(), 1u);
}

TEST(FastrakProtocol, ParserSurvivesRandomBytes) {
  std::mt19937 rng(7);
  Parser p;
  p.set_format(1, {true, false, {2, 11, 0}});
  p.set_format(3, {false, false, {2, 4, 1}});
  std::vector<Record> out;
  std::vector<Reply> replies;
  uint64_t last_resyncs = 0;
  for (int i = 0; i < 2000; ++i) {
    std::vector<uint8_t> chunk(rng() % 64);
    for (auto& b : chunk) b = static_cast<uint8_t>(rng());
    p.feed(chunk, out, replies);
    EXPECT_GE(p.resyncs(), last_resyncs);
    last_resyncs = p.resyncs();
    EXPECT_LE(p.buffered(), kMaxReplyBytes);
  }
  for (const Record& r : out) EXPECT_TRUE(r.station == 1 || r.station == 3);
}

TEST(FastrakProtocol, CommandStrings) {
  const std::vector<int> items{2, 11, 0};
  EXPECT_EQ(output_list(1, items), "O1,2,11,0\r");
  EXPECT_EQ(output_list_query(2), "O2\r");
  EXPECT_EQ(station_state(1, true), "l1,1\r");
  EXPECT_EQ(station_state(3, false), "l3,0\r");
  EXPECT_EQ(station_query(1), "l1\r");
  EXPECT_EQ(filter('x', {0.2, 0.2, 0.8, 0.8}), "x0.2,0.2,0.8,0.8\r");
  EXPECT_EQ(hemisphere(1, 0, 0, -1), "H1,0,0,-1\r");
  EXPECT_EQ(decode_station_states("21l1010\r\n"), (std::array<bool, 4>{true, false, true, false}));
  EXPECT_FALSE(decode_station_states("21l1020\r\n"));
  const CommandError e{"O1,2,abc", -2, 5, 2, 0};
  EXPECT_EQ(encode_command_error(e), "2 E*ERROR*O1,2,abc*ERROR* EC-2 *PS5 *FL2 *ST0\r\n");
  EXPECT_EQ(decode_command_error(encode_command_error(e)), e);
}

// The O<st> readback as trackers write it: 3-character fields (tactus's emulator by default),
// 2-character fields (the IS-900 guide: "21O 2 4 1" for 2,4,1), or tokens (what VESS reads).
TEST(FastrakProtocol, OutputListReadbackInEveryForm) {
  using Readings = std::vector<std::vector<int>>;
  const std::vector<int> items{2, 4, 11, 1};
  EXPECT_EQ(encode_output_list(1, items), "21O  2  4 11  1\r\n");
  EXPECT_EQ(encode_output_list(1, items, OutputListForm::kTwoChar), "21O 2 411 1\r\n");
  EXPECT_EQ(encode_output_list(1, items, OutputListForm::kBlanks), "21O 2 4 11 1\r\n");
  for (auto form : {OutputListForm::kThreeChar, OutputListForm::kTwoChar, OutputListForm::kBlanks})
    EXPECT_EQ(decode_output_list(encode_output_list(3, items, form)), Readings{items});
  EXPECT_EQ(decode_output_list("21O 2 4 1\r\n"), (Readings{{2, 4, 1}}));  // the guide's example
  EXPECT_EQ(decode_output_list("21O2,11,0\r\n"), (Readings{{2, 11, 0}}));
  EXPECT_EQ(decode_output_list("21O5254 1\r\n"), (Readings{{52, 54, 1}}));
  // Two readings of one text: 2-character fields 0 and 11, or the token 011.
  EXPECT_EQ(decode_output_list("21O 011\r\n"), (Readings{{11}, {0, 11}}));
  EXPECT_EQ(decode_output_list("21O\r\n"), Readings{{}});
  // No reading with known items only (8 is not an item), or not an O reply at all.
  EXPECT_EQ(decode_output_list("21O  8\r\n"), Readings{});
  EXPECT_EQ(decode_output_list("21O 2 x\r\n"), Readings{});
  EXPECT_EQ(decode_output_list("21l1000\r\n"), Readings{});
  EXPECT_EQ(decode_output_list("21O 2 4"), Readings{});
}

}  // namespace
}  // namespace tactus::devices::fastrak
