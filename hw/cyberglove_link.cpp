#include "hw/cyberglove_link.h"

#include <map>
#include <optional>

namespace tactus::hw {

namespace cg = devices::cyberglove;

namespace {

std::mutex links_mutex;
std::map<std::string, std::weak_ptr<CyberGloveLink>> links;

// A command as text for messages: printable bytes as they are, others as \xNN.
std::string show(const std::vector<uint8_t>& cmd) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string s = "'";
  for (uint8_t b : cmd) {
    if (b >= 0x20 && b < 0x7F) {
      s += static_cast<char>(b);
    } else {
      s += "\\x";
      s += kHex[b >> 4];
      s += kHex[b & 15];
    }
  }
  return s + "'";
}

}  // namespace

std::shared_ptr<CyberGloveLink> CyberGloveLink::open(const LineParams& line, bool reboot) {
  std::lock_guard lock(links_mutex);
  if (auto l = links[line.port].lock()) return l;
  std::shared_ptr<CyberGloveLink> l(new CyberGloveLink(line, reboot));
  l->key_ = line.port;
  links[line.port] = l;
  return l;
}

// The emulator a run starts, and the hand the adapter feeds it (kernel thread -> emulator).
struct CyberGloveLink::Emulated {
  Latest<devices::GloveReading> fed;
  devices::GloveReading now;  // emulator thread only
  std::optional<devices::CyberGloveEmulator> engine;
};

CyberGloveLink::CyberGloveLink(const LineParams& line, bool reboot) {
  std::string path = line.port;
  if (line.emulated()) {
    devices::CyberGloveEmulator::Options o;
    o.sensors = line.emulator.sensors;
    o.right_handed = line.emulator.right_handed;
    o.reboot_time = Duration::millis(20);
    o.variant = line.emulator.variants.glove;
    auto e = std::make_shared<Emulated>();
    e->now.counts.assign(static_cast<size_t>(o.sensors), 128);
    e->engine.emplace(o, [p = e.get()](Time) {
      p->fed.take(p->now);
      return p->now;
    });
    emu_ = e.get();
    host(e, byte_device(*e->engine), line.emulator);
    path = port();
  }
  open_port(path, line.baud);
  init(reboot);
}

CyberGloveLink::~CyberGloveLink() {
  stop();
  if (streaming_) write(std::vector<uint8_t>{cg::kAbort});
  std::lock_guard lock(links_mutex);
  if (auto it = links.find(key_); it != links.end() && it->second.expired()) links.erase(it);
}

cg::Frame CyberGloveLink::transact(const std::vector<uint8_t>& cmd, char query,
                                   int64_t timeout_ns) {
  if (query) parser_.expect_query(query);
  write(cmd);
  if (closed()) throw DeviceError("CyberGlove on " + port() + ": " + closed_reason());
  const int64_t deadline = monotonic_ns() + timeout_ns;
  std::vector<cg::Frame> frames;
  std::string received;  // for the message when nothing in it is understood
  for (;;) {
    if (!pending_.empty()) {
      received += pending_.substr(0, 64 - std::min<size_t>(received.size(), 64));
      parser_.feed(std::span(reinterpret_cast<const uint8_t*>(pending_.data()), pending_.size()),
                   frames);
      pending_.clear();
    }
    // A query's reply may follow the acknowledgements of commands written before it.
    for (cg::Frame& f : frames)
      if (!query || f.kind != cg::Frame::kAck) return f;
    frames.clear();
    const int64_t left = deadline - monotonic_ns();
    if (left <= 0 || !read_some(pending_, left)) {
      const std::string what = "CyberGlove on " + port() + ": ";
      if (received.empty())
        throw DeviceError(what + "no reply to " + show(cmd) + " within " +
                          format_duration(Duration{timeout_ns}) +
                          "; check that the interface unit is on, the cable and the baud rate");
      throw DeviceError(what + "the reply to " + show(cmd) + " is not one tactus understands (" +
                        show({received.begin(), received.end()}) +
                        "); the unit answers in a form docs/devices.md does not list");
    }
  }
}

