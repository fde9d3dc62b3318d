// Trace and journal files: one self-describing binary format for both.
//
//   "TACTUSTR" u32 version=1
//   header: str kind ("trace" | "journal"), u64 schedule digest, u64 seed, str build profile,
//           str schedule file, str instance (journal: the recorded instance), rate
//           (i64 num, i64 den, i64 offset ns; zero for a trace), u32 port count, and per port
//           str name ("instance.port"), str type, str schema, str unit, str frame
//   records: 'I' i64 t_ns u32 n, then n x (u32 port, u32 byte length, canonical bytes)
//            'X' str message   (the run stopped on a fault; records before it are complete)
//            'E' u64 run digest u64 instants   (the run finished)
//
// All integers little endian (bytes.h). Because every port carries its schema, tools read
// any trace without the C++ types (value.h: flatten_by_schema).
#pragma once

#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "components/kernel/bytes.h"
#include "components/kernel/time.h"

namespace tactus {

struct TracePort {
  std::string name, type, schema, unit, frame;
};

struct TraceHeader {
  std::string kind = "trace";
  uint64_t schedule_digest = 0, seed = 0;
  std::string profile, schedule_file, instance;
  int64_t rate_num = 0, rate_den = 0, rate_offset_ns = 0;
  std::vector<TracePort> ports;
  int find(std::string_view port_name) const;  // index, or -1
};

class TraceWriter {
 public:
  // Throws SpecError if the file cannot be created (before the run starts).
  TraceWriter(const std::string& path, const TraceHeader& header);
  ~TraceWriter();
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;

  void begin(Time t);
  void value(uint32_t port, const uint8_t* bytes, uint32_t len);
  void end();
  void finish(uint64_t digest, uint64_t instants);
  void fault(const std::string& message);
  const std::string& path() const { return path_; }

 private:
  void write(const Bytes& b);
  std::string path_;
  std::FILE* f_ = nullptr;
  Bytes rec_;
  uint32_t count_ = 0;
  size_t count_at_ = 0;
};

struct TraceInstant {
  Time t;
  std::vector<std::pair<uint32_t, std::vector<uint8_t>>> values;
};

class TraceReader {
 public:
  // Throws RunError naming the file if it cannot be read or is not a tactus trace.
  explicit TraceReader(const std::string& path);
  ~TraceReader();
  TraceReader(const TraceReader&) = delete;
  TraceReader& operator=(const TraceReader&) = delete;

  const TraceHeader& header() const { return header_; }
  // Reads the next instant; false at the end (then footer()/fault() tell how it ended).
  bool next(TraceInstant& out);
  struct Footer {
    uint64_t digest, instants;
  };
  const std::optional<Footer>& footer() const { return footer_; }
  const std::optional<std::string>& fault() const { return fault_; }

 private:
  std::vector<uint8_t> read(size_t n, bool allow_eof = false);
  uint32_t u32();
  std::string str();
  std::string path_;
  std::FILE* f_ = nullptr;
  TraceHeader header_;
  std::optional<Footer> footer_;
  std::optional<std::string> fault_;
};

}  // namespace tactus
