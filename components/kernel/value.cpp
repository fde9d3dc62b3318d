#include "components/kernel/value.h"

#include <charconv>
#include <memory>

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

namespace {

void walk(const SchemaNode& n, ByteReader& r, std::string& path, std::vector<Field>& out) {
  const size_t len = path.size();
  switch (n.kind) {
    case SchemaNode::kScalar:
      out.push_back({path, read_scalar(n.scalar, r)});
      break;
    case SchemaNode::kText:
      r.str();
      break;
    case SchemaNode::kArray:
    case SchemaNode::kList: {
      const size_t count = n.kind == SchemaNode::kArray ? n.count : r.u32();
      if (n.kind == SchemaNode::kList && count > r.remaining())
        throw DecodeError("list length " + std::to_string(count) + " too large");
      for (size_t i = 0; i < count; ++i) {
        path += '[' + std::to_string(i) + ']';
        walk(*n.element, r, path, out);
        path.resize(len);
      }
      break;
    }
    case SchemaNode::kStruct:
      for (const auto& [name, child] : n.fields) {
        if (!path.empty()) path += '.';
        path += name;
        walk(*child, r, path, out);
        path.resize(len);
      }
      break;
  }
}

}  // namespace

std::unique_ptr<SchemaNode> parse_schema(std::string_view schema) {
  return SchemaParser(schema).parse();
}

std::vector<Field> flatten_by_schema(std::string_view schema, ByteReader& r) {
  const auto root = parse_schema(schema);
  std::vector<Field> out;
  std::string path;
  walk(*root, r, path, out);
  return out;
}

std::string format_number(double v) {
  char buf[64];
  const auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, p) : std::string("?");
}

std::string format_fields(const std::vector<Field>& fields) {
  if (fields.size() == 1 && fields[0].name.empty()) return format_number(fields[0].value);
  std::string s = "{";
  for (size_t i = 0; i < fields.size(); ++i) {
    if (i) s += ", ";
    s += fields[i].name + ": " + format_number(fields[i].value);
  }
  return s + "}";
}

}  // namespace tactus
