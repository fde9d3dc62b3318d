#include "hw/emulator_host.h"

#include <deque>
#include <random>
#include <stdexcept>

namespace tactus::hw {

EmulatorSpec parse_emulator_spec(std::string_view spec) {
  EmulatorSpec f;
  std::string s(spec);
  for (char& c : s)
    if (c == ',') c = ' ';
  size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && s[i] == ' ') ++i;
    if (i == s.size()) break;
    const size_t end = std::min(s.find(' ', i), s.size());
    const std::string word = s.substr(i, end - i);
    i = end;
    const auto eq = word.find('=');
    const std::string key = word.substr(0, eq),
                      value = eq == std::string::npos ? "" : word.substr(eq + 1);
    const auto bad = [&](const std::string& what) {
      return std::invalid_argument(
          "fault '" + word + "': " + what +
          "; the settings are sensors=N hand=H stations=N corrupt=P drop=P latency=D silent_at=T "
          "unplug_at=T disconnect_at=T seed=N " +
          std::string(devices::kVariantWords));
    };
    if (value.empty()) throw bad("expected key=value");
    try {
      if (key == "corrupt" || key == "drop") {
        size_t used = 0;
        const double p = std::stod(value, &used);
        if (used != value.size() || !(p >= 0 && p <= 1)) throw bad("expected a probability 0..1");
        (key == "corrupt" ? f.corrupt : f.drop) = p;
      } else if (key == "latency") {
        f.latency = parse_duration(value);
      } else if (key == "silent_at" || key == "unplug_at" || key == "disconnect_at") {
        const Time t{parse_duration(value).ns};
        (key == "silent_at" ? f.silent_at : key == "unplug_at" ? f.unplug_at : f.disconnect_at) = t;
      } else if (key == "sensors" || key == "stations") {
        size_t used = 0;
        const int n = std::stoi(value, &used);
        if (used != value.size()) throw bad("expected an integer");
        if (key == "sensors")
          f.sensors = n;
        else
          f.stations = n;
      } else if (key == "hand") {
        if (value != "right" && value != "left") throw bad("expected right or left");
        f.right_handed = value == "right";
      } else if (key == "seed") {
        size_t used = 0;
        f.seed = std::stoull(value, &used);
        if (used != value.size()) throw bad("expected a non-negative integer");
      } else if (!devices::apply_variant(key, value, f.variants)) {
        throw bad("unknown fault '" + key + "'");
      }
    } catch (const std::invalid_argument& e) {
      if (std::string_view(e.what()).starts_with("fault '")) throw;
      throw bad(e.what());
    } catch (const std::out_of_range&) {
      throw bad("value out of range");
    }
  }
  return f;
}

EmulatorHost::EmulatorHost(ByteDevice dev, EmulatorSpec spec, bool fed_clock)
    : dev_(std::move(dev)),
      spec_(spec),
      fed_clock_(fed_clock),
      start_ns_(monotonic_ns()),
      thread_([this] { loop(); }) {}

EmulatorHost::~EmulatorHost() {
  stop_ = true;
  thread_.join();
}

Time EmulatorHost::now() const {
  return Time{fed_clock_ ? fed_ns_.load(std::memory_order_acquire) : monotonic_ns() - start_ns_};
}

void EmulatorHost::loop() {
  std::mt19937_64 rng(spec_.seed);
  std::uniform_real_distribution<double> u01(0, 1);
  struct Pending {
    int64_t due_ns;  // monotonic: latency is the cable's, in wall-clock time
    uint8_t byte;
  };
  std::deque<Pending> outq;
  std::vector<uint8_t> out;
  std::string in;
  bool unplugged = false;
  while (!stop_) {
    const Time t = now();
    if (spec_.disconnect_at && t >= *spec_.disconnect_at) {
      pty_.hang_up();
      hung_up_ = true;
      return;
    }
    if (spec_.unplug_at && !unplugged && t >= *spec_.unplug_at && dev_.set_plugged) {
      dev_.set_plugged(false);
      unplugged = true;
    }
    // Wait for host bytes at most until the next thing due (and 1 ms, to follow a fed clock).
    int64_t wait_ns = 1'000'000;
    if (!outq.empty()) wait_ns = std::min(wait_ns, outq.front().due_ns - monotonic_ns());
    if (!fed_clock_) wait_ns = std::min(wait_ns, dev_.next_due().ns - t.ns);
    in.clear();
    // The host keeps the slave open itself, so the master never reads as closed.
    read_fd(pty_.master(), in, std::max<int64_t>(wait_ns, 0), 4096);
    const Time t2 = now();
    out.clear();
    if (!in.empty())
      dev_.receive(std::span(reinterpret_cast<const uint8_t*>(in.data()), in.size()), t2, out);
    dev_.advance(t2, out);
    const bool silent = spec_.silent_at && t2 >= *spec_.silent_at;
    for (uint8_t b : out) {
      if (silent) continue;
      if (spec_.drop > 0 && u01(rng) < spec_.drop) {
        ++dropped_;
        continue;
      }
      if (spec_.corrupt > 0 && u01(rng) < spec_.corrupt) {
        b = static_cast<uint8_t>(rng());
        ++corrupted_;
      }
      outq.push_back({monotonic_ns() + spec_.latency.ns, b});
    }
    std::vector<uint8_t> ready;
    while (!outq.empty() && outq.front().due_ns <= monotonic_ns()) {
      ready.push_back(outq.front().byte);
      outq.pop_front();
    }
    if (!ready.empty() && write_fd(pty_.master(), ready)) sent_ += ready.size();
  }
}

}  // namespace tactus::hw
