#include "components/kernel/trace.h"

#include "components/kernel/error.h"

namespace tactus {
namespace {
constexpr Magic kMagic = {'T', 'A', 'C', 'T', 'U', 'S', 'T', 'R'};
constexpr uint32_t kVersion = 2;
constexpr uint8_t kHeader = 'H', kInstant = 'I', kFault = 'X', kEnd = 'E';

Bytes header_bytes(const TraceHeader& h) {
  Bytes b;
  ByteWriter w(b);
  w.str(h.kind);
  w.u64(h.schedule_digest);
  w.u64(h.seed);
  w.str(h.profile);
  w.str(h.schedule_file);
  w.str(h.instance);
  w.i64(h.rate_num);
  w.i64(h.rate_den);
  w.i64(h.rate_offset_ns);
  w.u32(static_cast<uint32_t>(h.ports.size()));
  for (const auto& p : h.ports) {
    w.str(p.name);
    w.str(p.type);
    w.str(p.schema);
    w.str(p.unit);
    w.str(p.frame);
  }
  if (!h.overrides.empty()) {
    w.u32(static_cast<uint32_t>(h.overrides.size()));
    for (const auto& o : h.overrides) w.str(o);
  }
  return b;
}

TraceHeader header_of(ByteReader& r) {
  TraceHeader h;
  h.kind = r.str();
  h.schedule_digest = r.u64();
  h.seed = r.u64();
  h.profile = r.str();
  h.schedule_file = r.str();
  h.instance = r.str();
  h.rate_num = r.i64();
  h.rate_den = r.i64();
  h.rate_offset_ns = r.i64();
  const uint32_t n = r.u32();
  for (uint32_t i = 0; i < n; ++i) {
    TracePort& p = h.ports.emplace_back();
    p.name = r.str();
    p.type = r.str();
    p.schema = r.str();
    p.unit = r.str();
    p.frame = r.str();
  }
  if (!r.at_end())
    for (uint32_t i = 0, count = r.u32(); i < count; ++i) h.overrides.push_back(r.str());
  return h;
}

}  // namespace

int TraceHeader::find(std::string_view port_name) const {
  for (size_t i = 0; i < ports.size(); ++i)
    if (ports[i].name == port_name) return static_cast<int>(i);
  return -1;
}

TraceWriter::TraceWriter(const std::string& path, const TraceHeader& h)
    : file_(path, OutputFile::Mode::kRecords, h.kind), records_(file_, kMagic, kVersion) {
  records_.write(kHeader, header_bytes(h));
  file_.end_record(true);  // a reader finds a valid (empty) trace from the start
}

void TraceWriter::begin(Time t) {
  rec_.clear();
  ByteWriter w(rec_);
  w.i64(t.ns);
  w.u32(0);
  count_ = 0;
}

void TraceWriter::value(uint32_t port, const uint8_t* bytes, uint32_t len) {
  ByteWriter w(rec_);
  w.u32(port);
  w.u32(len);
  w.bytes(bytes, len);
  ++count_;
}

void TraceWriter::end() {
  for (int i = 0; i < 4; ++i) rec_.data()[8 + i] = static_cast<uint8_t>(count_ >> (8 * i));
  records_.write(kInstant, rec_);
}

void TraceWriter::finish(uint64_t digest, uint64_t instants) {
  rec_.clear();
  ByteWriter w(rec_);
  w.u64(digest);
  w.u64(instants);
  records_.write(kEnd, rec_);
  file_.close();
}

void TraceWriter::stop(const std::string& message) {
  if (!file_.open()) return;
  rec_.clear();
  ByteWriter(rec_).str(message);
  records_.write(kFault, rec_);
  file_.close();
}

TraceReader::TraceReader(const std::string& path)
    : records_(path, "trace or journal", kMagic, kVersion,
               "record it again with this build (`tactus run ... --trace FILE` or --journal)") {
  uint8_t tag = 0;
  if (!records_.next(tag, body_) || tag != kHeader) records_.corrupt("should be the header ('H')");
  try {
    ByteReader r(body_);
    header_ = header_of(r);
    if (!r.at_end()) throw DecodeError("bytes after its end");
  } catch (const DecodeError& e) {
    records_.corrupt(std::string("holds an unreadable header: ") + e.what());
  }
}

bool TraceReader::next(TraceInstant& out) {
  if (footer_ || fault_ || cut_off_) return false;
  uint8_t tag = 0;
  if (!records_.next(tag, body_)) {
    cut_off_ = records_.offset();
    return false;
  }
  try {
    ByteReader r(body_);
    switch (tag) {
      case kInstant: {
        out.t = Time{r.i64()};
        const uint32_t n = r.u32();
        if (n > r.remaining() / 8) throw DecodeError("more values than bytes");
        out.values.resize(n);
        for (auto& [port, bytes] : out.values) {
          port = r.u32();
          if (port >= header_.ports.size())
            throw DecodeError("names port " + std::to_string(port) + " but the header lists " +
                              std::to_string(header_.ports.size()));
          const uint32_t len = r.u32();
          const uint8_t* p = r.bytes(len);
          bytes.assign(p, p + len);
        }
        break;
      }
      case kEnd: {
        const uint64_t digest = r.u64();
        footer_ = Footer{digest, r.u64()};
        break;
      }
      case kFault:
        fault_ = r.str();
        break;
      default:
        throw DecodeError("has the unknown tag " + std::to_string(tag));
    }
    if (!r.at_end()) throw DecodeError("has bytes after its end");
  } catch (const DecodeError& e) {
    records_.corrupt(std::string("is unreadable: ") + e.what());
  }
  if (tag == kInstant) return true;
  const uint64_t last = records_.offset();
  if (records_.next(tag, body_))
    records_.corrupt("follows the run's last record (at offset " + std::to_string(last) + ")");
  return false;
}

}  // namespace tactus