void CyberGloveLink::init(bool reboot) {
  const auto fail = [this](const std::string& what) {
    throw DeviceError("CyberGlove on " + port() + ": " + what);
  };
  const auto expect_ack = [&](const std::vector<uint8_t>& cmd) {
    const cg::Frame f = transact(cmd);
    if (f.kind != cg::Frame::kAck)
      fail("command " + show(cmd) + " was not acknowledged" +
           (f.kind == cg::Frame::kError ? " (error 'e" + f.letters + "')" : ""));
  };
  const auto ask = [&](char letter) {
    const cg::Frame f = transact(cg::query(letter), letter);
    if (f.kind != cg::Frame::kQuery || f.letters != std::string(1, letter))
      fail(std::string("no valid reply to ?") + letter + " (is this a CyberGlove interface?)");
    return f.data;
  };
  if (reboot) {
    const cg::Frame f = transact({cg::kReboot}, 0, 4'000'000'000);
    if (f.kind != cg::Frame::kRebooted) fail("the reboot (^R) was not confirmed");
  }
  // Stop a stream a previous program may have left running, and drop what it sent.
  write(std::vector<uint8_t>{cg::kAbort});
  std::string junk;
  while (read_some(junk, 50'000'000)) junk.clear();
  const std::vector<uint8_t> g = ask('G');
  if (g.size() != 1 || !(g[0] & 2))
    fail("the glove is not plugged into its interface unit (?G = " +
         std::to_string(g.empty() ? 0 : g[0]) + "); plug it in and run again");
  info_.status.connected = true;
  const std::vector<uint8_t> s = ask('S');
  if (s.size() != 1 || (s[0] != 18 && s[0] != 22))
    fail("unexpected sensor count " + std::to_string(s.empty() ? 0 : s[0]) +
         " (expected 18 or 22)");
  info_.sensors = s[0];
  const std::vector<uint8_t> p = ask('P');
  info_.flags = cg::decode_flags(std::span<const uint8_t, 3>(p.data(), 3));
  const std::vector<uint8_t> k = ask('K');
  info_.hardware_mask = cg::decode_mask(std::span<const uint8_t, 3>(k.data(), 3));
  info_.version = ask('V');
  expect_ack(cg::set_mask(info_.hardware_mask));
  expect_ack(cg::set('N', static_cast<uint8_t>(info_.sensors)));
  expect_ack(cg::set('U', 1));
}

void CyberGloveLink::configure(bool timestamp, bool stream, int64_t period_ns) {
  transact(cg::set('D', timestamp ? 1 : 0));
  parser_.set_format({info_.sensors, true, timestamp});
  if (stream) {
    // Period in ticks of 1/115200 s as w1 * w2 with w1 < 65536.
    const int64_t ticks = std::max<int64_t>(1, period_ns * 115200 / 1'000'000'000);
    uint16_t w2 = 1;
    while (ticks / w2 > 65535) ++w2;
    const auto w1 = static_cast<uint16_t>(ticks / w2);
    // Units acknowledge ASCII `t` with its letter, with the command echoed, or not at all, so
    // the period is read back with ?T instead (either byte order: the sources disagree).
    const std::vector<uint8_t> t = cg::set_period(w1, w2);
    write(t);
    const cg::Frame f = transact(cg::query('T'), 'T');
    const std::vector<uint8_t> msb = {uint8_t(w1 >> 8), uint8_t(w1), uint8_t(w2 >> 8), uint8_t(w2)},
                               lsb = {msb[1], msb[0], msb[3], msb[2]};
    if (f.kind != cg::Frame::kQuery || f.letters != "T" || (f.data != msb && f.data != lsb))
      throw DeviceError("CyberGlove on " + port() + ": the sample period " + show(t) +
                        " was not taken (" +
                        (f.kind == cg::Frame::kError ? "error 'e" + f.letters + "'"
                                                     : "?T reads " + show(f.data)) +
                        ")");
    write(std::vector<uint8_t>{'S'});
    streaming_ = true;
  }
}

void CyberGloveLink::poll() {
  if (!streaming_) write(std::vector<uint8_t>{'G'});
}

void CyberGloveLink::set_actuators(const std::array<uint8_t, 6>& a) {
  write(cg::actuators_all(a));
}

void CyberGloveLink::feed(const std::vector<uint8_t>& counts) {
  if (emu_) emu_->fed.publish({counts, false});
}

void CyberGloveLink::on_bytes(std::span<const uint8_t> bytes, int64_t rx_ns) {
  frames_.clear();
  parser_.feed(bytes, frames_);
  for (cg::Frame& f : frames_) {
    const bool unplugged_record =
        f.kind == cg::Frame::kRecord && f.record.errors.find('g') != std::string::npos;
    if (f.kind == cg::Frame::kRecord && !unplugged_record) {
      unplugged_ = false;
      latest_.publish({std::move(f.record), rx_ns});
    } else if (f.kind == cg::Frame::kAck && f.letters == "A") {
      ++acks_;
    } else if (unplugged_record ||
               (f.kind == cg::Frame::kError && f.letters.find('g') != std::string::npos)) {
      unplugged_ = true;
    }
  }
  corrupt_ = parser_.corrupt();
  resyncs_ = parser_.resyncs();
}

}  // namespace tactus::hw
