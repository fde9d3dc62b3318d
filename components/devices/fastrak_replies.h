// FASTRAK non-data records (type '2'): replies to queries and command errors, encoded and
// decoded. Part of the FASTRAK protocol (fastrak_protocol.h). Facts: docs/devices.md, "FASTRAK
// commands and replies".
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace tactus::devices::fastrak {

// A reply is printable ASCII from '2' to CR LF: '2', station '1'..'4' (or ' ' for a command error),
// the command letter.
struct Reply {
  char station = ' ';
  char command = 0;  // 'S' status, 'E' command error, 'O', 'l', 'T', 'X', ...
  std::string text;  // the whole record, '2' to LF inclusive
  friend bool operator==(const Reply&, const Reply&) = default;
};
inline constexpr size_t kMaxReplyBytes = 160;

// System status record (`S`), 55 bytes: "2", station, "S", 3 hex flags (0x3F0 | bit0 binary,
// bit1 cm, bit2 compensation, bit3 continuous), 3 chars BIT error (spaces = none), blank, 2-char
// ID tag, 1 hex char station map, 2 blanks, 6-char firmware, 32-char system ID, CR LF. Text
// fields are space-padded / truncated to width. ASSUMPTION: the station map's bit i is set when
// station i+1 is active; the sources name the field but not its coding.
struct Status {
  int station = 1;
  bool binary = false, centimetres = false, compensation = false, continuous = false;
  std::string bit_error = "   ";
  std::string id_tag = "F3";
  int station_map = 1;
  std::string firmware;
  std::string system_id;
  friend bool operator==(const Status&, const Status&) = default;
};
inline constexpr size_t kStatusBytes = 55;
std::string encode_status(const Status& s);
// nullopt unless `text` is a well-formed 55-byte status record. Text fields are kept padded.
std::optional<Status> decode_status(std::string_view text);

// Command error record: "2 E*ERROR*<command>*ERROR* EC<code> *PS<pos> *FL<field> *ST<st-1>"
// CR LF. ASSUMPTION: the blanks between the fields are as shown; the sources list the fields,
// not their spacing. Codes: -1 field missing, -2 non-numeric, -3 out of range, -5 buffer
// overflow, -99 unknown command. Non-printable command bytes are sent as '?'.
struct CommandError {
  std::string command;
  int code = -99;
  int position = 0;  // character position in the command (1-based, 0 = unknown)
  int field = 0;     // field number (0 = the command letter)
  int station = 0;   // station - 1
  friend bool operator==(const CommandError&, const CommandError&) = default;
};
std::string encode_command_error(const CommandError& e);
std::optional<CommandError> decode_command_error(std::string_view text);

// `l<st><CR>` reply: "2", st, "l", four '0'/'1' (stations 1..4), CR LF = 9 bytes.
std::string encode_station_states(int station, const std::array<bool, 4>& on);
std::optional<std::array<bool, 4>> decode_station_states(std::string_view text);
// `O<st><CR>` reply: "2", st, "O", the items, CR LF. The sources differ on the item fields: the
// IS-900 guide's FASTRAK-compatible readback writes each item in 2 characters ("21O 2 4 1" for
// 2,4,1), VESS reads blank-separated tokens, and tactus's emulator writes 3 characters unless
// told otherwise (OutputListForm; docs/devices.md, "FASTRAK commands and replies").
enum class OutputListForm { kThreeChar, kTwoChar, kBlanks };  // kBlanks: a blank before each item
std::string encode_output_list(int station, std::span<const int> items,
                               OutputListForm form = OutputListForm::kThreeChar);
// Every reading of the readback whose items are all known items: blank- or comma-separated
// tokens, fixed 2-character fields, fixed 3-character fields (each distinct reading once, in that
// order). Empty when `text` is not an `O` reply or no reading works.
std::vector<std::vector<int>> decode_output_list(std::string_view text);

}  // namespace tactus::devices::fastrak
