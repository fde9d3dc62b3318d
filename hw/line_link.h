// What every device link has: the serial line (or an emulator on a pty behind it), the
// reader thread, and how the line ended.
//
// A device's link derives from LineLink and parses bytes in on_bytes(), which runs on the
// reader thread from start() on; before start() it talks synchronously with read_some().
// The derived class's destructor calls stop() first, so on_bytes() never runs on a
// half-destroyed object. An emulator and whatever its callbacks use are handed to host() to
// own: they live until the emulator's thread has stopped, even if a constructor throws.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <thread>

#include "hw/emulator_host.h"
#include "hw/serial.h"

namespace tactus::hw {

// Calls `ready` until it returns true, the line closes or timeout_ns passes (yielding for the
// first 200 us, then sleeping 20 us between calls); returns the last result. The adapters wait
// like this for a polled record.
template <class Ready>
bool wait_for(Ready ready, const class LineLink& link, int64_t timeout_ns);

class LineLink {
 public:
  virtual ~LineLink();
  LineLink(const LineLink&) = delete;
  LineLink& operator=(const LineLink&) = delete;

  const std::string& port() const { return port_; }  // the device path (a pty for an emulator)
  bool emulated() const { return host_ != nullptr; }
  EmulatorHost* emulator_host() { return host_.get(); }
  // The run's time, for an emulator the run started; nothing for real hardware.
  void feed_time(Time t) {
    if (host_) host_->feed_time(t);
  }
  void start();  // starts the reader thread (idempotent)
  bool closed() const { return closed_.load(); }
  std::string closed_reason() const;

 protected:
  LineLink() = default;
  // Serves `dev` on a new pty (fed clock) and makes that the port; `owner` keeps the emulator
  // that `dev` calls alive for as long as the host runs.
  void host(std::shared_ptr<void> owner, ByteDevice dev, const EmulatorSpec& spec);
  void open_port(const std::string& path, int baud);
  void stop();  // the reader thread
  // Synchronous phase: waits up to timeout_ns for bytes; false on timeout or a closed line.
  bool read_some(std::string& out, int64_t timeout_ns);
  void write(std::span<const uint8_t> bytes);
  void write(std::string_view text);
  // Reader thread: bytes as they arrive, with their monotonic arrival time.
  virtual void on_bytes(std::span<const uint8_t> bytes, int64_t rx_ns) = 0;
  std::string pending_;  // read in the synchronous phase, not yet parsed; handed to on_bytes

 private:
  void reader();
  std::string port_;
  std::shared_ptr<void> emulator_;      // destroyed after host_ (declared before it)
  std::unique_ptr<EmulatorHost> host_;
  std::unique_ptr<SerialPort> serial_;
  std::atomic<bool> closed_{false}, stop_{false};
  mutable std::mutex reason_mutex_;  // written once when the line ends, read on error paths
  std::string reason_;
  std::thread thread_;
};

template <class Ready>
bool wait_for(Ready ready, const LineLink& link, int64_t timeout_ns) {
  const int64_t start = monotonic_ns(), until = start + timeout_ns;
  for (;;) {
    if (ready()) return true;
    const int64_t now = monotonic_ns();
    if (link.closed() || now >= until) return false;
    // A reply over a pty or USB takes tens of microseconds: yield first, then sleep.
    if (now - start < 200'000)
      std::this_thread::yield();
    else
      std::this_thread::sleep_for(std::chrono::microseconds(20));
  }
}

}  // namespace tactus::hw
