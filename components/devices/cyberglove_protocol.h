// CyberGlove / CyberTouch serial protocol (CGIU, 8N1 raw): record and reply codec, command
// encoders for the host, and the host-side stream parser. Shared by the real adapter (hw/) and
// the byte-level emulator (models/devices/cyberglove_emulator.h). Depends on the C++ standard
// library only (and the header-only devices/types.h).
//
// Wire facts (docs/devices.md, "CyberGlove commands and replies" and "CyberGlove records"):
//   * Binary commands are an upper-case letter and raw parameter bytes; the ASCII form is the
//     lower-case letter, decimal parameters separated by spaces, then CR. Every reply ends
//     with NUL (0x00). Set commands are acknowledged by echoing the letter ('C' echoes both
//     letters, "CA"), then NUL. A query '?' X is answered '?' X <data> NUL. Errors are 'e' x
//     pairs then NUL; x is one of kErrorCodes.
//   * A sample record is: header ('G' polled, 'S' streamed, 'Y' external sync), the values
//     (1..255 each, ascending mask-bit order), [5-byte time stamp if D=1], [status byte if
//     U=1], zero or more 'e' x pairs, NUL. 18 values, no options: 20 bytes; +status: 21;
//     +time stamp and status: 26; 22 values: 4 more.
//   * Time stamp: a flag byte, then a 32-bit counter LSB first. A counter byte that is 0x00
//     is sent as 0x01 with its flag bit set (bit0 for the LSB .. bit3 for the MSB); the
//     receiver XORs each byte with its flag bit. ASSUMPTION: the flag byte's constant
//     non-zero bit is bit7 (kStampFlagConstant = 0x80), like the status byte's 0x80; the
//     sources do not say which bit it is. The decoder accepts any non-zero flag byte and
//     ignores bits 4..7, so it also reads hardware that uses another constant bit.
//   * Status byte: bit0 glove plugged in, bit1 wrist switch on, bit2 light on, bit7 always set.
//   * ASCII records (replies to 'g' / 's'): lower-case header, then " %u" per value, then the
//     time stamp counter in decimal (no stuffing) if D=1, then the status byte in decimal if
//     U=1, then NUL. ASSUMPTION: the optional fields mirror the binary order; the sources
//     show ASCII records with the values only.
//
// Parser (host side). Input is cut into segments, each ending at a NUL, except a query reply
// that the host announced with expect_query(): that one is read by length ('?', letter, the
// letter's data length, which may contain 0x00 bytes, e.g. ?A amplitudes, ?P flags, ?C
// offsets), and the byte after the data must be NUL. A segment is classified by its first
// byte:
//   'G' 'S' 'Y'   binary record: exactly the format's fixed part (header, values, [stamp],
//                 [status]), then the rest is read left to right: 'e' followed by an error
//                 code is an error pair (its code appended to Record::errors); any other byte
//                 is an unexplained byte (CyberGlove II sends two after the status byte),
//                 tolerated up to max_extra (default 2) per record. A header followed only by
//                 error pairs (e.g. 'G' 'e' 'g') is a kError frame; a full record followed by
//                 'e' 'g' (VTi's and asr's "glove unplugged") is a kRecord whose errors hold 'g':
//                 the host must not take it for a sample. A record is rejected when
//                 it is shorter than the fixed part, has too many unexplained bytes or a time
//                 stamp that does not decode.
//   'g' 's' 'y'   followed by ' ': ASCII record; exactly the expected number of decimal
//                 fields, values 1..255.
//   '?'           query reply. Announced (expect_query): by length, kQuery (or kText for 'i').
//                 Not announced: read to the NUL and delivered only when the letter's data
//                 length is variable or unknown ('V', 'i', 'C', ...) or the data has exactly
//                 query_length(letter) bytes - so a stray '?' met while resynchronising can
//                 never swallow a record's terminator.
//   'e'           error reply: one or more 'e' x pairs -> kError, letters = the codes.
//   letter        ack: one of kAckLetters (upper-case binary or lower-case ASCII echo), or
//                 'C' plus 'A'/'O'/'G' -> kAck with the echoed letter(s). An ASCII set command
//                 may also be echoed whole: its lower-case letter, the blanks and digits of its
//                 parameters, then CR, CR LF or nothing (e.g. "t 1152 1" CR NUL) -> kAck with
//                 the letter. ('g' 's' 'y' followed by ' ' are tried as an ASCII record first.)
//   0x12 CR LF    reboot reply -> kRebooted; the two-character form '^' 'R' CR LF too.
// Everything else is rejected. A rejected segment is first searched, over its last kMaxResync
// bytes, for the record it ends with (a header byte from which the rest is a valid record; the
// one nearest the NUL): a damaged terminator merges a record into the next one, and the second
// is then still delivered (corrupt +1, resyncs + the bytes before it). Otherwise a rejected
// segment is never delivered: corrupt() counts it and resyncs() counts its bytes; parsing
// restarts after its NUL (a by-length reply whose
// terminator is not NUL is rejected and the parser skips to the next NUL, those bytes also
// counted in resyncs()). A NUL at the start of a segment (an empty segment) is skipped and
// counted in resyncs() only. Segments longer than kMaxSegment are rejected and skipped.
// Consequences: a 0 inserted into a record splits it into two rejected segments (corrupt +2);
// a lost terminator merges two records into one segment (the first lost, corrupt +1);
// a clobbered header rejects that record (+1). What cannot be detected: the protocol has no
// checksum, so a value, status or stamp byte changed into another non-zero value (and
// error-code-like bytes inside the tolerated extra bytes) passes as a valid record.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "components/devices/types.h"

