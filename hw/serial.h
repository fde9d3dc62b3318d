// POSIX serial lines and pseudo-terminals.
//
// Both devices are 8N1 with no flow control, and both binary protocols carry every byte value
// (0x03, 0x11, 0x13, 0x0D...), so the line is made fully raw: cfmakeraw(), CLOCAL | CREAD, no
// IXON/IXOFF/CRTSCTS. Reads wait with poll() up to a timeout and return what has arrived.
//
// A Pty is the emulator's end of a pseudo-terminal (posix_openpt): the master, plus the slave
// held open and made raw, so nothing is echoed or translated before a host opens it. A host
// opens `slave_path()` like any serial port.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "components/kernel/error.h"

namespace tactus::hw {

// A device or line problem; the message says what happened and what to do.
class DeviceError : public RunError {
 public:
  using RunError::RunError;
};

// A file descriptor closed on destruction.
class Fd {
 public:
  Fd() = default;
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() { reset(); }
  Fd(Fd&& o) noexcept : fd_(o.release()) {}
  Fd& operator=(Fd&& o) noexcept;
  int get() const { return fd_; }
  int release();
  void reset();
  explicit operator bool() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

// The outcome of waiting for bytes.
enum class ReadResult { kData, kTimeout, kClosed };

// The standard rates SerialPort accepts, and their list for messages.
bool baud_supported(int baud);
inline constexpr const char* kBaudRates =
    "1200, 2400, 4800, 9600, 19200, 38400, 57600, 115200 or 230400";

class SerialPort {
 public:
  // Opens `path` raw 8N1 at `baud` (one of the standard rates 1200..230400). Throws DeviceError
  // naming the path and the fix: no such port, permission denied (the dialout group), busy,
  // or an unsupported baud rate.
  SerialPort(std::string path, int baud);
  const std::string& path() const { return path_; }
  // Writes every byte; throws DeviceError if the line is gone.
  void write(std::span<const uint8_t> bytes);
  void write(std::string_view text);
  // Waits up to timeout_ns for bytes and appends what has arrived (at most `max`) to `out`.
  ReadResult read(std::string& out, int64_t timeout_ns, size_t max = 4096);
  // Discards bytes received but not read.
  void flush_input();
  int fd() const { return fd_.get(); }

 private:
  std::string path_;
  Fd fd_;
};

class Pty {
 public:
  Pty();  // throws DeviceError
  const std::string& slave_path() const { return slave_path_; }
  int master() const { return master_.get(); }
  // Closes both ends: a host reading the slave sees the line hang up.
  void hang_up();

 private:
  Fd master_, slave_;
  std::string slave_path_;
};

// Appends what is readable on `fd` within timeout_ns to `out` (shared by ports and ptys).
ReadResult read_fd(int fd, std::string& out, int64_t timeout_ns, size_t max);
// Writes every byte to `fd`; false if the other end is gone.
bool write_fd(int fd, std::span<const uint8_t> bytes);

// Monotonic nanoseconds (CLOCK_MONOTONIC): device sample times and timeouts only. hw/ is the
// one place, with the real-time pacer, where tactus reads a clock.
int64_t monotonic_ns();

}  // namespace tactus::hw
