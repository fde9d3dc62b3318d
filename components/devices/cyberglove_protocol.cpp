#include "components/devices/cyberglove_protocol.h"

#include <algorithm>

namespace tactus::devices::cyberglove {
namespace {

bool is_record_header(uint8_t c) {
  return c == 'G' || c == 'S' || c == 'Y' || c == 'g' || c == 's' || c == 'y';
}

// An ASCII set command echoed: its lower-case letter, blanks and decimal digits, then CR or CR LF
// (or neither).
bool ascii_echo(std::span<const uint8_t> p) {
  if (p.empty() || p[0] < 'a' || p[0] > 'z' || kAckLetters.find(char(p[0])) == kAckLetters.npos)
    return false;
  size_t end = p.size();
  if (end > 1 && p[end - 1] == kLF && p[end - 2] == kCR) end -= 2;
  if (end > 1 && p[end - 1] == kCR) --end;
  return std::all_of(p.begin() + 1, p.begin() + std::ptrdiff_t(end),
                     [](uint8_t c) { return c == ' ' || (c >= '0' && c <= '9'); });
}

bool is_error_code(uint8_t c) {
  return c != 0 && kErrorCodes.find(char(c)) != kErrorCodes.npos;
}

// True when p is one or more 'e' x pairs; appends the codes.
bool error_pairs(std::span<const uint8_t> p, std::string& codes) {
  if (p.empty() || p.size() % 2 != 0) return false;
  for (size_t i = 0; i < p.size(); i += 2) {
    if (p[i] != 'e' || !is_error_code(p[i + 1])) return false;
    codes += char(p[i + 1]);
  }
  return true;
}

void append_decimal(uint32_t v, std::vector<uint8_t>& out) {
  out.push_back(' ');
  for (char c : std::to_string(v)) out.push_back(uint8_t(c));
}

RecordFormat clamped(RecordFormat f) {
  f.values = std::clamp(f.values, 1, 24);
  return f;
}

}  // namespace

int record_size(const RecordFormat& f) {
  return 1 + f.values + (f.timestamp ? 5 : 0) + (f.status ? 1 : 0) + 1;
}

void encode_record(const Record& r, std::vector<uint8_t>& out) {
  out.push_back(r.header);
  out.insert(out.end(), r.values.begin(), r.values.end());
  if (r.timestamp) {
    const auto ts = encode_timestamp(*r.timestamp);
    out.insert(out.end(), ts.begin(), ts.end());
  }
  if (r.status) out.push_back(*r.status);
  for (char c : r.errors) {
    out.push_back('e');
    out.push_back(uint8_t(c));
  }
  out.push_back(0);
}

void encode_ascii_record(const Record& r, std::vector<uint8_t>& out) {
  out.push_back(r.header);
  for (uint8_t v : r.values) append_decimal(v, out);
  if (r.timestamp) append_decimal(*r.timestamp, out);
  if (r.status) append_decimal(*r.status, out);
  out.push_back(0);
}

std::array<uint8_t, 5> encode_timestamp(uint32_t counter) {
  std::array<uint8_t, 5> o{kStampFlagConstant};
  for (int i = 0; i < 4; ++i) {
    uint8_t b = uint8_t(counter >> (8 * i));
    if (b == 0) {
      o[0] |= uint8_t(1u << i);
      b = 1;
    }
    o[1 + i] = b;
  }
  return o;
}

std::optional<uint32_t> decode_timestamp(std::span<const uint8_t, 5> bytes) {
  if (std::find(bytes.begin(), bytes.end(), 0) != bytes.end()) return std::nullopt;
  uint32_t counter = 0;
  for (int i = 0; i < 4; ++i) {
    const uint32_t b = bytes[1 + i] ^ ((bytes[0] >> i) & 1u);
    counter |= b << (8 * i);
  }
  return counter;
}

GloveStatus decode_status(uint8_t status) {
  return {.connected = (status & 1) != 0,
          .wrist_switch = (status & 2) != 0,
          .light = (status & 4) != 0};
}

uint8_t encode_status(const GloveStatus& s) {
  return uint8_t(kStatusConstant | (s.connected ? 1 : 0) | (s.wrist_switch ? 2 : 0) |
                 (s.light ? 4 : 0));
}

std::array<uint8_t, 3> encode_flags(const ParamFlags& f) {
  auto bits = [](std::initializer_list<bool> b) {
    uint8_t v = 0, i = 0;
    for (bool x : b) v |= uint8_t((x ? 1 : 0) << i++);
    return v;
  };
  return {bits({f.glove_in, f.switch_on, f.light_on}),
          bits({f.ext_sync_binary, f.ext_sync_ascii, f.status_byte, f.switch_controls_light,
                f.filter, f.timestamp, f.right_handed, f.glove_valid}),
          bits({f.quantized, f.cybertouch})};
}

ParamFlags decode_flags(std::span<const uint8_t, 3> b) {
  auto bit = [&](int byte, int i) { return ((b[byte] >> i) & 1) != 0; };
  ParamFlags f;
  f.glove_in = bit(0, 0);
  f.switch_on = bit(0, 1);
  f.light_on = bit(0, 2);
  f.ext_sync_binary = bit(1, 0);
  f.ext_sync_ascii = bit(1, 1);
  f.status_byte = bit(1, 2);
  f.switch_controls_light = bit(1, 3);
  f.filter = bit(1, 4);
  f.timestamp = bit(1, 5);
  f.right_handed = bit(1, 6);
  f.glove_valid = bit(1, 7);
  f.quantized = bit(2, 0);
  f.cybertouch = bit(2, 1);
  return f;
}

std::array<uint8_t, 3> encode_mask(uint32_t mask) {
  return {uint8_t(mask), uint8_t(mask >> 8), uint8_t(mask >> 16)};
}

uint32_t decode_mask(std::span<const uint8_t, 3> b) {
  return uint32_t(b[0]) | uint32_t(b[1]) << 8 | uint32_t(b[2]) << 16;
}

int joint_of_bit(int bit) {
  if (bit < 0 || bit == 7 || bit >= 23) return -1;
  return bit < 7 ? bit : bit - 1;
}

std::vector<int> mask_joints(uint32_t mask, int n) {
  std::vector<int> joints;
  for (int bit = 0; bit < 24 && int(joints.size()) < n; ++bit) {
    if ((mask >> bit & 1) && joint_of_bit(bit) >= 0) joints.push_back(joint_of_bit(bit));
  }
  return joints;
}

std::vector<uint8_t> query(char letter) {
  return {'?', uint8_t(letter)};
}

std::vector<uint8_t> set(char letter, uint8_t value) {
  return {uint8_t(letter), value};
}

std::vector<uint8_t> set_mask(uint32_t mask) {
  const auto m = encode_mask(mask);
  return {'M', m[0], m[1], m[2]};
}

std::vector<uint8_t> set_flags(const ParamFlags& f) {
  const auto b = encode_flags(f);
  return {'P', b[0], b[1], b[2]};
}

std::vector<uint8_t> set_period(uint16_t w1, uint16_t w2) {
  return ascii('t', {w1, w2});
}

std::vector<uint8_t> set_period_binary(uint16_t w1, uint16_t w2) {
  return {'T', uint8_t(w1 >> 8), uint8_t(w1), uint8_t(w2 >> 8), uint8_t(w2)};
}

std::vector<uint8_t> ascii(char letter, std::initializer_list<long> params) {
  std::string s(1, letter);
  for (long p : params) s += " " + std::to_string(p);
  s += char(kCR);
  return {s.begin(), s.end()};
}

std::vector<uint8_t> actuators_all(const std::array<uint8_t, 6>& amplitudes) {
  std::vector<uint8_t> c{'A', 0xFF};
  c.insert(c.end(), amplitudes.begin(), amplitudes.end());
  return c;
}

std::vector<uint8_t> actuators_some(std::span<const std::pair<uint8_t, uint8_t>> index_amp) {
  std::vector<uint8_t> c{'A', uint8_t(index_amp.size())};
  for (auto [i, a] : index_amp) {
    c.push_back(i);
    c.push_back(a);
  }
  return c;
}

std::vector<uint8_t> hw_offset(uint8_t sensor, uint8_t offset) {
  return {'C', 'O', sensor, offset};
}

std::vector<uint8_t> hw_gain(uint8_t sensor, uint8_t gain) {
  return {'C', 'G', sensor, gain};
}

std::vector<uint8_t> hw_calibration(std::span<const uint8_t> offsets,
                                    std::span<const uint8_t> gains) {
  std::vector<uint8_t> c{'C', 'A'};
  c.insert(c.end(), offsets.begin(), offsets.end());
  c.insert(c.end(), gains.begin(), gains.end());
  return c;
}

int query_length(char letter) {
  switch (letter) {
    case 'A':
      return 6;
    case 'T':
      return 4;
    case 'K':
    case 'M':
    case 'P':
      return 3;
    case 'B':
    case 'D':
    case 'F':
    case 'G':
    case 'J':
    case 'L':
    case 'N':
    case 'Q':
    case 'R':
    case 'S':
    case 'U':
    case 'W':
    case 'Y':
      return 1;
    default:
      return -1;
  }
}

Parser::Parser(RecordFormat f, int max_extra) : format_(clamped(f)), max_extra_(max_extra) {}

void Parser::set_format(RecordFormat f) {
  format_ = clamped(f);
}

void Parser::expect_query(char letter, int data_bytes) {
  if (expected_.size() == 16) expected_.pop_front();
  expected_.emplace_back(letter, data_bytes);
}

void Parser::feed(std::span<const uint8_t> bytes, std::vector<Frame>& out) {
  for (uint8_t b : bytes) on_byte(b, out);
}

void Parser::on_byte(uint8_t b, std::vector<Frame>& out) {
  if (skipping_) {
    ++resyncs_;
    skipping_ = b != 0;
    return;
  }
  if (buf_.empty() && b == 0) {
    ++resyncs_;
    return;
  }
  buf_.push_back(b);
  if (buf_.size() == 2 && buf_[0] == '?' && b != 0) {
    for (auto it = expected_.begin(); it != expected_.end(); ++it) {
      if (it->first == char(b)) {
        announced_ = true;
        reply_length_ = it->second;
        expected_.erase(expected_.begin(), it + 1);
        break;
      }
    }
    return;
  }
  if (reply_length_ >= 0) {
    if (buf_.size() < size_t(reply_length_) + 3) return;
    if (b == 0) {
      finish(out);
    } else {
      reject();
      skipping_ = true;
    }
    return;
  }
  if (b == 0) {
    finish(out);
  } else if (buf_.size() > kMaxSegment) {
    reject();
    skipping_ = true;
  }
}

void Parser::reject() {
  ++corrupt_;
  resyncs_ += buf_.size();
  buf_.clear();
  reply_length_ = -1;
  announced_ = false;
}

void Parser::finish(std::vector<Frame>& out) {
  const auto segment = std::span<const uint8_t>(buf_).first(buf_.size() - 1);
  Frame f;
  size_t skipped = 0;
  bool ok = classify(segment, f);
  // A damaged terminator merges a record into what came before it: deliver the record the
  // segment ends with (the shortest valid one, so that a header-like byte before it is skipped).
  const size_t first = segment.size() > kMaxResync ? segment.size() - kMaxResync : 1;
  for (size_t k = segment.size(); !ok && k-- > first;) {
    ok =
        is_record_header(segment[k]) && classify(segment.subspan(k), f) && f.kind == Frame::kRecord;
    if (ok) {
      skipped = k;
    } else {
      f = Frame{};
    }
  }
  if (!ok) return reject();
  if (skipped > 0) {
    ++corrupt_;
    resyncs_ += skipped;
  }
  out.push_back(std::move(f));
  buf_.clear();
  reply_length_ = -1;
  announced_ = false;
}

bool Parser::classify(std::span<const uint8_t> p, Frame& f) const {
  const uint8_t h = p[0];
  if (h == 'G' || h == 'S' || h == 'Y') return binary_record(p, f);
  if ((h == 'g' || h == 's' || h == 'y') && p.size() > 1 && p[1] == ' ' && ascii_record(p, f))
    return true;
  if (h == '?') {
    if (p.size() < 2) return false;
    const auto data = p.subspan(2);
    const int table = query_length(char(p[1]));
    if (!announced_ && table >= 0 && data.size() != size_t(table)) return false;
    f.kind = p[1] == 'i' ? Frame::kText : Frame::kQuery;
    f.letters = char(p[1]);
    f.data.assign(data.begin(), data.end());
    return true;
  }
  if (h == 'e') {
    f.kind = Frame::kError;
    return error_pairs(p, f.letters);
  }
  const bool crlf_tail = p.size() >= 3 && p[p.size() - 2] == kCR && p.back() == kLF;
  if (crlf_tail &&
      ((h == kReboot && p.size() == 3) || (h == '^' && p.size() == 4 && p[1] == 'R'))) {
    f.kind = Frame::kRebooted;
    return true;
  }
  if (h == 'C' && p.size() == 2 && (p[1] == 'A' || p[1] == 'O' || p[1] == 'G')) {
    f.kind = Frame::kAck;
    f.letters = {'C', char(p[1])};
    return true;
  }
  if ((p.size() == 1 && kAckLetters.find(char(h)) != kAckLetters.npos) || ascii_echo(p)) {
    f.kind = Frame::kAck;
    f.letters = char(h);
    return true;
  }
  return false;
}

bool Parser::binary_record(std::span<const uint8_t> p, Frame& f) const {
  const size_t fixed = size_t(record_size(format_)) - 1;
  if (p.size() < fixed) {  // e.g. 'G' 'e' 'g': the header and error pairs only
    f.kind = Frame::kError;
    return error_pairs(p.subspan(1), f.letters);
  }
  Record& r = f.record;
  r.header = p[0];
  size_t i = 1;
  r.values.assign(p.begin() + 1, p.begin() + 1 + format_.values);
  i += size_t(format_.values);
  if (format_.timestamp) {
    r.timestamp = decode_timestamp(p.subspan(i).first<5>());
    if (!r.timestamp) return false;
    i += 5;
  }
  if (format_.status) r.status = p[i++];
  int extra = 0;
  while (i < p.size()) {
    if (p[i] == 'e' && i + 1 < p.size() && is_error_code(p[i + 1])) {
      r.errors += char(p[i + 1]);
      i += 2;
    } else {
      if (++extra > max_extra_) return false;
      ++i;
    }
  }
  f.kind = Frame::kRecord;
  return true;
}

bool Parser::ascii_record(std::span<const uint8_t> p, Frame& f) const {
  std::vector<uint32_t> fields;
  size_t i = 1;
  while (i < p.size()) {
    if (p[i] != ' ' || i + 1 >= p.size()) return false;
    uint64_t v = 0;
    size_t digits = 0;
    for (++i; i < p.size() && p[i] >= '0' && p[i] <= '9'; ++i, ++digits) {
      v = v * 10 + (p[i] - '0');
      if (v > UINT32_MAX) return false;
    }
    if (digits == 0) return false;
    fields.push_back(uint32_t(v));
  }
  const size_t n = size_t(format_.values);
  if (fields.size() != n + (format_.timestamp ? 1 : 0) + (format_.status ? 1 : 0)) return false;
  Record& r = f.record;
  r.header = p[0];
  for (size_t k = 0; k < n; ++k) {
    if (fields[k] < 1 || fields[k] > 255) return false;
    r.values.push_back(uint8_t(fields[k]));
  }
  if (format_.timestamp) r.timestamp = fields[n];
  if (format_.status) {
    if (fields.back() < 1 || fields.back() > 255) return false;
    r.status = uint8_t(fields.back());
  }
  f.kind = Frame::kRecord;
  return true;
}

}  // namespace tactus::devices::cyberglove
