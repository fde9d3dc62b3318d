// `tactus emulate` and `tactus devices probe|calibrate`: the devices outside a schedule.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <thread>

#include "components/devices/calibration.h"
#include "hw/cyberglove_link.h"
#include "hw/fastrak_link.h"
#include "models/devices/virtual_user.h"
#include "tools/tactus/commands.h"
#include "tools/tactus/pacer.h"

namespace tactus::cli {

namespace {

namespace cg = devices::cyberglove;
namespace ft = devices::fastrak;

hw::LineParams line_of(const std::string& port, int baud) {
  hw::LineParams l;
  l.port = port;
  l.baud = baud;
  return l;
}

void sleep_ms(int ms) {
  std::this_thread::sleep_for(std::chrono::milliseconds(ms));
}

// Runs until Ctrl-C, `for_s` seconds (if > 0) or the emulator hangs up (a disconnect fault).
void serve(const hw::EmulatorHost& host, double for_s) {
  const int64_t end = for_s > 0 ? hw::monotonic_ns() + static_cast<int64_t>(for_s * 1e9) : 0;
  while (!interrupted() && !host.hung_up() && (end == 0 || hw::monotonic_ns() < end)) sleep_ms(20);
  std::fprintf(stderr, "tactus emulate: stopped; %llu bytes sent (%llu corrupted, %llu dropped)\n",
               static_cast<unsigned long long>(host.bytes_sent()),
               static_cast<unsigned long long>(host.bytes_corrupted()),
               static_cast<unsigned long long>(host.bytes_dropped()));
}

void announce(const hw::EmulatorHost& host, const std::string& what) {
  std::printf("%s\n", host.path().c_str());
  std::fflush(stdout);
  std::fprintf(stderr, "tactus emulate: %s on %s; Ctrl-C stops it\n", what.c_str(),
               host.path().c_str());
}

}  // namespace

int emulate(const EmulateArgs& a) {
  install_interrupt_handler();
  hw::EmulatorSpec spec;
  try {
    spec = hw::parse_emulator_spec(a.settings);
  } catch (const std::invalid_argument& e) {
    throw SpecError(std::string("--emulator: ") + e.what());
  }
  const devices::Script script =
      a.script.empty() ? devices::Script() : devices::Script::load(a.script);
  if (a.device == "cyberglove") {
    if (spec.sensors != 18 && spec.sensors != 22)
      throw SpecError("--emulator: sensors must be 18 or 22");
    const devices::Hand hand = spec.right_handed ? devices::Hand::kRight : devices::Hand::kLeft;
    const devices::GloveCalibration cal = a.calibration.empty()
                                              ? devices::GloveCalibration(spec.sensors, hand)
                                              : devices::GloveCalibration::load(a.calibration);
    if (cal.sensors() != spec.sensors)
      throw SpecError("--calibration " + a.calibration + " is for " +
                      std::to_string(cal.sensors()) + " sensors; the emulated glove has " +
                      std::to_string(spec.sensors) + " (set sensors= in --emulator)");
    devices::CyberGloveEmulator::Options o;
    o.sensors = spec.sensors;
    o.right_handed = spec.right_handed;
    o.variant = spec.variants.glove;
    devices::CyberGloveEmulator emu(o, [&](Time t) {
      return devices::GloveReading{cal.counts(script.at(t).hand_rad), false};
    });
    hw::EmulatorHost host(hw::byte_device(emu), spec, false);
    announce(host, "CyberTouch emulator (" + std::to_string(spec.sensors) + " sensors)");
    serve(host, a.for_s);
  } else {
    devices::FastrakEmulator::Options o;
    o.stations = spec.stations.value_or(1);
    o.olist = spec.variants.olist;
    devices::FastrakEmulator emu(o, [&](int station, Time t) {
      devices::Pose p = script.at(t).wrist;
      p.p_m[1] += 0.1 * (station - 1);  // further receivers 10 cm apart along +Y
      return devices::TrackerReading{p, ' ', false};
    });
    hw::EmulatorHost host(hw::byte_device(emu), spec, false);
    announce(host, "FASTRAK emulator (" + std::to_string(o.stations) + " stations)");
    serve(host, a.for_s);
  }
  return kOk;
}

namespace {

// Bad arguments, before any byte is sent (exit 2): an unsupported rate, a port that does not
// exist or is not a terminal. A port that cannot be opened for other reasons (permissions,
// busy) is the device's problem: SerialPort's DeviceError, exit 3.
void check_line(const std::string& port, int baud) {
  if (!hw::baud_supported(baud))
    throw SpecError("--baud " + std::to_string(baud) + ": not a rate a serial port supports; use " +
                    hw::kBaudRates);
  struct stat st {};
  if (::stat(port.c_str(), &st) != 0)
    throw SpecError(port + ": " + std::strerror(errno) +
                    "; expected a serial port such as /dev/ttyUSB0 (ls /dev/tty*)");
  const int fd = S_ISCHR(st.st_mode) ? ::open(port.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK) : -1;
  const bool tty = fd >= 0 && ::isatty(fd);
  if (fd >= 0) ::close(fd);
  if (!tty && !(fd < 0 && S_ISCHR(st.st_mode)))
    throw SpecError(port + ": not a terminal device; expected a serial port such as /dev/ttyUSB0");
}

void probe_glove(const std::string& port, int baud) {
  auto link = hw::CyberGloveLink::open(line_of(port, baud), false);
  const hw::GloveInfo& i = link->info();
  const cg::Frame text = link->transact(cg::query('i'), 'i', 2'000'000'000);
  std::printf("device: CyberGlove on %s at %d Bd\n", port.c_str(), baud);
  std::printf("sensors: %d\n", i.sensors);
  std::printf("cybertouch: %s\n", i.flags.cybertouch ? "yes" : "no");
  std::printf("hand: %s\n", i.flags.right_handed ? "right" : "left");
  std::printf("hardware mask: 0x%06x\n", i.hardware_mask);
  std::printf("version:");
  for (uint8_t v : i.version) std::printf(" %d", v);
  std::printf("\ninformation: %s\n", std::string(text.data.begin(), text.data.end()).c_str());
  // Back-to-back polls for one second: the rate the line and the unit sustain.
  link->configure(false, false, 0);
  link->start();
  int records = 0;
  hw::GloveRecord r;
  const int64_t end = hw::monotonic_ns() + 1'000'000'000;
  while (hw::monotonic_ns() < end && !link->closed()) {
    link->poll();
    if (hw::wait_for([&] { return link->take(r); }, *link, 200'000'000)) ++records;
  }
  std::printf("record rate: %d records/s (polled back to back over 1 s)\n", records);
}

void probe_tracker(const std::string& port, int baud) {
  hw::FastrakLink::Setup setup;
  setup.format.binary = true;
  setup.format.items = {ft::kPosition, ft::kEuler, ft::kCrLf};
  setup.continuous = true;
  hw::FastrakLink link(line_of(port, baud), setup);
  const std::array<bool, 4> on = link.switch_on_all();
  const ft::Status& s = link.status();
  std::printf("device: FASTRAK on %s at %d Bd\n", port.c_str(), baud);
  std::printf("firmware: %s\nsystem: %s\n", s.firmware.c_str(), s.system_id.c_str());
  std::printf("stations:");
  int active = 0;
  for (int st = 0; st < 4; ++st)
    if (on[st]) {
      std::printf(" %d", st + 1);
      ++active;
    }
  std::printf("\n");
  link.start();
  hw::TrackerRecord r;
  int records = 0;
  const int64_t end = hw::monotonic_ns() + 1'000'000'000;
  while (hw::monotonic_ns() < end && !link.closed())
    if (hw::wait_for([&] { return link.take(1, r); }, link, 100'000'000)) ++records;
  std::printf("record rate: %d records/s for station 1 in continuous mode (%d active)\n", records,
              active);
}

}  // namespace

int devices_probe(const ProbeArgs& a) {
  const int baud = a.baud ? a.baud : a.type == "cyberglove" ? 115200 : 9600;
  check_line(a.port, baud);
  try {
    if (a.type == "cyberglove")
      probe_glove(a.port, baud);
    else
      probe_tracker(a.port, baud);
  } catch (const hw::DeviceError& e) {
    std::fprintf(stderr, "tactus devices probe: %s\n", e.what());
    return kFault;
  }
  return kOk;
}

int devices_calibrate(const CalibrateArgs& a) {
  check_line(a.port, a.baud);
  install_interrupt_handler();
  try {
    auto link = hw::CyberGloveLink::open(line_of(a.port, a.baud), false);
    link->configure(false, false, 0);
    link->start();
    const size_t n = static_cast<size_t>(link->info().sensors);
    std::vector<uint8_t> lo(n, 255), hi(n, 1);
    std::fprintf(stderr,
                 "tactus devices calibrate: for %g s, open the hand flat, make a fist, "
                 "spread the fingers, bend the wrist both ways\n",
                 a.seconds);
    const int64_t start = hw::monotonic_ns();
    const int64_t end = start + static_cast<int64_t>(a.seconds * 1e9);
    int64_t next_report = start + 1'000'000'000;
    hw::GloveRecord r;
    while (hw::monotonic_ns() < end && !interrupted() && !link->closed()) {
      link->poll();
      if (!hw::wait_for([&] { return link->take(r); }, *link, 200'000'000)) continue;
      for (size_t i = 0; i < n && i < r.record.values.size(); ++i) {
        lo[i] = std::min(lo[i], r.record.values[i]);
        hi[i] = std::max(hi[i], r.record.values[i]);
      }
      if (hw::monotonic_ns() >= next_report) {
        std::fprintf(stderr, "  %.0f s left\n", (end - hw::monotonic_ns()) * 1e-9);
        next_report += 1'000'000'000;
      }
    }
    if (link->closed()) throw hw::DeviceError(link->closed_reason());
    const devices::Hand hand = a.hand == "left" ? devices::Hand::kLeft : devices::Hand::kRight;
    // A sensor that never moved keeps the default map: its joint range's counts by default.
    const devices::GloveCalibration def(static_cast<int>(n), hand);
    std::string kept;
    for (size_t i = 0; i < n; ++i) {
      if (lo[i] != hi[i]) continue;
      const int s = static_cast<int>(i), joint = def.sensor_joints()[i];
      const devices::JointRange range = devices::joint_range(joint);
      const double sign = def.sign(s);
      lo[i] = def.counts(s, sign * range.min_rad);
      hi[i] = def.counts(s, sign * range.max_rad);
      if (lo[i] > hi[i]) std::swap(lo[i], hi[i]);
      kept += std::string(kept.empty() ? "" : ", ") +
              std::string(devices::kGloveJointNames[static_cast<size_t>(joint)]);
    }
    if (!kept.empty())
      std::fprintf(stderr,
                   "tactus devices calibrate: these sensors did not move and keep the "
                   "default calibration: %s\n",
                   kept.c_str());
    devices::GloveCalibration::from_range(hand, lo, hi).save(a.output);
    std::fprintf(stderr, "tactus devices calibrate: wrote %s\n", a.output.c_str());
  } catch (const hw::DeviceError& e) {
    std::fprintf(stderr, "tactus devices calibrate: %s\n", e.what());
    return kFault;
  }
  return kOk;
}

}  // namespace tactus::cli
