#include "components/kernel/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "components/kernel/error.h"

namespace tactus {
namespace {

[[noreturn]] void refuse(const std::string& path, const std::string& what, const std::string& why) {
  throw SpecError(SourceLoc{path}, "cannot open " + what + ": " + why);
}

const char* kind(mode_t m) {
  if (S_ISFIFO(m)) return "a FIFO";
  if (S_ISCHR(m)) return "a character device";
  if (S_ISBLK(m)) return "a block device";
  if (S_ISSOCK(m)) return "a socket";
  return "not a regular file";
}

std::string mib(uint64_t bytes) {
  if (bytes % (1 << 20) != 0) return std::to_string(bytes) + " bytes";
  return std::to_string(bytes >> 20) + " MiB";
}

// The checks on a stat result; returns the size.
uint64_t check(const struct stat& st, const std::string& path, const std::string& what,
               uint64_t max_bytes) {
  if (S_ISDIR(st.st_mode)) refuse(path, what, std::strerror(EISDIR));
  if (!S_ISREG(st.st_mode))
    refuse(path, what, std::string("it is ") + kind(st.st_mode) + ", not a regular file");
  const auto size = static_cast<uint64_t>(st.st_size);
  if (size > max_bytes)
    refuse(path, what,
           "it is too large (" + std::to_string(size) + " bytes; at most " + mib(max_bytes) + ")");
  return size;
}

}  // namespace

InputFd open_input_file(const std::string& path, const std::string& what, uint64_t max_bytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) refuse(path, what, std::strerror(errno));
  check(st, path, what, max_bytes);
  // O_NONBLOCK: should the path have become a FIFO since the stat, open returns at once.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) refuse(path, what, std::strerror(errno));
  try {
    if (::fstat(fd, &st) != 0) refuse(path, what, std::strerror(errno));
    return {fd, check(st, path, what, max_bytes)};
  } catch (...) {
    ::close(fd);
    throw;
  }
}

uint64_t check_input_file(const std::string& path, const std::string& what, uint64_t max_bytes) {
  const InputFd file = open_input_file(path, what, max_bytes);
  ::close(file.fd);
  return file.size;
}

std::string read_input_file(const std::string& path, const std::string& what, uint64_t max_bytes) {
  const InputFd file = open_input_file(path, what, max_bytes);
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{file.fd};
  std::string text;
  text.reserve(static_cast<size_t>(file.size));
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(file.fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) refuse(path, what, std::strerror(errno));
    if (n == 0) return text;
    if (text.size() + static_cast<size_t>(n) > max_bytes)
      refuse(path, what, "it grew past " + mib(max_bytes) + " while being read");
    text.append(buf, static_cast<size_t>(n));
  }
}

}  // namespace tactus
