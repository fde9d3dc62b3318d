// Components that exist only to observe the kernel's semantics in tests.
#pragma once

#include <string>
#include <vector>

#include "components/kernel/component.h"
#include "components/kernel/registry.h"
#include "components/physics/types.h"

namespace tactus::test {

// Every probe call appends "phase instance t_ns [values]" here; tests read and clear it.
std::vector<std::string>& probe_log();

// test.counter — out k (i64): the activation index; out t_ns (i64): the activation time.
class Counter final : public Component {
 public:
  explicit Counter(Config& cfg);
  void evaluate(Context& ctx) override;

 private:
  Output<int64_t> k_, t_ns_;
};

// test.echo — in u (f64, unit param), out y (f64): y = u (feedthrough: true) or the u of the
// previous activation (feedthrough: false), which it keeps as declared state `held`. Logs
// "eval" (y), "update" (u), "emit" (the committed y) and "held" (the committed state, in emit).
class Echo final : public Component {
 public:
  explicit Echo(Config& cfg);
  void evaluate(Context& ctx) override;
  void update(Context& ctx) override;
  void emit(Context& ctx) override;

 private:
  bool feedthrough_;
  Input<double> u_;
  Output<double> y_;
  State<double> held_{this, "held", "u at the last activation"};
};

// test.watch — an observer that logs "observe instance t value" of its f64 input.
class Watch final : public Component {
 public:
  explicit Watch(Config& cfg);
  void evaluate(Context& ctx) override;

 private:
  Input<double> u_;
};

// test.mover — out pose (physics.BodyState, unit "SI", frame W): moves along +x from
// (x0_m, 0, z_m) at vx_m_s, identity orientation: a kinematic target that changes with time.
class Mover final : public Component {
 public:
  explicit Mover(Config& cfg);
  void evaluate(Context& ctx) override;

 private:
  double x0_m_, z_m_, vx_m_s_;
  Output<physics::BodyState> pose_;
};

// test.pairs — out pairs (physics.BodyPairs): [[a, b]] from time `from`, none before.
class Pairs final : public Component {
 public:
  explicit Pairs(Config& cfg);
  void evaluate(Context& ctx) override;

 private:
  int32_t a_, b_;
  Duration from_;
  Output<physics::BodyPairs> pairs_;
};

void register_probes(Registry& reg);

}  // namespace tactus::test
