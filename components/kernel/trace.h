// Trace and journal files: one self-describing binary format for both, in framed records with
// a chained checksum (records.h: tag, length, body, check).
//
//   "TACTUSTR" u32 version=2
//   'H' header: str kind ("trace" | "journal"), u64 schedule digest, u64 seed, str build
//       profile, str schedule file, str instance (journal: the recorded instance), rate
//       (i64 num, i64 den, i64 offset ns; zero for a trace), u32 port count, and per port
//       str name ("instance.port"), str type, str schema, str unit, str frame; then, only if
//       the run had overrides, u32 count and per override str "PATH=VALUE" (--set)
//   'I' i64 t_ns u32 n, then n x (u32 port, u32 byte length, canonical bytes)
//   'X' str message   (the run stopped on a fault or a signal; the last record)
//   'E' u64 run digest u64 instants   (the run finished; the last record)
//
// All integers little endian (bytes.h). Because every port carries its schema, tools read
// any trace without the C++ types (value.h: flatten_by_schema). The file is written in place,
// in whole records (output_file.h): after SIGKILL or a full disk it ends after the last whole
// record, without 'X' or 'E', and reads as cut off there. Version 1 had no checks; it is
// refused with a message saying to record the file again.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "components/kernel/bytes.h"
#include "components/kernel/output_file.h"
#include "components/kernel/records.h"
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
  std::vector<std::string> overrides;          // the run's `--set PATH=VALUE`, in order
  int find(std::string_view port_name) const;  // index, or -1
};

class TraceWriter {
 public:
  // Creates the file and writes the header out: SpecError if it cannot be created, RunError if
  // the header cannot be written (a full disk).
  TraceWriter(const std::string& path, const TraceHeader& header);
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;

  // One instant: begin, a value per port, end. RunError naming the file if a write fails.
  void begin(Time t);
  void value(uint32_t port, const uint8_t* bytes, uint32_t len);
  void end();
  // Writes 'E' and closes the file; RunError naming the file if that fails.
  void finish(uint64_t digest, uint64_t instants);
  // Writes 'X' and closes the file, if it is still open; RunError naming the file if that fails.
  void stop(const std::string& message);
  const std::string& path() const { return file_.path(); }

 private:
  OutputFile file_;
  RecordWriter records_;
  Bytes rec_;
  uint32_t count_ = 0;
};

struct TraceInstant {
  Time t;
  std::vector<std::pair<uint32_t, std::vector<uint8_t>>> values;
};

class TraceReader {
 public:
  // SpecError naming the file if it cannot be read, is not a regular file, not a tactus trace
  // or journal, of another version, or its header is damaged.
  explicit TraceReader(const std::string& path);

  const TraceHeader& header() const { return header_; }
  // Reads the next instant; false at the end (then footer(), fault() or cut_off() tell how it
  // ended). SpecError with the byte offset if a record is damaged.
  bool next(TraceInstant& out);
  struct Footer {
    uint64_t digest, instants;
  };
  const std::optional<Footer>& footer() const { return footer_; }
  const std::optional<std::string>& fault() const { return fault_; }
  // The byte offset at which the file ends without 'E' or 'X' (a killed run, a full disk).
  const std::optional<uint64_t>& cut_off() const { return cut_off_; }
  const std::string& path() const { return records_.path(); }

 private:
  RecordReader records_;
  std::vector<uint8_t> body_;
  TraceHeader header_;
  std::optional<Footer> footer_;
  std::optional<std::string> fault_;
  std::optional<uint64_t> cut_off_;
};

}  // namespace tactus
