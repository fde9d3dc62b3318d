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

void LineLink::start() {
  if (!thread_.joinable()) thread_ = std::thread([this] { reader(); });
}

void LineLink::stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

std::string LineLink::closed_reason() const {
  std::lock_guard lock(reason_mutex_);
  return reason_;
}

bool LineLink::read_some(std::string& out, int64_t timeout_ns) {
  return serial_->read(out, timeout_ns) == ReadResult::kData;
}

void LineLink::write(std::span<const uint8_t> bytes) {
  if (closed_) return;
  try {
    serial_->write(bytes);
  } catch (const DeviceError& e) {
    std::lock_guard lock(reason_mutex_);
    if (reason_.empty()) reason_ = e.what();
    closed_ = true;
  }
}

void LineLink::write(std::string_view text) {
  write(std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

void LineLink::reader() {
  std::string buf = std::move(pending_);
  while (!stop_) {
    if (buf.empty() && serial_->read(buf, 20'000'000) == ReadResult::kClosed) {
      std::lock_guard lock(reason_mutex_);
      if (reason_.empty())
        reason_ = "the line " + port_ + " hung up (the device was disconnected or switched off)";
      closed_ = true;
      return;
    }
    if (buf.empty()) continue;
    on_bytes(std::span(reinterpret_cast<const uint8_t*>(buf.data()), buf.size()), monotonic_ns());
    buf.clear();
  }
}

}  // namespace tactus::hw
