// What every device link has: the serial line (or an emulator on a pty behind it), the
// reader thread, and how the line ended.
//
// A device's link derives from LineLink and parses bytes in on_bytes(), which runs on the
// reader thread from start() on; before start() it talks synchronously with read_some().
// The derived class's destructor calls stop() first, so on_bytes() never runs on a
// half-destroyed object. An emulator and whatever its callbacks use are handed to host() to
// own: they live as long as the emulator, even if a constructor throws.
//
// The link's clock (now_ns(): arrival times, timeouts) is the monotonic clock for a real
// device. For an emulator the run started it is the run's time as last fed, and the link
// steps the emulator itself: every write() and feed_time() hands the emulator what was written
// and the time, and returns once the reader thread has parsed everything the emulator sent in
// answer (event-driven, with kStepDeadline_ns only as the failure bound). So at the next
// activation a polled record is there, or the emulator has not sent it (lost, late by its
// latency, a silent device), and a run against emulators gives the same samples, health and
// digest however loaded the machine is.
#pragma once

#include <atomic>
#include <condition_variable>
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
// like this for a polled record. With an emulator the run started, whatever it sent is already
// there (see above): `ready` is asked once.
template <class Ready>
bool wait_for(Ready ready, const class LineLink& link, int64_t timeout_ns);

class LineLink {
 public:
  virtual ~LineLink();
  LineLink(const LineLink&) = delete;
  LineLink& operator=(const LineLink&) = delete;

  const std::string& port() const { return port_; }  // the device path (a pty for an emulator)
  bool emulated() const { return host_ != nullptr; }
  // Nanoseconds on the link's clock: monotonic, or for an emulator the run's time as fed.
  int64_t now_ns() const {
    return host_ ? fed_ns_.load(std::memory_order_acquire) : monotonic_ns();
  }
  // The run's time, for an emulator the run started (it is stepped to t); nothing for real
  // hardware.
  void feed_time(Time t);
  void start();  // parses what the synchronous phase left, starts the reader thread (idempotent)
  bool closed() const { return closed_.load(); }
  std::string closed_reason() const;

 protected:
  LineLink() = default;
  // Serves `dev` on a new pty (stepped by this link) and makes that the port; `owner` keeps
  // the emulator that `dev` calls alive for as long as the host.
  void host(std::shared_ptr<void> owner, ByteDevice dev, const EmulatorSpec& spec);
  void open_port(const std::string& path, int baud);
  void stop();  // the reader thread
  // Synchronous phase: waits up to timeout_ns for bytes; false on timeout or a closed line.
  bool read_some(std::string& out, int64_t timeout_ns);
  void write(std::span<const uint8_t> bytes);
  void write(std::string_view text);
  // Reader thread: bytes as they arrive, with their arrival time on the link's clock.
  virtual void on_bytes(std::span<const uint8_t> bytes, int64_t rx_ns) = 0;
  std::string pending_;  // read in the synchronous phase, not yet parsed; handed to on_bytes

 private:
  void reader();
  void step();                       // an emulator: hand it what was written, await its answer
  void end(const std::string& why);  // the line is closed, for the first reason given
  void received(size_t n);           // n more bytes parsed (or read synchronously)
  std::string port_;
  std::shared_ptr<void> emulator_;  // destroyed after host_ (declared before it)
  std::unique_ptr<EmulatorHost> host_;
  std::unique_ptr<SerialPort> serial_;
  std::atomic<bool> closed_{false}, stop_{false};
  std::atomic<int64_t> fed_ns_{0};
  uint64_t written_ = 0;             // bytes written to the line (kernel thread)
  mutable std::mutex mutex_;         // guards reason_ and received_, with changed_
  std::condition_variable changed_;  // more bytes parsed, or the line closed
  std::string reason_;               // written once when the line ends
  uint64_t received_ = 0;
  std::thread thread_;
};

template <class Ready>
bool wait_for(Ready ready, const LineLink& link, int64_t timeout_ns) {
  if (link.emulated()) return ready();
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
