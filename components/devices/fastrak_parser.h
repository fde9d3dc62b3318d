// The FASTRAK host-side stream parser: splits the device's byte stream into data records and
// replies, resynchronising on the record header. Part of the FASTRAK protocol
// (fastrak_protocol.h).
//
// Detection limits (the protocol has no checksum). The parser rejects a record whose header,
// fixed bytes (space, CR LF, stylus shape), ASCII field shapes, 16-bit sync bits or float
// finiteness are wrong. It cannot detect: a changed digit inside an ASCII field, a flipped bit
// in a float's mantissa/exponent that keeps it finite, a changed 16-bit data bit, a wrong
// error letter, or a dropped/inserted byte in a list that has no fixed bytes after the damage
// (e.g. binary 2,4 with no trailing space: the damaged record is delivered, the next header is
// then misaligned and rejected). While hunting, a byte pattern inside valid data that happens to
// form a valid record is accepted; lists that end in a space or CR LF make that unlikely.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "components/devices/fastrak_record.h"
#include "components/devices/fastrak_replies.h"

namespace tactus::devices::fastrak {

// At each record boundary it expects a data record ('0', a station with a Format, a valid
// error byte, then exactly record_size bytes that pass the checks above) or a reply ('2',
// station or blank, a letter, printable bytes, CR LF within kMaxReplyBytes). Anything else is a
// violation: the parser counts one corrupt record when it loses sync, skips one byte (one
// resync per skipped byte) and tries again at the next byte until something valid is found. A
// rejected record is never delivered. Decisions depend only on the bytes, never on how they were
// split across feed() calls. feed() never throws.
class Parser {
 public:
  Parser();
  // Sets station 1..4's format; stations never set make their records invalid. Throws
  // std::invalid_argument for a bad station, an unknown item or more than kMaxItems items.
  void set_format(int station, const Format& f);
  void clear_format(int station);
  const std::optional<Format>& format(int station) const;
  // Appends every complete data record to `records` and every reply to `replies`.
  void feed(std::span<const uint8_t> bytes, std::vector<Record>& records,
            std::vector<Reply>& replies);
  // The same, discarding replies (they are still counted).
  void feed(std::span<const uint8_t> bytes, std::vector<Record>& records);
  // Drops buffered bytes (after a flush of the port); counters are kept.
  void reset();

  uint64_t records() const { return records_; }
  uint64_t replies() const { return replies_; }
  uint64_t corrupt() const { return corrupt_; }  // times sync was lost (records rejected)
  uint64_t resyncs() const { return resyncs_; }  // bytes skipped
  size_t buffered() const { return buf_.size() - head_; }

 private:
  enum class Scan { kNeedMore, kBad, kRecord, kReply };
  Scan scan(size_t& length, Record& record) const;

  std::array<std::optional<Format>, kMaxStations> formats_;
  std::vector<uint8_t> buf_;
  size_t head_ = 0;
  bool hunting_ = false;
  uint64_t records_ = 0, replies_ = 0, corrupt_ = 0, resyncs_ = 0;
};

}  // namespace tactus::devices::fastrak
