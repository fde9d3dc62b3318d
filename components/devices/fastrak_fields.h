// FASTRAK record fields, value by value: what each output-list item carries and how its numbers
// are written in ASCII, extended ASCII, binary float and 16-bit form (the layouts are in
// fastrak_record.h). Shared by the record encoder (fastrak_record.cpp) and the stream parser
// (fastrak_parser.cpp); not part of the protocol's public API.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace tactus::devices::fastrak::detail {

// What an item carries, independent of the encoding.
enum class Field { kSpace, kCrLf, kPosition, kRelPosition, kEuler, kCos, kQuaternion, kStylus };
// How its values are written.
enum class Enc { kFixed, kAscii, kAsciiExt, kFloat, kBits16 };

struct ItemDesc {
  Field field;
  int values;   // numbers in the item (0 for fixed bytes)
  int cos_row;  // 0..2 for direction cosines
  bool ext;     // extended-precision ASCII
  bool bits16;  // 16-bit item
};

// nullopt for an item number the protocol does not define.
std::optional<ItemDesc> describe(int item);
Enc encoding(const ItemDesc& d, bool binary);
// Bytes per value of encoding e (0 for fixed bytes).
size_t value_width(Enc e);
// Bytes of the whole item.
size_t item_size(const ItemDesc& d, bool binary);

// Appends one value of field f in encoding e. `first16` is true until the record's first
// 16-bit value is written (it carries the sync bit); `centimetres` scales 16-bit positions.
void put_value(Enc e, Field f, bool centimetres, double v, bool& first16,
               std::vector<uint8_t>& out);
// Reads one value at p (value_width(e) bytes); nullopt when its shape is wrong (see
// fastrak_parser.h: what the parser can and cannot detect).
std::optional<double> parse_value(Enc e, Field f, bool centimetres, const uint8_t* p,
                                  bool& first16);

bool is_letter(uint8_t c);
bool printable(uint8_t c);
// The record's error byte: ' ' (none) or a letter.
bool valid_error_byte(uint8_t c);

}  // namespace tactus::devices::fastrak::detail
