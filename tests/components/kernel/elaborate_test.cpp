// Elaboration: binding, writers, units and frames, algebraic loops, evaluation order.
#include "components/kernel/elaborate.h"

#include <gtest/gtest.h>

#include "tests/support/run_helpers.h"

namespace tactus {
namespace {

using test::make_system;
using test::spec_error;

std::vector<std::string> order_of(const System& sys) {
  std::vector<std::string> v;
  for (int i : sys.order) v.push_back(sys.instances[static_cast<size_t>(i)].name);
  return v;
}

const char* kLoop = R"(run: {duration: 1 s}
instances:
  - {name: a, impl: test.echo, rate: 100 Hz}
  - {name: b, impl: test.echo, rate: 100 Hz}
  - {name: c, impl: test.echo, rate: 50 Hz}
connections:
  - b.y -> c.u
  - a.y -> b.u
  - c.y -> a.u
)";

TEST(Loops, AreRejectedWithEveryHopAndTheFix) {
  EXPECT_EQ(spec_error(kLoop, "loop.yaml"),
            "loop.yaml:7:5: algebraic loop: b.y -> c.u (line 7), c.y -> a.u (line 9), "
            "a.y -> b.u (line 8), back to b.y. Every hop is a direct connection into an input "
            "that the target's outputs depend on within the same instant, so no evaluation "
            "order exists. Fix: mark one of these connections `delayed: true` (it then reads "
            "the value committed at the previous instant), or narrow the feedthrough of a "
            "component whose outputs do not depend on that input");
}

TEST(Loops, SelfLoopIsALoop) {
  EXPECT_EQ(spec_error("run: {duration: 1 s}\n"
                       "instances: [{name: a, impl: test.echo, rate: 10 Hz}]\n"
                       "connections: [a.y -> a.u]\n",
                       "self.yaml"),
            "self.yaml:3:15: algebraic loop: a.y -> a.u (line 3), back to a.y. Every hop is a "
            "direct connection into an input that the target's outputs depend on within the "
            "same instant, so no evaluation order exists. Fix: mark one of these connections "
            "`delayed: true` (it then reads the value committed at the previous instant), or "
            "narrow the feedthrough of a component whose outputs do not depend on that input");
}

TEST(Loops, ADelayedConnectionBreaksTheLoop) {
  std::string s = kLoop;
  s.replace(s.find("  - c.y -> a.u"), 14, "  - {from: c.y, to: a.u, delayed: true}");
  const System sys = make_system(s);
  EXPECT_EQ(order_of(sys), (std::vector<std::string>{"a", "b", "c"}));
}

TEST(Loops, NarrowFeedthroughBreaksTheLoop) {
  std::string s = kLoop;
  s.replace(s.find("{name: b, impl: test.echo, rate: 100 Hz}"), 40,
            "{name: b, impl: test.echo, rate: 100 Hz, params: {feedthrough: false}}");
  const System sys = make_system(s);
  // b's output depends on state only, so b goes first and the chain follows from it.
  EXPECT_EQ(order_of(sys), (std::vector<std::string>{"b", "c", "a"}));
}

TEST(Order, IsTopologicalWithDeclarationOrderBreakingTies) {
  const System sys = make_system(R"(run: {duration: 1 s}
instances:
  - {name: watch, impl: test.watch, rate: 10 Hz}
  - {name: late, impl: test.echo, rate: 10 Hz}
  - {name: free1, impl: test.echo, rate: 10 Hz}
  - {name: early, impl: test.echo, rate: 20 Hz}
  - {name: free2, impl: test.echo, rate: 10 Hz}
connections:
  - early.y -> late.u
  - late.y -> watch.u
)");
  // early must precede late; free1 and free2 keep declaration order; observers go last.
  EXPECT_EQ(order_of(sys), (std::vector<std::string>{"free1", "early", "late", "free2", "watch"}));
}

TEST(Order, DoesNotDependOnConnectionOrder) {
  const char* a = R"(run: {duration: 1 s}
instances:
  - {name: x, impl: test.echo, rate: 10 Hz}
  - {name: y, impl: test.echo, rate: 10 Hz}
  - {name: z, impl: test.echo, rate: 10 Hz}
connections: [z.y -> y.u, y.y -> x.u]
)";
  std::string b = a;
  b.replace(b.find("[z.y -> y.u, y.y -> x.u]"), 24, "[y.y -> x.u, z.y -> y.u]");
  EXPECT_EQ(order_of(make_system(a)), order_of(make_system(b)));
  EXPECT_EQ(order_of(make_system(a)), (std::vector<std::string>{"z", "y", "x"}));
}

TEST(Binding, AnInputHasExactlyOneWriter) {
  EXPECT_EQ(spec_error(R"(run: {duration: 1 s}
instances:
  - {name: a, impl: test.echo, rate: 10 Hz}
  - {name: b, impl: test.echo, rate: 10 Hz}
  - {name: c, impl: test.echo, rate: 10 Hz}
connections:
  - a.y -> c.u
  - b.y -> c.u
)",
                       "two.yaml"),
            "two.yaml:8:5: input 'c.u' already has a source: a.y (at two.yaml:7:5); an input "
            "reads exactly one source — remove one connection, or add a component that "
            "combines them");
}

