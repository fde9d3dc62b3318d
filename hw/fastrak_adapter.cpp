#include "hw/fastrak_adapter.h"

namespace tactus::hw {

namespace ft = devices::fastrak;

FastrakAdapter::FastrakAdapter(Config& cfg)
    : Component(cfg),
      health_(this, {"health", "", "", "state, sample age, counters"}),
      fresh_("tracker '" + cfg.instance() + "'", read_policy(cfg, Duration::millis(100))) {
  const LineParams line = read_line(cfg, 9600);
  const int64_t stations =
      cfg.integer("stations", 1, "", "receivers to read (stations 1..N)", between(1, 4));
  continuous_ = cfg.choice("mode", {"poll", "continuous"}, "poll",
                           "poll ('P' per activation) or continuous") == "continuous";
  wait_ = cfg.flag("wait", true, "poll mode: wait (up to timeout) for the polled records");
  const std::string format =
      cfg.choice("format", {"binary", "ascii"}, "binary", "binary (IEEE floats) or ascii");
  const std::string units =
      cfg.choice("units", {"cm", "inches"}, "cm", "cm or inches, as the device reports");
  const std::vector<double> items =
      cfg.numbers("items", {2, 4, 11, 1}, "", "the output list (FASTRAK item numbers)");
  FastrakLink::Setup setup;
  setup.stations = static_cast<int>(stations);
  setup.continuous = continuous_;
  setup.format.binary = format == "binary";
  setup.format.centimetres = centimetres_ = units == "cm";
  setup.format.items.clear();
  for (double i : items) {
    if (i != static_cast<int>(i) || !ft::is_item(static_cast<int>(i)))
      cfg.fail("items", "item " + format_number(i) + " is not a FASTRAK output item");
    setup.format.items.push_back(static_cast<int>(i));
  }
  for (int st = 1; st <= stations; ++st) {
    const std::string n = std::to_string(st);
    poses_.push_back(std::make_unique<Input<devices::Pose>>(
        this, PortSpec{"pose" + n, "", "T", "station " + n + "'s true pose, for an emulator"},
        devices::Pose{}));
    stations_.push_back(std::make_unique<Output<devices::TrackerSample>>(
        this, PortSpec{"station" + n, "", "T", "station " + n + "'s newest record"}));
  }
  try {
    link_ = std::make_unique<FastrakLink>(line, setup);
  } catch (const DeviceError& e) {
    cfg.fail("port", e.what());
  }
  set_no_feedthrough();
}

void FastrakAdapter::initialize(Context& ctx) {
  link_->feed_time(ctx.now());
  start_ns_ = link_->now_ns();
  link_->start();
  // An emulator started by the run has not been fed the simulated hand yet: its first record
  // is asked for after the first activation has fed it (emit()).
  if (!link_->emulated()) poll();
}

void FastrakAdapter::evaluate(Context& ctx) {
  link_->feed_time(ctx.now());
  const size_t n = stations_.size();
  std::array<TrackerRecord, 4> got;  // stations 1..n, no allocation per activation
  std::array<bool, 4> fresh{};
  const auto take_all = [&] {
    bool all = true;
    for (size_t i = 0; i < n; ++i) {
      if (!fresh[i]) fresh[i] = link_->take(static_cast<int>(i) + 1, got[i]);
      all = all && fresh[i];
    }
    return all;
  };
  if (!take_all() && !continuous_ && wait_ && polled_)
    wait_for(take_all, *link_, fresh_.timeout_ns());
  bool every = true;
  int64_t oldest = INT64_MAX;
  for (size_t i = 0; i < n; ++i) {
    every = every && fresh[i];
    if (!fresh[i]) continue;
    devices::TrackerSample s = ft::to_sample(got[i].record, centimetres_);
    s.sample_time_ns = got[i].rx_ns - start_ns_;
    stations_[i]->set(s);
    oldest = std::min(oldest, got[i].rx_ns);
  }
  const bool zero = fresh_.check(every, oldest, *link_);
  devices::Health& h = fresh_.health();
  h.corrupt = link_->corrupt();
  h.resyncs = link_->resyncs();
  health_.set(h);
  if (zero)
    for (auto& s : stations_) s->set(devices::TrackerSample{});
}

void FastrakAdapter::emit(Context&) {
  if (link_->emulated()) {
    std::array<devices::Pose, 4> poses{};
    for (size_t i = 0; i < poses_.size(); ++i) poses[i] = poses_[i]->get();
    link_->feed(poses);
  }
  poll();
}

}  // namespace tactus::hw
