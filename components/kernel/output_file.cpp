#include "components/kernel/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <utility>

#include "components/kernel/error.h"

namespace tactus {
namespace {
constexpr size_t kWriteOutBytes = size_t{64} << 10;
}  // namespace

OutputFile::OutputFile(std::string path, Mode mode, std::string what)
    : path_(std::move(path)), what_(std::move(what)), mode_(mode) {
  // A missing folder is created, so `--journal glove=recordings/today/glove.journal` works.
  std::error_code ec;
  const auto dir = std::filesystem::path(path_).parent_path();
  if (!dir.empty()) std::filesystem::create_directories(dir, ec);
  std::string open_path = path_;
  struct stat st {};
  const bool exists = ::stat(path_.c_str(), &st) == 0;
  if (mode_ == Mode::kWhole && (!exists || S_ISREG(st.st_mode))) {
    // Beside the file itself (not a symbolic link to it), so rename() replaces the file.
    target_ = exists ? std::filesystem::canonical(path_, ec).string() : path_;
    if (ec) target_ = path_;
    temp_ = target_ + ".tmp-" + std::to_string(::getpid());
    open_path = temp_;
  }
  fd_ = ::open(open_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd_ < 0) {
    const int err = errno;
    throw SpecError(SourceLoc{path_}, "cannot create " + what_ + " file: " + std::strerror(err));
  }
}

OutputFile::~OutputFile() {
  if (fd_ >= 0) {
    if (mode_ == Mode::kRecords && !failed_) {
      try {
        write_out();
      } catch (const RunError&) {
        // Cut back to its last whole record by fail(); the run has already stopped on an error.
      }
    }
    ::close(fd_);
  }
  if (!temp_.empty()) ::unlink(temp_.c_str());
}

void OutputFile::append(const void* p, size_t n) {
  if (n > 0 && open()) buf_.append(p, n);
}

void OutputFile::end_record(bool now) {
  if (!open()) return;
  if (mode_ == Mode::kRecords) boundaries_.push_back(buf_.size());
  if (now || buf_.size() >= kWriteOutBytes) write_out();
}

void OutputFile::write_out() {
  size_t done = 0;
  while (done < buf_.size()) {
    const ssize_t n = ::write(fd_, buf_.data() + done, buf_.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : ENOSPC;
      // The whole records among the bytes that reached the file are kept.
      size_t whole = 0;
      for (const size_t b : boundaries_)
        if (b <= done) whole = b;
      written_ += whole;
      fail("write", err);
    }
    done += static_cast<size_t>(n);
  }
  written_ += done;
  buf_.clear();
  boundaries_.clear();
}

void OutputFile::fail(const std::string& doing, int err) {
  failed_ = true;
  // What is on disk ends after a whole record (ftruncate fails harmlessly on a device).
  if (mode_ == Mode::kRecords && fd_ >= 0 && ::ftruncate(fd_, static_cast<off_t>(written_)) != 0)
    errno = 0;
  throw RunError("cannot " + doing + " the " + what_ + " " + path_ + ": " + std::strerror(err));
}

void OutputFile::close() {
  if (!open()) return;
  write_out();
  if (!temp_.empty() && ::fsync(fd_) != 0) fail("write", errno);
  const int closed = ::close(std::exchange(fd_, -1));
  if (closed != 0) fail("close", errno);
  if (temp_.empty()) return;
  if (::rename(temp_.c_str(), target_.c_str()) != 0) fail("write", errno);
  temp_.clear();
}

void flush_standard_output(const std::string& what) {
  if (std::fflush(stdout) != 0 || std::ferror(stdout))
    throw RunError("cannot write the " + what + " to standard output: " + std::strerror(errno));
}

}  // namespace tactus
