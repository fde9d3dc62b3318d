// Framed records with a chained check: the integrity layer of traces, journals and checkpoints.
//
//   file:    8-byte magic, u32 format version, then records
//   record:  u8 tag, u32 body length, body, u64 check
//   check:   XXH3-64 of the body, seeded with XXH3-64 of tag and length, which is seeded with
//            the previous record's check (0 for the first): a record that was changed, removed,
//            repeated or moved fails it.
//
// A reader reports damage as a SpecError naming the file and the byte offset of the record
// (docs/schedules.md, "Output files"). A file that ends exactly after a record reads as ending
// there: what the caller makes of a missing end record is its own business.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "components/kernel/bytes.h"
#include "components/kernel/output_file.h"

namespace tactus {

using Magic = char[8];

class RecordWriter {
 public:
  // Appends the magic and the version to `out`.
  RecordWriter(OutputFile& out, const Magic& magic, uint32_t version);
  // Appends one record; it is whole, so `out` may write it out (end_record).
  void write(uint8_t tag, const Bytes& body);

 private:
  OutputFile& out_;
  uint64_t check_ = 0;
};

class RecordReader {
 public:
  // Opens `path` if it is a regular file (never waiting on a FIFO, never reading a device or a
  // directory) that starts with `magic` and `version`; else a SpecError naming the file. `what`
  // names the kind of file in messages ("checkpoint"), `remedy` says how to make one of this
  // version ("make it again with ...").
  RecordReader(const std::string& path, const std::string& what, const Magic& magic,
               uint32_t version, const std::string& remedy);
  ~RecordReader();
  RecordReader(const RecordReader&) = delete;
  RecordReader& operator=(const RecordReader&) = delete;

  // The next record; false if the file ends exactly here. SpecError at the record's offset if
  // it fails its check or the file ends inside it.
  bool next(uint8_t& tag, std::vector<uint8_t>& body);
  // Where the record last read starts (after next() returned false: the end of the file).
  uint64_t offset() const { return offset_; }
  // A SpecError: the record at offset() is damaged, `why`.
  [[noreturn]] void corrupt(const std::string& why) const;
  const std::string& path() const { return path_; }

 private:
  bool read(void* p, size_t n);  // false if the file ends first
  std::string path_, what_;
  std::FILE* f_ = nullptr;
  uint64_t size_ = 0, pos_ = 0, offset_ = 0, check_ = 0;
};

}  // namespace tactus