namespace tactus::devices::cyberglove {

inline constexpr uint8_t kAbort = 0x03, kReinit = 0x09, kReboot = 0x12;
inline constexpr uint8_t kCR = 0x0D, kLF = 0x0A;
// The hardware sensor masks (24 bits: bit = 4 * group + slot, see mask_joints).
inline constexpr uint32_t kMask18 = 0x7BBB3F, kMask22 = 0x7FFF7F;
inline constexpr uint8_t kStampFlagConstant = 0x80;       // the flag byte's always-set bit
inline constexpr uint8_t kStatusConstant = 0x80;          // the status byte's always-set bit
inline constexpr std::string_view kErrorCodes = "?nygs";  // unknown, number, sync, glove, rate
// Letters a set command is acknowledged with ('C' is acknowledged with two letters).
inline constexpr std::string_view kAckLetters = "ABDFJLMNPQTUWYabdfjlmnqtuwy";
inline constexpr size_t kMaxSegment = 1024;
inline constexpr size_t kMaxResync = 128;  // longer than any record, ASCII included

// What the host has configured: what one sample record contains.
struct RecordFormat {
  int values = 18;         // values per record (min of N and the sensors enabled by M)
  bool status = false;     // U=1
  bool timestamp = false;  // D=1
};
// Bytes of one binary record without error pairs, NUL included (18 values: 20).
int record_size(const RecordFormat& f);

// One sample record.
struct Record {
  uint8_t header = 'G';               // 'G' polled, 'S' streamed, 'Y' external sync ('g' 's' ASCII)
  std::vector<uint8_t> values;        // 1..255 each
  std::optional<uint8_t> status;      // status byte when U=1
  std::optional<uint32_t> timestamp;  // de-stuffed 32-bit counter when D=1
  std::string errors;                 // codes of the 'e' x pairs inside the record
};
// Appends the binary record (header, values, stamp, status, error pairs, NUL). The caller
// guarantees values and status are 1..255 and errors holds codes from kErrorCodes.
void encode_record(const Record& r, std::vector<uint8_t>& out);
// Appends the ASCII form (header as given, normally 'g' or 's'); errors are not written.
void encode_ascii_record(const Record& r, std::vector<uint8_t>& out);

// Time stamp stuffing: flag byte (kStampFlagConstant | bit i when counter byte i is 0), then
// the counter LSB first with 0x00 bytes sent as 0x01. No byte of the result is 0.
std::array<uint8_t, 5> encode_timestamp(uint32_t counter);
// nullopt when any of the five bytes is 0 (never sent by a CGIU).
std::optional<uint32_t> decode_timestamp(std::span<const uint8_t, 5> bytes);

GloveStatus decode_status(uint8_t status);
uint8_t encode_status(const GloveStatus& s);  // sets kStatusConstant

// Parameter flags (?P / P): 3 bytes, byte 0 first.
struct ParamFlags {
  bool glove_in = false, switch_on = false, light_on = false;  // byte 0 bits 0..2
  bool ext_sync_binary = false, ext_sync_ascii = false, status_byte = false,
       switch_controls_light = false, filter = false, timestamp = false, right_handed = false,
       glove_valid = false;                    // byte 1 bits 0..7
  bool quantized = false, cybertouch = false;  // byte 2 bits 0..1
  friend bool operator==(const ParamFlags&, const ParamFlags&) = default;
};
std::array<uint8_t, 3> encode_flags(const ParamFlags& f);
ParamFlags decode_flags(std::span<const uint8_t, 3> bytes);  // other bits ignored

// The 24-bit mask in 3 bytes LSB first, and back.
std::array<uint8_t, 3> encode_mask(uint32_t mask);
uint32_t decode_mask(std::span<const uint8_t, 3> bytes);
// Joint (kGloveJointNames index) of mask bit 0..23; -1 for bit 7 (not implemented) and 23.
int joint_of_bit(int bit);
// Joints of the first n enabled mask bits in record order (bits 7 and 23 skipped).
std::vector<int> mask_joints(uint32_t mask, int n);

// Command encoders for the host (complete commands, ready to write).
std::vector<uint8_t> query(char letter);               // '?' letter
std::vector<uint8_t> set(char letter, uint8_t value);  // letter value, e.g. set('U', 1)
std::vector<uint8_t> set_mask(uint32_t mask);          // 'M' + 3 bytes LSB first
std::vector<uint8_t> set_flags(const ParamFlags& f);   // 'P' + 3 bytes
// ASCII "t w1 w2\r": period w1 * w2 / 115200 s (the recommended, byte-order-free form).
std::vector<uint8_t> set_period(uint16_t w1, uint16_t w2);
// Binary 'T' w1 w2, each 16-bit MSB first (the order the emulator accepts).
std::vector<uint8_t> set_period_binary(uint16_t w1, uint16_t w2);
// ASCII form: lower-case letter, " %ld" per parameter, CR; e.g. ascii('u', {1}) = "u 1\r".
std::vector<uint8_t> ascii(char letter, std::initializer_list<long> params);
// CyberTouch: 'A' 0xFF a0..a5, and 'A' n (index amplitude) x n.
std::vector<uint8_t> actuators_all(const std::array<uint8_t, 6>& amplitudes);
std::vector<uint8_t> actuators_some(std::span<const std::pair<uint8_t, uint8_t>> index_amp);
// Hardware offset / gain: 'C' 'O' sensor offset; 'C' 'G' sensor gain; 'C' 'A' offsets gains
// (one of each per sensor of the glove, 18 or 22).
std::vector<uint8_t> hw_offset(uint8_t sensor, uint8_t offset);
std::vector<uint8_t> hw_gain(uint8_t sensor, uint8_t gain);
std::vector<uint8_t> hw_calibration(std::span<const uint8_t> offsets,
                                    std::span<const uint8_t> gains);

// Data bytes of a query reply by letter (?A 6, ?P ?K ?M 3, ?T 4, one-byte settings 1); -1
// for letters read to the NUL ('V' up to 4 bytes, 'i' text) or unknown ('C': 2 x sensors, so
// the host announces it with expect_query('C', 2 * sensors)).
int query_length(char letter);

// One parsed unit of the stream.
struct Frame {
  enum Kind { kRecord, kAck, kQuery, kError, kRebooted, kText } kind = kRecord;
  Record record;              // kRecord
  std::string letters;        // kAck: echoed letter(s); kQuery: the letter; kError: codes
  std::vector<uint8_t> data;  // kQuery: reply data (no '?', letter, NUL); kText: ?i text
};

// The host-side stream parser (rules in the file comment). Never throws on any input.
// RecordFormat::values is clamped to 1..24; max_extra: unexplained bytes tolerated per record.
class Parser {
 public:
  explicit Parser(RecordFormat f = {}, int max_extra = 2);
  void set_format(RecordFormat f);
  const RecordFormat& format() const { return format_; }
  // Announces that a reply to '?' letter is coming, with data_bytes data bytes (first form:
  // query_length(letter); -1 = read to the NUL). Announcements queue in order; a reply
  // consumes its own and any older ones still waiting. At most 16 are kept (oldest dropped).
  void expect_query(char letter) { expect_query(letter, query_length(letter)); }
  void expect_query(char letter, int data_bytes);
  // Feeds bytes; appends every complete frame to out.
  void feed(std::span<const uint8_t> bytes, std::vector<Frame>& out);
  uint64_t corrupt() const { return corrupt_; }  // segments rejected
  uint64_t resyncs() const { return resyncs_; }  // bytes discarded outside delivered frames

 private:
  void on_byte(uint8_t b, std::vector<Frame>& out);
  void finish(std::vector<Frame>& out);  // delivers or rejects buf_ (which ends with its NUL)
  void reject();
  bool classify(std::span<const uint8_t> p, Frame& f) const;  // p: the segment without NUL
  bool binary_record(std::span<const uint8_t> p, Frame& f) const;
  bool ascii_record(std::span<const uint8_t> p, Frame& f) const;

  RecordFormat format_;
  int max_extra_;
  std::deque<std::pair<char, int>> expected_;
  std::vector<uint8_t> buf_;
  int reply_length_ = -1;   // data bytes of the announced reply being read; -1: to the NUL
  bool announced_ = false;  // the '?' reply being read was announced
  bool skipping_ = false;   // discarding up to the next NUL
  uint64_t corrupt_ = 0, resyncs_ = 0;
};

}  // namespace tactus::devices::cyberglove
