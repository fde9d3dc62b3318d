#include "hw/line_link.h"

namespace tactus::hw {

LineLink::~LineLink() {
  stop();
}

void LineLink::host(std::shared_ptr<void> owner, ByteDevice dev, const EmulatorSpec& spec) {
  emulator_ = std::move(owner);
  host_ = std::make_unique<EmulatorHost>(std::move(dev), spec, true);
  port_ = host_->path();
}

void LineLink::open_port(const std::string& path, int baud) {
  serial_ = std::make_unique<SerialPort>(path, baud);
  port_ = path;
}

void LineLink::feed_time(Time t) {
  if (!host_) return;
  fed_ns_.store(t.ns, std::memory_order_release);
  step();
}

void LineLink::start() {
  if (thread_.joinable()) return;
  if (!pending_.empty()) {
    on_bytes(std::span(reinterpret_cast<const uint8_t*>(pending_.data()), pending_.size()),
             now_ns());
    pending_.clear();
  }
  thread_ = std::thread([this] { reader(); });
}

void LineLink::stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

std::string LineLink::closed_reason() const {
  std::lock_guard lock(mutex_);
  return reason_;
}

void LineLink::end(const std::string& why) {
  {
    std::lock_guard lock(mutex_);
    if (reason_.empty()) reason_ = why;
    closed_ = true;
  }
  changed_.notify_all();
}

void LineLink::received(size_t n) {
  {
    std::lock_guard lock(mutex_);
    received_ += n;
  }
  changed_.notify_all();
}

bool LineLink::read_some(std::string& out, int64_t timeout_ns) {
  const size_t before = out.size();
  const bool data = serial_->read(out, timeout_ns) == ReadResult::kData;
  received(out.size() - before);
  return data;
}

void LineLink::write(std::span<const uint8_t> bytes) {
  if (closed_) return;
  try {
    serial_->write(bytes);
  } catch (const DeviceError& e) {
    end(e.what());
    return;
  }
  written_ += bytes.size();
  if (host_) step();
}

void LineLink::write(std::string_view text) {
  write(std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

void LineLink::step() {
  if (closed_) return;
  // Before start() (the init sequence) and after stop(), the caller reads the answer itself.
  const bool sync = !thread_.joinable();
  try {
    host_->step(Time{fed_ns_.load(std::memory_order_relaxed)}, written_, sync);
  } catch (const DeviceError& e) {
    end(e.what());
    return;
  }
  if (sync) return;
  std::unique_lock lock(mutex_);
  const bool answered = changed_.wait_for(lock, std::chrono::nanoseconds(kStepDeadline_ns), [&] {
    return closed_ || (!host_->hung_up() && received_ >= host_->bytes_sent());
  });
  lock.unlock();
  if (!answered)
    end("the emulator's bytes did not reach " + port_ + " within " +
        format_duration(Duration{kStepDeadline_ns}));
}

void LineLink::reader() {
  std::string buf;
  while (!stop_) {
    buf.clear();
    if (serial_->read(buf, 20'000'000) == ReadResult::kClosed) {
      end("the line " + port_ + " hung up (the device was disconnected or switched off)");
      return;
    }
    if (buf.empty()) continue;
    on_bytes(std::span(reinterpret_cast<const uint8_t*>(buf.data()), buf.size()), now_ns());
    received(buf.size());
  }
}

}  // namespace tactus::hw
