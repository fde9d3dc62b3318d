#include "components/kernel/value.h"

#include <charconv>

#include "components/kernel/schema.h"

namespace tactus {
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
