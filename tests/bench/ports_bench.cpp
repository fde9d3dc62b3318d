// Port costs: Input<double>::get(), Output<double>::set() and OutputBase::commit().
//
// A bench-only component owns eight inputs and eight outputs as members, the way real
// components do; input i is bound to output i's `next` buffer exactly as elaboration binds a
// direct connection (InputBase::bind(OutputBase::next())). A delayed connection binds to
// `committed` instead; the read is the same pointer dereference.
//
// Counter time_per_op: CPU time per single port operation (read, write, or write + commit).
#include <benchmark/benchmark.h>

#include "components/kernel/component.h"
#include "components/kernel/registry.h"

namespace tactus {
namespace {

class Ports final : public Component {
 public:
  explicit Ports(Config& cfg)
      : Component(cfg),
        y0(this, {"y0", "V", "", ""}, 0.5),
        y1(this, {"y1", "V", "", ""}, 1.5),
        y2(this, {"y2", "V", "", ""}, 2.5),
        y3(this, {"y3", "V", "", ""}, 3.5),
        y4(this, {"y4", "V", "", ""}, 4.5),
        y5(this, {"y5", "V", "", ""}, 5.5),
        y6(this, {"y6", "V", "", ""}, 6.5),
        y7(this, {"y7", "V", "", ""}, 7.5),
        u0(this, {"u0", "V", "", ""}),
        u1(this, {"u1", "V", "", ""}),
        u2(this, {"u2", "V", "", ""}),
        u3(this, {"u3", "V", "", ""}),
        u4(this, {"u4", "V", "", ""}),
        u5(this, {"u5", "V", "", ""}),
        u6(this, {"u6", "V", "", ""}),
        u7(this, {"u7", "V", "", ""}) {
    // Ports register in declaration order, so input i pairs with output i.
    for (size_t i = 0; i < inputs().size(); ++i) inputs()[i]->bind(outputs()[i]->next());
  }
  Output<double> y0, y1, y2, y3, y4, y5, y6, y7;
  Input<double> u0, u1, u2, u3, u4, u5, u6, u7;
};

struct Fixture {
  Registry reg;
  Config cfg{"ports", 0, nullptr, SourceLoc{"bench"}, "", reg};
  Ports c{cfg};
};

constexpr int kPorts = 8;

void per_op(benchmark::State& state, int ops_per_iter) {
  using C = benchmark::Counter;
  const auto ops = static_cast<double>(state.iterations()) * ops_per_iter;
  state.SetItemsProcessed(static_cast<int64_t>(ops));
  state.counters["time_per_op"] = C(ops, C::kIsRate | C::kInvert);
}

// Keeps a double live in an SSE register, so its load cannot be skipped. (With GCC 12,
// benchmark::DoNotOptimize(v) on `double v = in.get()` picks the "m" alternative and hands the
// asm the source's own address: the loop then loads only the bound pointer, never the value.)
inline void keep(double& v) {
#if defined(__x86_64__) && defined(__GNUC__)
  asm volatile("" : "+x"(v) : : "memory");
#else
  benchmark::DoNotOptimize(v);
#endif
}

// (b) One read = load the bound pointer, then the value. The memory clobber in keep() forces
// both loads on every read; the eight reads are independent, so this is throughput.
void BM_PortRead(benchmark::State& state) {
  Fixture f;
  Ports& c = f.c;
  for (auto _ : state) {
    double v0 = c.u0.get();
    keep(v0);
    double v1 = c.u1.get();
    keep(v1);
    double v2 = c.u2.get();
    keep(v2);
    double v3 = c.u3.get();
    keep(v3);
    double v4 = c.u4.get();
    keep(v4);
    double v5 = c.u5.get();
    keep(v5);
    double v6 = c.u6.get();
    keep(v6);
    double v7 = c.u7.get();
    keep(v7);
  }
  per_op(state, kPorts);
}
BENCHMARK(BM_PortRead);

// (b) Reads as an evaluate() uses them: eight reads summed, one result kept per iteration.
void BM_PortReadSum(benchmark::State& state) {
  Fixture f;
  Ports& c = f.c;
  for (auto _ : state) {
    double s = (c.u0.get() + c.u1.get()) + (c.u2.get() + c.u3.get()) +
               ((c.u4.get() + c.u5.get()) + (c.u6.get() + c.u7.get()));
    benchmark::DoNotOptimize(s);
  }
  per_op(state, kPorts);
}
BENCHMARK(BM_PortReadSum);

// Eight Output<double>::set calls, inlined: one store into each `next`.
inline void set_all(Ports& c, double v) {
  c.y0.set(v);
  c.y1.set(v);
  c.y2.set(v);
  c.y3.set(v);
  c.y4.set(v);
  c.y5.set(v);
  c.y6.set(v);
  c.y7.set(v);
}

// (b) Output<double>::set alone (a store into `next`).
void BM_PortWrite(benchmark::State& state) {
  Fixture f;
  Ports& c = f.c;
  double v = 1.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(v);
    set_all(c, v);
    benchmark::ClobberMemory();
  }
  per_op(state, kPorts);
}
BENCHMARK(BM_PortWrite);

// (b) The kernel's commit loop over a component's outputs (Executor::step): one indirect call
// through TypeInfo::copy per output.
void BM_PortCommit(benchmark::State& state) {
  Fixture f;
  Ports& c = f.c;
  for (auto _ : state) {
    for (OutputBase* o : c.outputs()) o->commit();
    benchmark::ClobberMemory();
  }
  per_op(state, kPorts);
}
BENCHMARK(BM_PortCommit);

// (b) Write then commit, per output.
void BM_PortWriteCommit(benchmark::State& state) {
  Fixture f;
  Ports& c = f.c;
  double v = 1.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(v);
    set_all(c, v);
    for (OutputBase* o : c.outputs()) o->commit();
    benchmark::ClobberMemory();
  }
  per_op(state, kPorts);
}
BENCHMARK(BM_PortWriteCommit);

}  // namespace
}  // namespace tactus