TEST(Binding, RecordPortsHaveNoUnitOfTheirOwn) {
  EXPECT_EQ(spec_error("run: {duration: 1 s}\ninstances:\n"
                       "  - {name: m, impl: test.mover, rate: 10 Hz, params: {unit: SI}}\n",
                       "r.yaml"),
            "r.yaml:3:5: instance 'm' (test.mover): port 'pose' (physics.BodyState) has unit "
            "'SI', but its value is a record whose fields carry their own units: declare the "
            "port with unit \"\"");
}

TEST(Binding, UnitsFramesAndTypesMustMatchExactly) {
  const std::string head = R"(run: {duration: 1 s}
instances:
  - {name: a, impl: test.echo, rate: 10 Hz, params: {unit: m, frame: W}}
  - {name: b, impl: test.echo, rate: 10 Hz, params: {unit: mm, frame: W}}
  - {name: c, impl: test.echo, rate: 10 Hz, params: {unit: m, frame: Palm}}
  - {name: k, impl: test.counter, rate: 10 Hz}
  - {name: d, impl: test.echo, rate: 10 Hz, params: {unit: m, frame: W}}
connections:
)";
  EXPECT_EQ(spec_error(head + "  - a.y -> b.u\n", "u.yaml"),
            "u.yaml:9:5: unit mismatch: a.y is in 'm' but b.u expects 'mm'; units must match "
            "exactly — insert a conversion component");
  EXPECT_EQ(spec_error(head + "  - a.y -> c.u\n", "f.yaml"),
            "f.yaml:9:5: frame mismatch: a.y is expressed in frame 'W' but c.u expects frame "
            "'Palm'; insert a component that changes the frame");
  EXPECT_EQ(spec_error(head + "  - k.k -> b.u\n", "t.yaml"),
            "t.yaml:9:5: type mismatch: k.k is i64 but b.u is f64; connected ports must have "
            "the same type");
  EXPECT_EQ(spec_error(head + "  - a.y -> d.u\n"), "");
}

TEST(Binding, RequiredInputsNeedASourceOrAScheduleDefault) {
  const char* missing = R"(run: {duration: 1 s}
instances:
  - {name: g, impl: math.gain, rate: 10 Hz}
)";
  EXPECT_EQ(spec_error(missing, "m.yaml"),
            "m.yaml:3:5: input 'g.u' (f64, V) has no source; connect it (connections: - "
            "SOURCE.OUT -> g.u) or give it a default (defaults: {u: ...})");
  System sys = make_system(R"(run: {duration: 1 s}
instances:
  - {name: g, impl: math.gain, rate: 10 Hz, params: {k: 2}, defaults: {u: 1.5}}
expect:
  - {port: g.y, at: 0.5 s, value: 3}
)");
  Executor ex(sys, {});
  ex.initialize();
  ex.run_until(Time{1'000'000'000});
  EXPECT_TRUE(ex.expectations().at(0).passed) << ex.expectations().at(0).detail;
}

TEST(Binding, ConnectionAndScheduleDefaultConflict) {
  EXPECT_EQ(spec_error(R"(run: {duration: 1 s}
instances:
  - {name: a, impl: test.echo, rate: 10 Hz}
  - {name: b, impl: test.echo, rate: 10 Hz, defaults: {u: 1}}
connections: [a.y -> b.u]
)",
                       "c.yaml"),
            "c.yaml:5:15: input 'b.u' is connected and also has a schedule default; remove one");
}

TEST(Instances, UnknownImplementationSuggestsTheClosestName) {
  EXPECT_EQ(spec_error("run: {duration: 1 s}\n"
                       "instances: [{name: s, impl: signal.sin, rate: 1 Hz}]\n",
                       "i.yaml"),
            "i.yaml:2:29: instance 's': unknown implementation 'signal.sin'; did you mean "
            "'signal.sine'? (`tactus list` shows all)");
}

TEST(Instances, UnknownParameterListsTheKnownOnes) {
  EXPECT_EQ(spec_error("run: {duration: 1 s}\n"
                       "instances: [{name: f, impl: filter.lowpass, rate: 1 Hz,\n"
                       "             params: {cutof_Hz: 3}}]\n",
                       "p.yaml"),
            "p.yaml:3:23: instance 'f': unknown parameter 'cutof_Hz' for 'filter.lowpass'; "
            "expected one of: cutoff_Hz, unit");
}

TEST(Instances, ARateComesFromTheScheduleOrTheImplementation) {
  EXPECT_EQ(spec_error("run: {duration: 1 s}\n"
                       "instances: [{name: f, impl: test.counter}]\n",
                       "r.yaml"),
            "r.yaml:2:13: instance 'f' (test.counter) has no rate; add e.g. `rate: 100 Hz`");
}

}  // namespace
}  // namespace tactus
