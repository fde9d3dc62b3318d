#include "components/kernel/trace.h"

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "components/kernel/bytes.h"
#include "components/kernel/error.h"

namespace tactus {
namespace {
constexpr char kMagic[8] = {'T', 'A', 'C', 'T', 'U', 'S', 'T', 'R'};
constexpr uint32_t kVersion = 1;
}  // namespace

int TraceHeader::find(std::string_view port_name) const {
  for (size_t i = 0; i < ports.size(); ++i)
    if (ports[i].name == port_name) return static_cast<int>(i);
  return -1;
}

TraceWriter::TraceWriter(const std::string& path, const TraceHeader& h) : path_(path) {
  // A missing folder is created, so `--journal glove=recordings/today/glove.journal` works.
  std::error_code ec;
  const auto dir = std::filesystem::path(path).parent_path();
  if (!dir.empty()) std::filesystem::create_directories(dir, ec);
  f_ = std::fopen(path.c_str(), "wb");
  if (!f_)
    throw SpecError(SourceLoc{path},
                    std::string("cannot create ") + h.kind + " file: " + std::strerror(errno));
  Bytes b;
  ByteWriter w(b);
  w.bytes(kMagic, sizeof kMagic);
  w.u32(kVersion);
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
  write(b);
}

TraceWriter::~TraceWriter() {
  if (f_) std::fclose(f_);
}

void TraceWriter::write(const Bytes& b) {
  if (std::fwrite(b.data(), 1, b.size(), f_) != b.size())
    throw RunError("writing " + path_ + " failed: " + std::strerror(errno));
}

void TraceWriter::begin(Time t) {
  rec_.clear();
  ByteWriter w(rec_);
  w.u8('I');
  w.i64(t.ns);
  count_at_ = rec_.size();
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
  for (int i = 0; i < 4; ++i) rec_.data()[count_at_ + i] = static_cast<uint8_t>(count_ >> (8 * i));
  write(rec_);
}

void TraceWriter::finish(uint64_t digest, uint64_t instants) {
  rec_.clear();
  ByteWriter w(rec_);
  w.u8('E');
  w.u64(digest);
  w.u64(instants);
  write(rec_);
  std::fflush(f_);
}

void TraceWriter::fault(const std::string& message) {
  rec_.clear();
  ByteWriter w(rec_);
  w.u8('X');
  w.str(message);
  write(rec_);
  std::fflush(f_);
}

TraceReader::TraceReader(const std::string& path) : path_(path) {
  f_ = std::fopen(path.c_str(), "rb");
  if (!f_) throw RunError("cannot open " + path + ": " + std::strerror(errno));
  const auto magic = read(sizeof kMagic);
  if (std::memcmp(magic.data(), kMagic, sizeof kMagic) != 0)
    throw RunError(path + " is not a tactus trace or journal (bad magic)");
  const uint32_t version = u32();
  if (version != kVersion)
    throw RunError(path + ": trace format version " + std::to_string(version) +
                   "; this build reads version " + std::to_string(kVersion));
  header_.kind = str();
  auto u64 = [&] {
    const auto b = read(8);
    return ByteReader(b).u64();
  };
  header_.schedule_digest = u64();
  header_.seed = u64();
  header_.profile = str();
  header_.schedule_file = str();
  header_.instance = str();
  header_.rate_num = static_cast<int64_t>(u64());
  header_.rate_den = static_cast<int64_t>(u64());
  header_.rate_offset_ns = static_cast<int64_t>(u64());
  const uint32_t n = u32();
  for (uint32_t i = 0; i < n; ++i) {
    TracePort p;
    p.name = str();
    p.type = str();
    p.schema = str();
    p.unit = str();
    p.frame = str();
    header_.ports.push_back(std::move(p));
  }
}

TraceReader::~TraceReader() {
  if (f_) std::fclose(f_);
}

std::vector<uint8_t> TraceReader::read(size_t n, bool allow_eof) {
  if (n > (size_t{1} << 28))
    throw RunError(path_ + ": corrupt (a record claims " + std::to_string(n) + " bytes)");
  std::vector<uint8_t> b(n);
  const size_t got = std::fread(b.data(), 1, n, f_);
  if (got == n) return b;
  if (allow_eof && got == 0) return {};
  throw RunError(path_ + ": truncated (the file ends inside a record)");
}

uint32_t TraceReader::u32() {
  const auto b = read(4);
  return ByteReader(b).u32();
}

std::string TraceReader::str() {
  const uint32_t n = u32();
  const auto b = read(n);
  return std::string(b.begin(), b.end());
}

bool TraceReader::next(TraceInstant& out) {
  if (footer_ || fault_) return false;
  const auto tag = read(1, true);
  if (tag.empty()) return false;  // ended without footer: the run was cut off
  switch (tag[0]) {
    case 'I': {
      const auto t = read(8);
      out.t = Time{ByteReader(t).i64()};
      const uint32_t n = u32();
      out.values.resize(n);
      for (auto& [port, bytes] : out.values) {
        port = u32();
        if (port >= header_.ports.size())
          throw RunError(path_ + ": record names port " + std::to_string(port) +
                         " but the header lists " + std::to_string(header_.ports.size()));
        bytes = read(u32());
      }
      return true;
    }
    case 'E': {
      const auto b = read(16);
      ByteReader r(b);
      const uint64_t digest = r.u64();
      footer_ = Footer{digest, r.u64()};
      return false;
    }
    case 'X':
      fault_ = str();
      return false;
    default:
      throw RunError(path_ + ": unknown record tag " + std::to_string(tag[0]));
  }
}

}  // namespace tactus
