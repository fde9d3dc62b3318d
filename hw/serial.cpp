#include "hw/serial.h"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <ctime>

namespace tactus::hw {

Fd& Fd::operator=(Fd&& o) noexcept {
  if (this != &o) {
    reset();
    fd_ = o.release();
  }
  return *this;
}

int Fd::release() {
  const int fd = fd_;
  fd_ = -1;
  return fd;
}

void Fd::reset() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

namespace {

speed_t speed_of(int baud) {
  switch (baud) {
    case 1200:
      return B1200;
    case 2400:
      return B2400;
    case 4800:
      return B4800;
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    default:
      return 0;
  }
}

void make_raw(int fd, speed_t speed, const std::string& what) {
  termios t{};
  if (tcgetattr(fd, &t) != 0)
    throw DeviceError(what + " is not a serial line (" + std::strerror(errno) + ")");
  cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cflag &= ~(CSTOPB | PARENB | CRTSCTS);
  t.c_iflag &= ~(IXON | IXOFF | IXANY);
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  if (speed != 0) {
    cfsetispeed(&t, speed);
    cfsetospeed(&t, speed);
  }
  if (tcsetattr(fd, TCSANOW, &t) != 0)
    throw DeviceError("cannot configure " + what + " as raw 8N1 (" + std::strerror(errno) + ")");
}

}  // namespace

bool baud_supported(int baud) {
  return speed_of(baud) != 0;
}

ReadResult read_fd(int fd, std::string& out, int64_t timeout_ns, size_t max) {
  pollfd p{fd, POLLIN, 0};
  const int ms = static_cast<int>((timeout_ns + 999'999) / 1'000'000);
  const int n = ::poll(&p, 1, ms);
  if (n < 0) return errno == EINTR ? ReadResult::kTimeout : ReadResult::kClosed;
  if (n == 0) return ReadResult::kTimeout;
  if (p.revents & POLLIN) {
    char buf[4096];
    const ssize_t got = ::read(fd, buf, std::min(max, sizeof buf));
    if (got > 0) {
      out.append(buf, static_cast<size_t>(got));
      return ReadResult::kData;
    }
    if (got < 0 && (errno == EAGAIN || errno == EINTR)) return ReadResult::kTimeout;
    return ReadResult::kClosed;
  }
  return (p.revents & (POLLHUP | POLLERR | POLLNVAL)) ? ReadResult::kClosed : ReadResult::kTimeout;
}

bool write_fd(int fd, std::span<const uint8_t> bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<size_t>(n);
    } else if (n < 0 && (errno == EAGAIN || errno == EINTR)) {
      pollfd p{fd, POLLOUT, 0};
      if (::poll(&p, 1, 100) < 0 && errno != EINTR) return false;
    } else {
      return false;
    }
  }
  return true;
}

SerialPort::SerialPort(std::string path, int baud) : path_(std::move(path)) {
  const speed_t speed = speed_of(baud);
  if (speed == 0)
    throw DeviceError("baud rate " + std::to_string(baud) + " for " + path_ +
                      " is not supported; use " + kBaudRates);
  const int fd = ::open(path_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    const int e = errno;
    if (e == ENOENT)
      throw DeviceError("no serial port " + path_ +
                        ": is the device plugged in and powered? USB adapters appear as "
                        "/dev/ttyUSB0 or /dev/ttyACM0 (ls /dev/tty*)");
    if (e == EACCES)
      throw DeviceError("permission denied opening " + path_ +
                        ": add yourself to the port's group (sudo usermod -aG dialout $USER) "
                        "and log in again");
    throw DeviceError("cannot open " + path_ + ": " + std::strerror(e));
  }
  fd_ = Fd(fd);
  make_raw(fd, speed, path_);
  flush_input();
}

void SerialPort::write(std::span<const uint8_t> bytes) {
  if (!write_fd(fd_.get(), bytes))
    throw DeviceError("writing to " + path_ + " failed: the device is disconnected (" +
                      std::strerror(errno) + ")");
}

void SerialPort::write(std::string_view text) {
  write(std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

ReadResult SerialPort::read(std::string& out, int64_t timeout_ns, size_t max) {
  return read_fd(fd_.get(), out, timeout_ns, max);
}

void SerialPort::flush_input() {
  tcflush(fd_.get(), TCIFLUSH);
}

Pty::Pty() {
  const int m = posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (m < 0) throw DeviceError(std::string("posix_openpt failed: ") + std::strerror(errno));
  master_ = Fd(m);
  if (grantpt(m) != 0 || unlockpt(m) != 0)
    throw DeviceError(std::string("cannot unlock the pseudo-terminal: ") + std::strerror(errno));
  char name[256];
  if (ptsname_r(m, name, sizeof name) != 0)
    throw DeviceError(std::string("ptsname failed: ") + std::strerror(errno));
  slave_path_ = name;
  const int s = ::open(name, O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (s < 0) throw DeviceError("cannot open " + slave_path_ + ": " + std::strerror(errno));
  slave_ = Fd(s);
  make_raw(s, 0, slave_path_);
  make_raw(m, 0, "the pseudo-terminal master");
  const int flags = fcntl(m, F_GETFL);
  fcntl(m, F_SETFL, flags | O_NONBLOCK);
}

void Pty::hang_up() {
  slave_.reset();
  master_.reset();
}

int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return int64_t{ts.tv_sec} * 1'000'000'000 + ts.tv_nsec;
}

}  // namespace tactus::hw
