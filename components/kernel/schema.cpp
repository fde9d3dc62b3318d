#include "components/kernel/schema.h"

#include <cctype>
#include <charconv>

namespace tactus {
namespace {

class SchemaParser {
 public:
  explicit SchemaParser(std::string_view s) : s_(s) {}
  std::unique_ptr<SchemaNode> parse() {
    auto n = node();
    if (i_ != s_.size()) fail("trailing characters");
    return n;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw DecodeError("bad schema '" + std::string(s_) + "' at " + std::to_string(i_) + ": " +
                      what);
  }
  void skip_space() {
    while (i_ < s_.size() && s_[i_] == ' ') ++i_;
  }
  bool eat(char c) {
    skip_space();
    if (i_ < s_.size() && s_[i_] == c) return ++i_, true;
    return false;
  }
  std::string word() {
    skip_space();
    const size_t b = i_;
    while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_'))
      ++i_;
    if (b == i_) fail("expected a name");
    return std::string(s_.substr(b, i_ - b));
  }
  std::unique_ptr<SchemaNode> node() {
    auto n = std::make_unique<SchemaNode>();
    if (eat('{')) {
      n->kind = SchemaNode::kStruct;
      if (!eat('}')) {
        do {
          std::string name = word();
          if (!eat(':')) fail("expected ':'");
          n->fields.emplace_back(std::move(name), node());
        } while (eat(','));
        if (!eat('}')) fail("expected '}'");
      }
    } else if (eat('[')) {
      n->kind = SchemaNode::kList;
      n->element = node();
      if (!eat(']')) fail("expected ']'");
    } else {
      n->scalar = word();
      n->kind = n->scalar == "str" ? SchemaNode::kText : SchemaNode::kScalar;
    }
    while (i_ < s_.size() && s_[i_] == '[') {  // array suffixes, innermost first
      ++i_;
      size_t count = 0;
      const auto [p, ec] = std::from_chars(s_.data() + i_, s_.data() + s_.size(), count);
      if (ec != std::errc()) fail("expected an array length");
      i_ = static_cast<size_t>(p - s_.data());
      if (!eat(']')) fail("expected ']'");
      auto a = std::make_unique<SchemaNode>();
      a->kind = SchemaNode::kArray;
      a->count = count;
      a->element = std::move(n);
      n = std::move(a);
    }
    return n;
  }
  std::string_view s_;
  size_t i_ = 0;
};

}  // namespace

std::unique_ptr<SchemaNode> parse_schema(std::string_view schema) {
  return SchemaParser(schema).parse();
}

size_t scalar_size(const std::string& t) {
  if (t == "bool" || t == "u8" || t == "i8") return 1;
  if (t == "u16" || t == "i16") return 2;
  if (t == "f32" || t == "u32" || t == "i32") return 4;
  if (t == "f64" || t == "u64" || t == "i64") return 8;
  throw DecodeError("unknown scalar type '" + t + "' in schema");
}

double read_scalar(const std::string& t, ByteReader& r) {
  if (t == "f64") return r.f64();
  if (t == "f32") return std::bit_cast<float>(r.le<uint32_t>());
  if (t == "bool") return r.u8();
  if (t == "u8") return r.u8();
  if (t == "u16") return r.le<uint16_t>();
  if (t == "u32") return r.u32();
  if (t == "u64") return static_cast<double>(r.u64());
  if (t == "i8") return static_cast<int8_t>(r.u8());
  if (t == "i16") return static_cast<int16_t>(r.le<uint16_t>());
  if (t == "i32") return static_cast<int32_t>(r.u32());
  if (t == "i64") return static_cast<double>(r.i64());
  throw DecodeError("unknown scalar type '" + t + "' in schema");
}

void write_scalar(const std::string& t, double v, ByteWriter& w) {
  if (t == "f64") return w.f64(v);
  if (t == "f32") return w.le(std::bit_cast<uint32_t>(static_cast<float>(v)));
  if (t == "bool") return w.u8(v != 0 ? 1 : 0);
  if (t == "u8") return w.u8(static_cast<uint8_t>(v));
  if (t == "u16") return w.le(static_cast<uint16_t>(v));
  if (t == "u32") return w.u32(static_cast<uint32_t>(v));
  if (t == "u64") return w.u64(static_cast<uint64_t>(v));
  if (t == "i8") return w.u8(static_cast<uint8_t>(static_cast<int8_t>(v)));
  if (t == "i16") return w.le(static_cast<uint16_t>(static_cast<int16_t>(v)));
  if (t == "i32") return w.u32(static_cast<uint32_t>(static_cast<int32_t>(v)));
  if (t == "i64") return w.i64(static_cast<int64_t>(v));
  throw DecodeError("unknown scalar type '" + t + "' in schema");
}

}  // namespace tactus
