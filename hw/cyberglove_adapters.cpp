#include "hw/cyberglove_adapters.h"

#include <cmath>

namespace tactus::hw {

namespace cg = devices::cyberglove;

namespace {

std::shared_ptr<CyberGloveLink> open_link(Config& cfg, const LineParams& line, bool reboot) {
  try {
    return CyberGloveLink::open(line, reboot);
  } catch (const DeviceError& e) {
    cfg.fail("port", e.what());
  }
}

}  // namespace

GloveAdapter::GloveAdapter(Config& cfg)
    : Component(cfg),
      hand_rad_(this, {"hand_rad", "rad", "", "the hand an emulator started by the run reads"},
                devices::JointAngles{}),
      raw_counts_(this, {"raw_counts", "", "", "the delivered record's sensor bytes"}),
      angles_rad_(this, {"angles_rad", "rad", "", "calibrated sensor angles"}),
      status_(this, {"status", "", "", "from the record's status byte"}),
      sample_time_ns_(this,
                      {"sample_time_ns", "ns", "",
                       "arrival since start (wall clock; run time with port: emulator)"},
                      int64_t{-1}),
      health_(this, {"health", "", "", "state, sample age, counters"}),
      fresh_("glove '" + cfg.instance() + "'", read_policy(cfg, Duration::millis(100))) {
  const LineParams line = read_line(cfg, 115200);
  stream_ = cfg.choice("mode", {"poll", "stream"}, "poll",
                       "poll ('G' per activation) or stream ('S')") == "stream";
  wait_ = cfg.flag("wait", true, "poll mode: wait (up to timeout) for each polled record");
  const bool reboot = cfg.flag("reboot", false, "reboot the interface unit (^R) first");
  const bool stamps = cfg.flag("timestamps", false, "ask for the unit's time stamp (D 1)");
  const Duration period =
      cfg.duration("period", Duration::millis(10), "stream mode: the unit's sample period");
  link_ = open_link(cfg, line, reboot);
  const int sensors = link_->info().sensors;
  cal_ = std::make_unique<devices::GloveCalibration>(devices::calibration_param(
      cfg, sensors, "the glove on " + line.port,
      link_->info().flags.right_handed ? devices::Hand::kRight : devices::Hand::kLeft));
  try {
    link_->configure(stamps, stream_, period.ns);
  } catch (const DeviceError& e) {
    cfg.fail("port", e.what());
  }
  raw_counts_.value().assign(static_cast<size_t>(sensors), 1);
  angles_rad_.value() = cal_->angles(raw_counts_.value());
}

void GloveAdapter::initialize(Context& ctx) {
  link_->feed_time(ctx.now());
  start_ns_ = link_->now_ns();
  link_->start();
  // An emulator started by the run has not been fed the simulated hand yet: its first record
  // is asked for after the first activation has fed it (emit()).
  if (!link_->emulated()) poll();
}

void GloveAdapter::evaluate(Context& ctx) {
  link_->feed_time(ctx.now());
  bool fresh = link_->take(rec_);
  if (!fresh && !stream_ && wait_ && polled_)
    fresh = wait_for([&] { return link_->take(rec_) || link_->unplugged(); }, *link_,
                     fresh_.timeout_ns()) &&
            !link_->unplugged();
  const bool zero =
      fresh_.check(fresh, rec_.rx_ns, *link_,
                   link_->unplugged() ? "the glove is unplugged from its interface unit" : nullptr);
  devices::Health& h = fresh_.health();
  h.corrupt = link_->corrupt();
  h.resyncs = link_->resyncs();
  health_.set(h);
  if (fresh) {
    raw_counts_.set(rec_.record.values);
    angles_rad_.set(cal_->angles(rec_.record.values));
    status_.set(cg::decode_status(rec_.record.status.value_or(0)));
    sample_time_ns_.set(rec_.rx_ns - start_ns_);
  }
  if (link_->unplugged()) status_.value().connected = false;
  if (zero) {
    std::fill(raw_counts_.value().begin(), raw_counts_.value().end(), uint8_t{0});
    std::fill(angles_rad_.value().begin(), angles_rad_.value().end(), 0.0);
  }
}

void GloveAdapter::emit(Context&) {
  if (link_->emulated()) link_->feed(cal_->counts(hand_rad_.get()));
  poll();
}

TouchAdapter::TouchAdapter(Config& cfg)
    : Component(cfg),
      amplitude_(this, {"amplitude", "1", "", "commanded amplitude 0..1 per actuator"},
                 devices::Amplitudes{}),
      acknowledged_(this, {"acknowledged", "1", "", "the amplitudes the unit acknowledged"}),
      health_(this, {"health", "", "", "fault when a command is not acknowledged in time"}),
      fresh_("CyberTouch '" + cfg.instance() + "'", read_policy(cfg, Duration::millis(100))) {
  const LineParams line = read_line(cfg, 115200);
  link_ = open_link(cfg, line, false);
  if (!link_->info().flags.cybertouch)
    cfg.fail("port", "the glove on " + line.port +
                         " has no CyberTouch actuators (?P byte 2 bit 1 is clear); use "
                         "haptic.null or haptic.sim instead");
  set_no_feedthrough();
}

void TouchAdapter::initialize(Context& ctx) {
  link_->feed_time(ctx.now());
  link_->start();
}

void TouchAdapter::evaluate(Context& ctx) {
  link_->feed_time(ctx.now());
  const uint64_t acks = link_->acks();
  bool fresh = false;
  for (; acks_seen_ < acks && !unacked_.empty(); ++acks_seen_) {
    for (int i = 0; i < devices::kActuators; ++i)
      acknowledged_.value()[i] = unacked_.front().first[i] / 255.0;
    unacked_.pop_front();
    fresh = true;
  }
  acks_seen_ = acks;
  const int64_t now = link_->now_ns();
  // Nothing outstanding counts as fresh: the device owes us nothing.
  const bool owed = !unacked_.empty();
  const bool zero = fresh_.check(fresh || !owed, owed ? unacked_.front().second : now, *link_);
  health_.set(fresh_.health());
  if (zero) acknowledged_.value().fill(0);
}

void TouchAdapter::emit(Context&) {
  std::array<uint8_t, 6> bytes{};
  for (int i = 0; i < devices::kActuators; ++i)
    bytes[i] = static_cast<uint8_t>(std::lround(std::clamp(amplitude_.get()[i], 0.0, 1.0) * 255));
  if (sent_ && *sent_ == bytes) return;
  link_->set_actuators(bytes);
  sent_ = bytes;
  unacked_.push_back({bytes, link_->now_ns()});
}

}  // namespace tactus::hw
