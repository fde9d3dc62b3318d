// libFuzzer target for the CyberGlove host parser (devices/cyberglove_protocol.h).
//
// Input: byte 0 picks the record format (bits 0..4: values - 1, clamped to 24; bit 5: status;
// bit 6: time stamp), byte 1 the tolerated extra bytes (bits 0..1) and, in its upper bits, the
// first chunk length; byte 2 a query letter announced before feeding (0 = none). The rest is
// fed in chunks: each chunk's length is 1 + (first byte of the previous chunk) % 17.
// Invariants (abort() on violation): every record has the configured number of values, each
// 1..255, a status byte and a time stamp exactly when configured, a header of G S Y g s y;
// corrupt() and resyncs() never decrease; every byte is accounted for (resyncs never exceed
// the bytes fed).
//
// Build: clang++ -std=c++20 -g -O1 -fsanitize=fuzzer,address,undefined -Icomponents
//   tests/fuzz/cyberglove_fuzz.cpp components/devices/cyberglove_protocol.cpp -o cyberglove_fuzz
// Run:   ./cyberglove_fuzz tests/fuzz/corpus/cyberglove
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <vector>

#include "components/devices/cyberglove_protocol.h"

namespace cg = tactus::devices::cyberglove;

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

void check_frame(const cg::Frame& f, const cg::RecordFormat& fmt) {
  if (f.kind != cg::Frame::kRecord) return;
  const cg::Record& r = f.record;
  const uint8_t h = r.header;
  check(h == 'G' || h == 'S' || h == 'Y' || h == 'g' || h == 's' || h == 'y');
  check(int(r.values.size()) == fmt.values);
  for (uint8_t v : r.values) check(v != 0);
  check(r.status.has_value() == fmt.status);
  check(!r.status || *r.status != 0);
  check(r.timestamp.has_value() == fmt.timestamp);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 3) return 0;
  const cg::RecordFormat fmt{.values = std::min(1 + (data[0] & 0x1F), 24),
                             .status = (data[0] & 0x20) != 0,
                             .timestamp = (data[0] & 0x40) != 0};
  cg::Parser parser(fmt, data[1] & 3);
  if (data[2] != 0) parser.expect_query(char(data[2]));
  const std::span<const uint8_t> stream(data + 3, size - 3);
  std::vector<cg::Frame> out;
  uint64_t corrupt = 0, resyncs = 0;
  size_t at = 0, chunk = 1 + (data[1] >> 2) % 17;
  while (at < stream.size()) {
    const size_t n = std::min(chunk, stream.size() - at);
    out.clear();
    parser.feed(stream.subspan(at, n), out);
    for (const cg::Frame& f : out) check_frame(f, fmt);
    check(parser.corrupt() >= corrupt && parser.resyncs() >= resyncs);
    corrupt = parser.corrupt();
    resyncs = parser.resyncs();
    chunk = 1 + stream[at] % 17;
    at += n;
  }
  check(resyncs <= stream.size());
  return 0;
}
