// The one way tactus writes a file: every write error, at a write, at the flush or at close,
// becomes an exception naming the file, so a full disk or /dev/full never passes for success.
//
// Two modes (docs/schedules.md, "Output files"):
//   kRecords  written in place, in whole records: bytes are buffered and written out only at a
//             record boundary (end_record), so the file on disk always ends after a whole
//             record, even after SIGKILL. A write that fails (a full disk) is cut back to the
//             last whole record. Traces and journals.
//   kWhole    written to a temporary beside the file (FILE.tmp-PID), made durable and renamed
//             onto FILE by close(): the file is whole or absent, and a file already there stays
//             as it was until then. Summary, checkpoint, CSV, graph. A path that is not a
//             regular file (/dev/null, /dev/full, a pipe) is written in place.
// Missing parent folders are created.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "components/kernel/bytes.h"

namespace tactus {

class OutputFile {
 public:
  enum class Mode { kRecords, kWhole };
  // Creates the file (or its temporary); SpecError naming it if it cannot be created. `what`
  // names the file in messages: "trace", "summary", "checkpoint".
  OutputFile(std::string path, Mode mode, std::string what);
  // An unclosed kRecords file keeps what was written out; an unclosed kWhole file leaves FILE
  // untouched (the temporary is removed). Never throws.
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  void append(const void* p, size_t n);
  void append(std::string_view s) { append(s.data(), s.size()); }
  // Everything appended so far is whole records (kRecords) or may be written out (kWhole);
  // writes it out once enough is buffered (`now`: at once). RunError naming the file if the
  // write fails.
  void end_record(bool now = false);
  // Writes out the rest and closes (kWhole: then renames onto the path). RunError naming the
  // file if anything failed. After close() or a failure, append and end_record do nothing.
  void close();
  // False once a write failed or close() was called.
  bool open() const { return fd_ >= 0 && !failed_; }
  const std::string& path() const { return path_; }

 private:
  void write_out();
  [[noreturn]] void fail(const std::string& doing, int err);
  std::string path_, what_;
  std::string target_, temp_;  // kWhole: the file renamed onto and its temporary, or ""
  Mode mode_;
  int fd_ = -1;
  bool failed_ = false;
  uint64_t written_ = 0;  // bytes on disk, all of them whole records
  Bytes buf_;
  std::vector<size_t> boundaries_;  // kRecords: where records end in buf_
};

// Flushes standard output: RunError naming `what` if it could not be written (`> /dev/full`).
void flush_standard_output(const std::string& what);

}  // namespace tactus
