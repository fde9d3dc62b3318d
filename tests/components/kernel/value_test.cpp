// Canonical encoding: little endian, IEEE bit patterns, no padding; and the schema reader.
#include "components/kernel/value.h"

#include <cmath>

#include <gtest/gtest.h>

namespace tactus {
namespace {

struct Padded {  // 1 + 8 bytes of fields, 16 bytes in memory
  static constexpr std::string_view type_name = "test.Padded";
  uint8_t flag = 0;
  double x = 0;
  template <class V>
  void visit(V& v) {
    v("flag", flag);
    v("x", x);
  }
};

struct Nested {
  static constexpr std::string_view type_name = "test.Nested";
  std::array<double, 2> p{};
  std::vector<Padded> items;
  int32_t code = 0;
  template <class V>
  void visit(V& v) {
    v("p", p);
    v("items", items);
    v("code", code);
  }
};

std::vector<uint8_t> bytes_of(const auto& v) {
  Bytes b;
  ByteWriter w(b);
  encode(w, v);
  return b.to_vector();
}

TEST(Encoding, DoubleIsItsLittleEndianIeeeBitPattern) {
  // 1.0 = 0x3FF0000000000000; -2.5 = 0xC004000000000000.
  EXPECT_EQ(bytes_of(1.0), (std::vector<uint8_t>{0, 0, 0, 0, 0, 0, 0xF0, 0x3F}));
  EXPECT_EQ(bytes_of(-2.5), (std::vector<uint8_t>{0, 0, 0, 0, 0, 0, 0x04, 0xC0}));
  // -0.0 and +0.0 compare equal but encode differently: the digest sees the difference.
  EXPECT_NE(bytes_of(-0.0), bytes_of(0.0));
}

TEST(Encoding, IntegersAreLittleEndianTwosComplement) {
  EXPECT_EQ(bytes_of(int32_t{-2}), (std::vector<uint8_t>{0xFE, 0xFF, 0xFF, 0xFF}));
  EXPECT_EQ(bytes_of(uint16_t{0x1234}), (std::vector<uint8_t>{0x34, 0x12}));
  EXPECT_EQ(bytes_of(true), (std::vector<uint8_t>{1}));
}

TEST(Encoding, StructsHaveNoPadding) {
  static_assert(sizeof(Padded) == 16);
  const Padded p{7, 1.0};
  EXPECT_EQ(bytes_of(p), (std::vector<uint8_t>{7, 0, 0, 0, 0, 0, 0, 0xF0, 0x3F}));
}

TEST(Encoding, ListsCarryAU32LengthAndRoundTrip) {
  Nested n;
  n.p = {1.5, -3.0};
  n.items = {{1, 2.0}, {0, -4.0}};
  n.code = -9;
  const auto b = bytes_of(n);
  EXPECT_EQ(b.size(), 16u + 4u + 2u * 9u + 4u);
  EXPECT_EQ(b[16], 2);  // the list length
  Nested back;
  ByteReader r(b);
  decode(r, back);
  EXPECT_TRUE(r.at_end());
  EXPECT_EQ(back.p, n.p);
  ASSERT_EQ(back.items.size(), 2u);
  EXPECT_EQ(back.items[1].x, -4.0);
  EXPECT_EQ(back.code, -9);
}

TEST(Encoding, TruncatedOrImpossibleInputIsADecodeError) {
  auto b = bytes_of(Nested{{}, {{1, 2.0}}, 3});
  b.pop_back();
  Nested n;
  ByteReader r(b);
  EXPECT_THROW(decode(r, n), DecodeError);
  std::vector<uint8_t> bad_bool{2};
  ByteReader rb(bad_bool);
  bool flag;
  EXPECT_THROW(decode(rb, flag), DecodeError);
  std::vector<uint8_t> huge_list{0xFF, 0xFF, 0xFF, 0x7F};  // claims 2^31 items, holds none
  ByteReader rl(huge_list);
  std::vector<double> v;
  EXPECT_THROW(decode(rl, v), DecodeError);
}

TEST(Schema, DescribesTheLayout) {
  EXPECT_EQ(schema_of<double>(), "f64");
  EXPECT_EQ((schema_of<std::array<float, 3>>()), "f32[3]");
  EXPECT_EQ(schema_of<Nested>(), "{p: f64[2], items: [{flag: u8, x: f64}], code: i32}");
  EXPECT_EQ((type_of<Nested>().name), "test.Nested");
  EXPECT_EQ(type_of<int64_t>().name, "i64");
}

TEST(Schema, ReadsBytesWithoutTheCxxType) {
  Nested n;
  n.p = {0.25, 8.0};
  n.items = {{1, 2.0}, {0, -4.0}};
  n.code = 42;
  std::vector<Field> typed;
  std::string path;
  flatten(n, path, typed);
  const auto b = bytes_of(n);
  ByteReader r(b);
  const auto by_schema = flatten_by_schema(type_of<Nested>().schema, r);
  ASSERT_EQ(by_schema.size(), typed.size());
  for (size_t i = 0; i < typed.size(); ++i) {
    EXPECT_EQ(by_schema[i].name, typed[i].name);
    EXPECT_EQ(by_schema[i].value, typed[i].value);
  }
  EXPECT_EQ(typed[2].name, "items[0].flag");
  EXPECT_EQ(typed.back().name, "code");
  EXPECT_EQ(format_fields({{"", 0.1}}), "0.1");
  EXPECT_EQ(format_fields({{"x", 1}, {"y", -2.5}}), "{x: 1, y: -2.5}");
}

TEST(Assign, TakesNumbersInFieldOrderAndRefusesLists) {
  Padded p;
  std::vector<double> v{1, 2.5};
  EXPECT_TRUE(type_of<Padded>().assign(&p, v));
  EXPECT_EQ(p.flag, 1);
  EXPECT_EQ(p.x, 2.5);
  std::vector<double> short_v{1};
  EXPECT_FALSE(type_of<Padded>().assign(&p, short_v));
  std::vector<double> long_v{1, 2, 3};
  EXPECT_FALSE(type_of<Padded>().assign(&p, long_v));
  Nested n;
  EXPECT_FALSE(type_of<Nested>().assign(&n, v));  // holds a variable-length list
}

TEST(FormatNumber, IsShortestRoundTrip) {
  for (double x : {0.1, 1.0 / 3.0, -2.5e-300, 6.02214076e23}) {
    EXPECT_EQ(std::stod(format_number(x)), x);
  }
  EXPECT_EQ(format_number(0.1), "0.1");
}

}  // namespace
}  // namespace tactus
