#include "tests/support/probes.h"

namespace tactus::test {
namespace {
std::string fmt(const char* phase, const std::string& who, Time t, double v) {
  return std::string(phase) + " " + who + " " + std::to_string(t.ns) + " " + format_number(v);
}
}  // namespace

std::vector<std::string>& probe_log() {
  static std::vector<std::string> log;
  return log;
}

Counter::Counter(Config& cfg)
    : Component(cfg),
      k_(this, {"k", "", "", "activation index"}),
      t_ns_(this, {"t_ns", "ns", "", "activation time"}) {
  set_no_feedthrough();
}

void Counter::evaluate(Context& ctx) {
  k_.set(ctx.activation());
  t_ns_.set(ctx.now().ns);
}

Echo::Echo(Config& cfg)
    : Component(cfg),
      feedthrough_(cfg.flag("feedthrough", true, "y = u now (true) or u of the last activation")),
      u_(this,
         {"u", cfg.text("unit", "V", "unit of u and y"), cfg.text("frame", "", "frame"), "input"},
         0.0),
      y_(this, {"y", u_.spec().unit, u_.spec().frame, "echo of u"}) {
  if (!feedthrough_) set_no_feedthrough();
}

void Echo::evaluate(Context& ctx) {
  y_.set(feedthrough_ ? u_.get() : held_.get());
  probe_log().push_back(fmt("eval", name(), ctx.now(), y_.get()));
}

void Echo::update(Context& ctx) {
  held_.next() = u_.get();
  probe_log().push_back(fmt("update", name(), ctx.now(), u_.get()));
}

void Echo::emit(Context& ctx) {
  // After the commit, the committed value equals what evaluate produced.
  const double committed = *static_cast<const double*>(y_.committed());
  probe_log().push_back(fmt("emit", name(), ctx.now(), committed));
  probe_log().push_back(fmt("held", name(), ctx.now(), held_.get()));
}

Watch::Watch(Config& cfg) : Component(cfg), u_(this, {"u", "V", "", "watched value"}) {
  set_observer();
}

void Watch::evaluate(Context& ctx) {
  probe_log().push_back(fmt("observe", name(), ctx.now(), u_.get()));
}

Mover::Mover(Config& cfg)
    : Component(cfg),
      x0_m_(cfg.number("x0_m", 0.0, "m", "start x")),
      z_m_(cfg.number("z_m", 0.0, "m", "height")),
      vx_m_s_(cfg.number("vx_m_s", 1.0, "m/s", "speed along x")),
      pose_(this,
            {"pose", cfg.text("unit", "", "the pose's unit (a record's: only \"\" elaborates)"),
             "W", "moving pose"}) {}

void Mover::evaluate(Context& ctx) {
  physics::BodyState s;
  s.p_m = {x0_m_ + vx_m_s_ * ctx.now().to_seconds(), 0, z_m_};
  s.v_m_s = {vx_m_s_, 0, 0};
  pose_.set(s);
}

Pairs::Pairs(Config& cfg)
    : Component(cfg),
      a_(static_cast<int32_t>(cfg.integer("a", 0, "", "first body index"))),
      b_(static_cast<int32_t>(cfg.integer("b", 1, "", "second body index"))),
      from_(cfg.duration("from", Duration{}, "when the pair stops colliding")),
      pairs_(this, {"pairs", "", "", "pairs that do not collide"}) {}

void Pairs::evaluate(Context& ctx) {
  pairs_.value().pairs.clear();
  if (ctx.now().ns >= from_.ns) pairs_.value().pairs.push_back({a_, b_});
}

void register_probes(Registry& reg) {
  reg.add<Pairs>("test.pairs", "tests/support/probes.h",
                 "one body pair that stops colliding at a time");
  reg.add<Mover>("test.mover", "tests/support/probes.h", "a pose moving along x at constant speed");
  reg.add<Counter>("test.counter", "tests/support/probes.h", "activation index and time");
  reg.add<Echo>("test.echo", "tests/support/probes.h",
                "echo with switchable feedthrough; logs its phases");
  reg.add<Watch>("test.watch", "tests/support/probes.h", "observer that logs its input");
}

}  // namespace tactus::test
