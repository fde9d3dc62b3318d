#include "components/devices/fastrak_parser.h"

#include <stdexcept>
#include <string>

#include "components/devices/fastrak_fields.h"

namespace tactus::devices::fastrak {

using namespace detail;

namespace {

bool reply_station(char c) {
  return c == ' ' || (c >= '1' && c <= '4');
}

}  // namespace

Parser::Parser() = default;

void Parser::set_format(int station, const Format& f) {
  if (station < 1 || station > kMaxStations)
    throw std::invalid_argument("fastrak: station must be 1..4, got " + std::to_string(station));
  if (f.items.size() > static_cast<size_t>(kMaxItems))
    throw std::invalid_argument("fastrak: an output list holds at most 32 items");
  for (int item : f.items)
    if (!is_item(item))
      throw std::invalid_argument("fastrak: unknown output-list item " + std::to_string(item));
  formats_[station - 1] = f;
}

void Parser::clear_format(int station) {
  if (station >= 1 && station <= kMaxStations) formats_[station - 1].reset();
}

const std::optional<Format>& Parser::format(int station) const {
  static const std::optional<Format> kNone;
  return station >= 1 && station <= kMaxStations ? formats_[station - 1] : kNone;
}

void Parser::reset() {
  buf_.clear();
  head_ = 0;
}

Parser::Scan Parser::scan(size_t& length, Record& rec) const {
  const uint8_t* p = buf_.data() + head_;
  const size_t avail = buf_.size() - head_;
  if (avail == 0) return Scan::kNeedMore;
  if (p[0] == '2') {
    if (avail < 2) return Scan::kNeedMore;
    if (!reply_station(static_cast<char>(p[1]))) return Scan::kBad;
    if (avail < 3) return Scan::kNeedMore;
    if (!is_letter(p[2])) return Scan::kBad;
    for (size_t i = 3; i + 2 <= kMaxReplyBytes; ++i) {  // CR at i, LF at i + 1
      if (i >= avail) return Scan::kNeedMore;
      if (p[i] == '\r') {
        if (i + 1 >= avail) return Scan::kNeedMore;
        if (p[i + 1] != '\n') return Scan::kBad;
        length = i + 2;
        return Scan::kReply;
      }
      if (!printable(p[i])) return Scan::kBad;
    }
    return Scan::kBad;
  }
  if (p[0] != '0') return Scan::kBad;
  if (avail < 2) return Scan::kNeedMore;
  const int station = p[1] - '0';
  if (station < 1 || station > kMaxStations || !formats_[station - 1]) return Scan::kBad;
  if (avail < 3) return Scan::kNeedMore;
  if (!valid_error_byte(p[2])) return Scan::kBad;
  const Format& f = *formats_[station - 1];
  const size_t size = record_size(f);
  if (avail < size) return Scan::kNeedMore;

  rec = Record{};
  rec.station = station;
  rec.error = p[2];
  size_t at = 3;
  bool first16 = true;
  for (int item : f.items) {
    const ItemDesc d = *describe(item);
    const uint8_t* q = p + at;
    at += item_size(d, f.binary);
    switch (d.field) {
      case Field::kSpace:
        if (q[0] != ' ') return Scan::kBad;
        continue;
      case Field::kCrLf:
        if (q[0] != '\r' || q[1] != '\n') return Scan::kBad;
        continue;
      case Field::kStylus:
        if (q[0] != ' ' || (q[1] != '0' && q[1] != '1')) return Scan::kBad;
        rec.stylus = q[1] - '0';
        continue;
      default:
        break;
    }
    const Enc e = encoding(d, f.binary);
    const size_t w = value_width(e);
    std::array<double, 4> v{};
    for (int i = 0; i < d.values; ++i, q += w) {
      const std::optional<double> x = parse_value(e, d.field, f.centimetres, q, first16);
      if (!x) return Scan::kBad;
      v[i] = *x;
    }
    const std::array<double, 3> v3{v[0], v[1], v[2]};
    switch (d.field) {
      case Field::kPosition:
        rec.position = v3;
        break;
      case Field::kRelPosition:
        rec.rel_position = v3;
        break;
      case Field::kEuler:
        rec.euler_deg = v3;
        break;
      case Field::kQuaternion:
        rec.quaternion = v;
        break;
      case Field::kCos:
        if (!rec.cosines) rec.cosines.emplace();
        (*rec.cosines)[d.cos_row] = v3;
        break;
      default:
        break;
    }
  }
  length = size;
  return Scan::kRecord;
}

void Parser::feed(std::span<const uint8_t> bytes, std::vector<Record>& records,
                  std::vector<Reply>& replies) {
  buf_.insert(buf_.end(), bytes.begin(), bytes.end());
  while (true) {
    size_t length = 0;
    Record rec;
    const Scan s = scan(length, rec);
    if (s == Scan::kNeedMore) break;
    if (s == Scan::kBad) {
      if (!hunting_) ++corrupt_;
      hunting_ = true;
      ++resyncs_;
      ++head_;
      continue;
    }
    hunting_ = false;
    if (s == Scan::kRecord) {
      records.push_back(rec);
      ++records_;
    } else {
      const auto* c = reinterpret_cast<const char*>(buf_.data() + head_);
      replies.push_back(Reply{c[1], c[2], std::string(c, length)});
      ++replies_;
    }
    head_ += length;
  }
  buf_.erase(buf_.begin(), buf_.begin() + static_cast<std::ptrdiff_t>(head_));
  head_ = 0;
}

void Parser::feed(std::span<const uint8_t> bytes, std::vector<Record>& records) {
  std::vector<Reply> replies;
  feed(bytes, records, replies);
}

}  // namespace tactus::devices::fastrak
