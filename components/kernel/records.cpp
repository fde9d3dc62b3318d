#include "components/kernel/records.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <limits>

#include <xxhash.h>

#include "components/kernel/error.h"
#include "components/kernel/input_file.h"

namespace tactus {
namespace {

constexpr size_t kHead = 5, kCheck = 8;

// The check of a record whose tag and length are `head`, chained on `previous`.
uint64_t check_of(const uint8_t (&head)[kHead], const uint8_t* body, size_t len,
                  uint64_t previous) {
  return XXH3_64bits_withSeed(body, len, XXH3_64bits_withSeed(head, kHead, previous));
}

void put_le(uint8_t* p, uint64_t v, size_t n) {
  for (size_t i = 0; i < n; ++i) p[i] = static_cast<uint8_t>(v >> (8 * i));
}

uint64_t get_le(const uint8_t* p, size_t n) {
  uint64_t v = 0;
  for (size_t i = 0; i < n; ++i) v |= static_cast<uint64_t>(p[i]) << (8 * i);
  return v;
}

}  // namespace

RecordWriter::RecordWriter(OutputFile& out, const Magic& magic, uint32_t version) : out_(out) {
  uint8_t v[4];
  put_le(v, version, sizeof v);
  out_.append(magic, sizeof(Magic));
  out_.append(v, sizeof v);
}

void RecordWriter::write(uint8_t tag, const Bytes& body) {
  uint8_t head[kHead] = {tag};
  put_le(head + 1, body.size(), 4);
  check_ = check_of(head, body.data(), body.size(), check_);
  uint8_t check[kCheck];
  put_le(check, check_, kCheck);
  out_.append(head, kHead);
  out_.append(body.data(), body.size());
  out_.append(check, kCheck);
  out_.end_record();
}

RecordReader::RecordReader(const std::string& path, const std::string& what, const Magic& magic,
                           uint32_t version, const std::string& remedy)
    : path_(path), what_(what) {
  const SourceLoc at{path};
  // No size limit: a record that claims more bytes than the file holds is refused when read.
  const auto [fd, size] =
      open_input_file(path, "the " + what, std::numeric_limits<uint64_t>::max());
  f_ = ::fdopen(fd, "rb");
  if (f_ == nullptr) {
    ::close(fd);
    throw SpecError(at, "cannot open the " + what + ": " + std::strerror(errno));
  }
  size_ = size;
  if (size_ == 0) throw SpecError(at, "is empty, not a tactus " + what);
  uint8_t start[sizeof(Magic) + 4];
  if (!read(start, sizeof start) || std::memcmp(start, magic, sizeof(Magic)) != 0)
    throw SpecError(at, "not a tactus " + what + " (it does not start with \"" +
                            std::string(magic, sizeof(Magic)) + "\")");
  const uint64_t v = get_le(start + sizeof(Magic), 4);
  if (v != version)
    throw SpecError(at, what + " format version " + std::to_string(v) +
                            "; this build reads version " + std::to_string(version) +
                            " only: " + remedy);
  offset_ = pos_;
}

RecordReader::~RecordReader() {
  if (f_) std::fclose(f_);
}

bool RecordReader::read(void* p, size_t n) {
  const size_t got = std::fread(p, 1, n, f_);
  pos_ += got;
  return got == n;
}

void RecordReader::corrupt(const std::string& why) const {
  throw SpecError(SourceLoc{path_}, "damaged " + what_ + ": the record at byte offset " +
                                        std::to_string(offset_) + " " + why);
}

bool RecordReader::next(uint8_t& tag, std::vector<uint8_t>& body) {
  offset_ = pos_;
  uint8_t head[kHead];
  if (!read(head, kHead)) {
    if (pos_ == offset_) return false;
    corrupt("is cut short: the file ends inside it");
  }
  tag = head[0];
  const uint64_t len = get_le(head + 1, 4);
  const uint64_t left = size_ > pos_ ? size_ - pos_ : 0;
  if (len + kCheck > left)
    corrupt("claims " + std::to_string(len) + " bytes, but the file ends " + std::to_string(left) +
            " bytes after its head");
  body.resize(len);
  uint8_t check[kCheck];
  if (!read(body.data(), len) || !read(check, kCheck))
    corrupt("is cut short: the file ends inside it");
  const uint64_t want = check_of(head, body.data(), len, check_);
  if (get_le(check, kCheck) != want)
    corrupt("fails its checksum: the file was changed after tactus wrote it");
  check_ = want;
  return true;
}

}  // namespace tactus
