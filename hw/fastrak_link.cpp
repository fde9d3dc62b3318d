#include "hw/fastrak_link.h"

#include <optional>

namespace tactus::hw {

namespace ft = devices::fastrak;

// The emulator a run starts, and the receiver poses the adapter feeds it.
struct FastrakLink::Emulated {
  Latest<std::array<devices::Pose, 4>> fed;
  std::array<devices::Pose, 4> now{};  // emulator thread only
  std::optional<devices::FastrakEmulator> engine;
};

FastrakLink::FastrakLink(const LineParams& line, const Setup& setup) : setup_(setup) {
  std::string path = line.port;
  if (line.emulated()) {
    devices::FastrakEmulator::Options o;
    o.stations = std::max(line.emulator.stations, setup.stations);
    auto e = std::make_shared<Emulated>();
    e->engine.emplace(o, [p = e.get()](int station, Time) {
      p->fed.take(p->now);
      return devices::TrackerReading{p->now[station - 1], ' ', false};
    });
    emu_ = e.get();
    host(e, byte_device(*e->engine), line.emulator);
    path = port();
  }
  open_port(path, line.baud);
  const auto fail = [this](const std::string& what) {
    throw DeviceError("FASTRAK on " + port() + ": " + what);
  };
  transact("c", 0, 100'000'000);
  const ft::Reply s = transact("S", 'S', 2'000'000'000);
  const auto status = ft::decode_status(s.text);
  if (!status) fail("the status record is malformed; is this a FASTRAK?");
  status_ = *status;
  for (int st = 1; st <= setup.stations; ++st) {
    parser_.set_format(st, setup.format);
    write(ft::station_state(st, true));
    write(ft::output_list(st, setup.format.items));
  }
  write(std::string(1, setup.format.binary ? ft::kBinaryOutput : ft::kAsciiOutput));
  write(std::string(1, setup.format.centimetres ? ft::kCentimetres : ft::kInches));
  // Read the list back: the device accepted it only if it answers with the same items.
  for (int st = 1; st <= setup.stations; ++st) {
    const ft::Reply r = transact(ft::output_list_query(st), 'O', 1'000'000'000);
    const auto items = ft::decode_output_list(r.text);
    if (!items || *items != setup.format.items)
      fail("station " + std::to_string(st) +
           " did not take the output list (is a receiver plugged into it?)");
  }
  if (setup.continuous) write(std::string(1, ft::kContinuousOn));
}

FastrakLink::~FastrakLink() {
  stop();
  if (setup_.continuous) write(std::string(1, ft::kContinuousOff));
}

ft::Reply FastrakLink::transact(std::string_view cmd, char reply, int64_t timeout_ns) {
  write(cmd);
  if (closed()) throw DeviceError("FASTRAK on " + port() + ": " + closed_reason());
  const int64_t deadline = monotonic_ns() + timeout_ns;
  std::vector<ft::Record> records;
  std::vector<ft::Reply> replies;
  for (;;) {
    if (!pending_.empty()) {
      parser_.feed(std::span(reinterpret_cast<const uint8_t*>(pending_.data()), pending_.size()),
                   records, replies);
      pending_.clear();
    }
    for (const ft::Reply& r : replies)
      if (r.command == reply) return r;
    replies.clear();
    const int64_t left = deadline - monotonic_ns();
    if (left <= 0 || !read_some(pending_, left)) {
      if (reply == 0) return {};
      throw DeviceError("FASTRAK on " + port() + ": no reply to '" + std::string(cmd) +
                        "' within " + format_duration(Duration{timeout_ns}) +
                        "; check power, the cable and the baud rate (rear DIP switches)");
    }
  }
}

void FastrakLink::poll() {
  if (!setup_.continuous) write(std::string(1, ft::kPoll));
}

void FastrakLink::feed(const std::array<devices::Pose, 4>& poses_T) {
  if (emu_) emu_->fed.publish(poses_T);
}

void FastrakLink::on_bytes(std::span<const uint8_t> bytes, int64_t rx_ns) {
  records_.clear();
  parser_.feed(bytes, records_);
  for (ft::Record& r : records_) latest_[r.station - 1].publish({std::move(r), rx_ns});
  corrupt_ = parser_.corrupt();
  resyncs_ = parser_.resyncs();
}

}  // namespace tactus::hw
