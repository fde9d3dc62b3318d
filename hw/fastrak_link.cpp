#include "hw/fastrak_link.h"

#include <algorithm>
#include <optional>

namespace tactus::hw {

namespace ft = devices::fastrak;

namespace {

// A reply for messages: CR and LF left out, other control bytes as '?'.
std::string printable(std::string_view text) {
  std::string s;
  for (char c : text)
    if (c != '\r' && c != '\n') s += c >= 0x20 && c < 0x7F ? c : '?';
  return s;
}

std::string item_list(const std::vector<int>& items) {
  std::string s;
  for (int i : items) s += (s.empty() ? "" : ",") + std::to_string(i);
  return s;
}

std::string states_text(const std::array<bool, 4>& on) {
  std::string s;
  for (bool b : on) s += b ? '1' : '0';
  return s;
}

}  // namespace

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
    o.stations = line.emulator.stations.value_or(setup.stations);
    o.olist = line.emulator.variants.olist;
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
  // Stations 1..stations on, the others off: a receiver nobody reads would send records the
  // parser has no format for.
  for (int st = 1; st <= ft::kMaxStations; ++st) {
    write(ft::station_state(st, st <= setup.stations));
    if (st > setup.stations) continue;
    parser_.set_format(st, setup.format);
    write(ft::output_list(st, setup.format.items));
  }
  write(std::string(1, setup.format.binary ? ft::kBinaryOutput : ft::kAsciiOutput));
  write(std::string(1, setup.format.centimetres ? ft::kCentimetres : ft::kInches));
  // A station stays off without a receiver (the manual: stations are on where one is plugged in).
  const std::array<bool, 4> on = station_states();
  for (int st = 1; st <= setup.stations; ++st)
    if (!on[st - 1])
      fail("station " + std::to_string(st) + " is off (l1 reads " + states_text(on) +
           "): no receiver is plugged into it; plug one in or read fewer `stations`");
  // Read the list back: the device took it only if it answers with the same items. Trackers
  // write the items in 2- or 3-character fields or as tokens (decode_output_list).
  for (int st = 1; st <= setup.stations; ++st) {
    const ft::Reply r = transact(ft::output_list_query(st), 'O', 1'000'000'000);
    const auto readings = ft::decode_output_list(r.text);
    if (std::find(readings.begin(), readings.end(), setup.format.items) == readings.end())
      fail("station " + std::to_string(st) + " reads its output list back as '" +
           printable(r.text) + "', not the list sent (" + item_list(setup.format.items) +
           "); the tracker did not take it: check `items` against the items it supports");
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

std::array<bool, 4> FastrakLink::station_states() {
  const ft::Reply r = transact(ft::station_query(1), 'l', 1'000'000'000);
  const auto on = ft::decode_station_states(r.text);
  if (!on)
    throw DeviceError("FASTRAK on " + port() + ": the station states '" + printable(r.text) +
                      "' are malformed (expected 2, the station, l, four 0/1, CR LF)");
  return *on;
}

std::array<bool, 4> FastrakLink::switch_on_all() {
  for (int st = 1; st <= ft::kMaxStations; ++st) write(ft::station_state(st, true));
  return station_states();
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
