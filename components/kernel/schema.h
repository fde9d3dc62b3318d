// Schema strings (TypeInfo::schema, trace headers) parsed into a tree, for tools that read or
// write values without their C++ type: flatten_by_schema (value.h), the Python module.
//
//   schema := scalar | "str" | "{" name ":" schema ("," name ":" schema)* "}" | "{}"
//             | "[" schema "]" | schema "[" N "]"
//   scalar := bool | f32 | f64 | i8 | i16 | i32 | i64 | u8 | u16 | u32 | u64
//
// `[T]` is a list (u32 length, then the elements), `T[N]` a fixed array of N elements; array
// suffixes apply innermost first (`f64[3][4]` is 4 arrays of 3).
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "components/kernel/bytes.h"

namespace tactus {

struct SchemaNode {
  enum Kind { kScalar, kText, kArray, kList, kStruct } kind = kScalar;
  std::string scalar;                                                       // "f64", "u8", ...
  size_t count = 0;                                                         // kArray
  std::vector<std::pair<std::string, std::unique_ptr<SchemaNode>>> fields;  // kStruct
  std::unique_ptr<SchemaNode> element;                                      // kArray, kList
};

// The tree of `schema`; DecodeError naming the offset if it is malformed.
std::unique_ptr<SchemaNode> parse_schema(std::string_view schema);
// The bytes of one scalar of type `t` in the canonical encoding; DecodeError for an unknown type.
size_t scalar_size(const std::string& t);
// Reads one scalar of type `t` ("f64", ...) as a double; DecodeError for an unknown type.
double read_scalar(const std::string& t, ByteReader& r);
// Writes `v` as a scalar of type `t` (integers truncated toward zero, as static_cast does).
void write_scalar(const std::string& t, double v, ByteWriter& w);

}  // namespace tactus
