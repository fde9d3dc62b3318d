// libFuzzer target for the FASTRAK host-side parser (components/devices/fastrak_parser.cpp).
//
// Input layout: byte 0 = flags (bit 0 binary, bit 1 centimetres, bits 2-3 = stations - 1);
// then per station a list length (mod 9) and that many item selectors (mod the item table);
// the rest is the serial stream, fed in chunks whose sizes are taken from the stream itself
// (one size byte, then up to 32 bytes). Invariants, abort() on violation: every delivered
// record has a configured station, a valid error byte, finite values and exactly the fields
// its format lists; replies are printable lines ending in CR LF; counters never decrease;
// chunked and one-shot feeding give the same results; in binary mode a delivered record
// re-encodes to bytes that parse back to the same record.
//
// Build: tests/fuzz/CMakeLists.txt (the fastrak_*.cpp protocol sources and the spatial module).
// Seeds: tests/fuzz/corpus/fastrak/.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "components/devices/fastrak_protocol.h"

namespace fk = tactus::devices::fastrak;

namespace {

constexpr int kItems[] = {0,  1,  2,  3,  4,  5,  6,  7,  11, 16, 18, 19,
                          20, 50, 51, 52, 53, 54, 55, 56, 57, 61, 66};
constexpr size_t kItemCount = sizeof(kItems) / sizeof(kItems[0]);

void check(bool ok) {
  if (!ok) std::abort();
}

bool lists(const fk::Format& f, std::initializer_list<int> items) {
  for (int i : f.items)
    for (int j : items)
      if (i == j) return true;
  return false;
}

template <size_t N>
bool finite(const std::optional<std::array<double, N>>& v) {
  if (!v) return true;
  for (double x : *v)
    if (!std::isfinite(x)) return false;
  return true;
}

void check_record(const fk::Parser& p, const fk::Record& r) {
  check(r.station >= 1 && r.station <= fk::kMaxStations);
  const auto& f = p.format(r.station);
  check(f.has_value());
  check(r.error == ' ' || (r.error >= 'a' && r.error <= 'z') || (r.error >= 'A' && r.error <= 'Z'));
  check(r.position.has_value() == lists(*f, {2, 52, 18}));
  check(r.rel_position.has_value() == lists(*f, {3, 53}));
  check(r.euler_deg.has_value() == lists(*f, {4, 54, 19}));
  check(r.quaternion.has_value() == lists(*f, {11, 61, 20}));
  check(r.cosines.has_value() == lists(*f, {5, 6, 7, 55, 56, 57}));
  check(r.stylus.has_value() == lists(*f, {16, 66}));
  check(!r.stylus || *r.stylus == 0 || *r.stylus == 1);
  check(finite(r.position) && finite(r.rel_position) && finite(r.euler_deg) &&
        finite(r.quaternion));
  if (r.cosines)
    for (const auto& row : *r.cosines)
      for (double x : row) check(std::isfinite(x));
  if (f->binary) {  // floats and 16-bit counts re-encode exactly
    std::vector<uint8_t> bytes;
    fk::encode_record(*f, r, bytes);
    check(bytes.size() == fk::record_size(*f));
    fk::Parser again;
    again.set_format(r.station, *f);
    std::vector<fk::Record> out;
    again.feed(bytes, out);
    check(out.size() == 1 && out[0] == r && again.corrupt() == 0);
  }
}

void check_reply(const fk::Reply& r) {
  const std::string& t = r.text;
  check(t.size() >= 5 && t.size() <= fk::kMaxReplyBytes);
  check(t[0] == '2' && t[1] == r.station && t[2] == r.command);
  check(t[t.size() - 2] == '\r' && t[t.size() - 1] == '\n');
  for (size_t i = 0; i + 2 < t.size(); ++i) check(t[i] >= 0x20 && t[i] <= 0x7E);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  size_t at = 0;
  auto next = [&]() -> uint8_t { return at < size ? data[at++] : 0; };
  const uint8_t flags = next();
  const int stations = 1 + ((flags >> 2) & 3);
  fk::Parser chunked, whole;
  for (int s = 1; s <= stations; ++s) {
    fk::Format f;
    f.binary = flags & 1;
    f.centimetres = flags & 2;
    f.items.clear();
    const int n = next() % 9;
    for (int i = 0; i < n; ++i) f.items.push_back(kItems[next() % kItemCount]);
    chunked.set_format(s, f);
    whole.set_format(s, f);
  }

  std::vector<fk::Record> records;
  std::vector<fk::Reply> replies;
  std::vector<uint8_t> stream;
  uint64_t corrupt = 0, resyncs = 0;
  while (at < size) {
    const size_t n = std::min<size_t>(next() % 33, size - at);
    const std::span<const uint8_t> chunk(data + at, n);
    at += n;
    stream.insert(stream.end(), chunk.begin(), chunk.end());
    const size_t before_r = records.size(), before_q = replies.size();
    chunked.feed(chunk, records, replies);
    check(chunked.corrupt() >= corrupt && chunked.resyncs() >= resyncs);
    check(chunked.resyncs() >= chunked.corrupt());
    corrupt = chunked.corrupt();
    resyncs = chunked.resyncs();
    check(chunked.records() == records.size() && chunked.replies() == replies.size());
    for (size_t i = before_r; i < records.size(); ++i) check_record(chunked, records[i]);
    for (size_t i = before_q; i < replies.size(); ++i) check_reply(replies[i]);
  }

  std::vector<fk::Record> records1;
  std::vector<fk::Reply> replies1;
  whole.feed(stream, records1, replies1);
  check(records1 == records && replies1 == replies);
  check(whole.corrupt() == chunked.corrupt() && whole.resyncs() == chunked.resyncs());
  check(whole.buffered() == chunked.buffered());
  return 0;
}
