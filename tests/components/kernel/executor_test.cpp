// The instant: evaluate in order, update, commit at once, observe, emit; direct and delayed
// connections; multi-rate hold; timeline; events and expectations.
#include "components/kernel/executor.h"

#include <gtest/gtest.h>

#include "tests/support/probes.h"
#include "tests/support/run_helpers.h"

namespace tactus {
namespace {

using test::probe_log;

std::vector<std::string> run_and_log(const std::string& yaml) {
  probe_log().clear();
  System sys = test::make_system(yaml);
  test::run_system(sys);
  return probe_log();
}

TEST(Instant, PhasesRunEvaluateUpdateObserveEmitInThatOrder) {
  const auto log = run_and_log(R"(run: {duration: 10 ms}
instances:
  - {name: a, impl: test.echo, rate: 100 Hz, defaults: {u: 2}}
  - {name: b, impl: test.echo, rate: 100 Hz}
  - {name: w, impl: test.watch, rate: 100 Hz}
connections: [a.y -> b.u, b.y -> w.u]
)");
  EXPECT_EQ(log, (std::vector<std::string>{"eval a 0 2", "eval b 0 2", "update a 0 2",
                                           "update b 0 2", "observe w 0 2", "emit a 0 2",
                                           "held a 0 2", "emit b 0 2", "held b 0 2"}));
}

// Declared state (kernel/state.h): evaluate reads the committed state; what update writes
// is committed with the outputs, before emit, and is what the next activation reads.
TEST(Instant, DeclaredStateIsCommittedAfterUpdateAndReadByTheNextActivation) {
  const auto log = run_and_log(R"(run: {duration: 30 ms}
instances:
  - {name: ramp, impl: filter.integrator, rate: 100 Hz, params: {unit_in: V, unit_out: V},
     defaults: {u: 100}}
  - {name: e, impl: test.echo, rate: 100 Hz, params: {feedthrough: false}}
connections: [ramp.y -> e.u]
)");
  std::vector<std::string> seen;
  for (const auto& l : log)
    if (l.rfind("eval", 0) == 0 || l.rfind("held", 0) == 0) seen.push_back(l);
  // ramp.y is 0, 1, 2 V; e's output is the u of its last activation (0 before the first).
  EXPECT_EQ(seen, (std::vector<std::string>{"eval e 0 0", "held e 0 0", "eval e 10000000 0",
                                            "held e 10000000 1", "eval e 20000000 1",
                                            "held e 20000000 2"}));
}

TEST(Instant, DirectSeesThisInstantDelayedSeesTheLastCommit) {
  // ramp.y steps by 1 each activation; "now" reads it directly, "prev" through a delayed
  // connection.
  // Integrator of 100 V at 100 Hz: y_k = k V s. Echo logs its evaluate values.
  probe_log().clear();
  System sys = test::make_system(R"(run: {duration: 50 ms}
instances:
  - {name: ramp, impl: filter.integrator, rate: 100 Hz, params: {unit_in: V, unit_out: V s},
     defaults: {u: 100}}
  - {name: now, impl: test.echo, rate: 100 Hz, params: {unit: V s}}
  - {name: prev, impl: test.echo, rate: 100 Hz, params: {unit: V s}}
connections:
  - {from: ramp.y, to: now.u}
  - {from: ramp.y, to: prev.u, delayed: true}
)");
  test::run_system(sys);
  std::vector<std::string> evals;
  for (const auto& l : probe_log())
    if (l.rfind("eval", 0) == 0) evals.push_back(l);
  EXPECT_EQ(evals,
            (std::vector<std::string>{
                "eval now 0 0", "eval prev 0 0", "eval now 10000000 1", "eval prev 10000000 0",
                "eval now 20000000 2", "eval prev 20000000 1", "eval now 30000000 3",
                "eval prev 30000000 2", "eval now 40000000 4", "eval prev 40000000 3"}));
}

TEST(Instant, ASlowSourceIsHeldBetweenItsActivations) {
  probe_log().clear();
  System sys = test::make_system(R"(run: {duration: 100 ms}
instances:
  - {name: ramp, impl: filter.integrator, rate: 25 Hz, params: {unit_in: V, unit_out: V s},
     defaults: {u: 25}}
  - {name: fast, impl: test.echo, rate: 100 Hz, params: {unit: V s}}
connections: [ramp.y -> fast.u]
)");
  test::run_system(sys);
  std::vector<std::string> evals;
  for (const auto& l : probe_log())
    if (l.rfind("eval", 0) == 0) evals.push_back(l);
  // ramp changes at 0, 40 and 80 ms; at 40 and 80 ms both are due and fast sees the new value.
  EXPECT_EQ(evals, (std::vector<std::string>{"eval fast 0 0", "eval fast 10000000 0",
                                             "eval fast 20000000 0", "eval fast 30000000 0",
                                             "eval fast 40000000 1", "eval fast 50000000 1",
                                             "eval fast 60000000 1", "eval fast 70000000 1",
                                             "eval fast 80000000 2", "eval fast 90000000 2"}));
}

TEST(Instant, EmitSeesCommittedValuesAndObserversSeeWhatDirectConsumersSee) {
  const auto log = run_and_log(R"(run: {duration: 30 ms}
instances:
  - {name: ramp, impl: filter.integrator, rate: 100 Hz, params: {unit_in: V, unit_out: V},
     defaults: {u: 100}}
  - {name: e, impl: test.echo, rate: 100 Hz}
  - {name: w, impl: test.watch, rate: 100 Hz}
connections: [ramp.y -> e.u, ramp.y -> w.u]
)");
  for (size_t i = 0; i < log.size(); ++i) {
    if (log[i].rfind("observe", 0) != 0) continue;
    const std::string t_v = log[i].substr(std::string("observe w ").size());
    EXPECT_NE(std::find(log.begin(), log.end(), "eval e " + t_v), log.end()) << log[i];
    EXPECT_NE(std::find(log.begin(), log.end(), "emit e " + t_v), log.end()) << log[i];
  }
}

TEST(Timeline, SetsAnUnconnectedInputFromTheFirstInstantAtOrAfterItsTime) {
  probe_log().clear();
  System sys = test::make_system(R"(run: {duration: 40 ms}
instances:
  - {name: e, impl: test.echo, rate: 100 Hz}
timeline:
  - {at: 15 ms, set: e.u, value: 7}
  - {at: 30 ms, set: e.u, value: -1}
)");
  test::run_system(sys);
  std::vector<std::string> evals;
  for (const auto& l : probe_log())
    if (l.rfind("eval", 0) == 0) evals.push_back(l);
  EXPECT_EQ(evals, (std::vector<std::string>{"eval e 0 0", "eval e 10000000 0", "eval e 20000000 7",
                                             "eval e 30000000 -1"}));
}

TEST(Expectations, DetectFailuresAsWellAsPasses) {
  System sys = test::make_system(R"(run: {duration: 1 s}
instances:
  - {name: s, impl: sink.stats, rate: 100 Hz, params: {level: 0.5}, defaults: {u: 0}}
  - {name: k, impl: test.counter, rate: 10 Hz}
timeline:
  - {at: 0.5 s, set: s.u, value: 1}
expect:
  - {name: at passes, port: k.k, at: 0.35 s, value: 3}
  - {name: at fails, port: k.k, at: 0.35 s, value: 4, tol: 0.5}
  - {name: range passes, port: s.max, during: [0 s, 0.49 s], max: 0}
  - {name: range fails, port: s.max, during: [0 s, 0.5 s], max: 0}
  - {name: event once, event: crossing, source: s, count: 1}
  - {name: event window misses, event: crossing, during: [0 s, 0.4 s], happened: true}
  - {name: event absent, event: nothing, happened: false}
)");
  const auto r = test::run_system(sys);
  ASSERT_EQ(r.expects.size(), 7u);
  const bool want[] = {true, false, true, false, true, false, true};
  for (size_t i = 0; i < 7; ++i)
    EXPECT_EQ(r.expects[i].passed, want[i]) << r.expects[i].name << ": " << r.expects[i].detail;
  EXPECT_EQ(r.expects[3].detail, "s.max = 1 at 0.5 s, outside [-inf, 0]");
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].t.ns, 500'000'000);
  EXPECT_EQ(r.events[0].type, "crossing");
}

TEST(Digest, EventsAreDigested) {
  const char* yaml = R"(run: {duration: 1 s}
instances:
  - {name: s, impl: sink.stats, rate: 100 Hz, params: {level: LEVEL}, defaults: {u: 0}}
timeline:
  - {at: 0.5 s, set: s.u, value: 1}
)";
  std::string with = yaml, without = yaml;
  with.replace(with.find("LEVEL"), 5, "0.5");
  without.replace(without.find("LEVEL"), 5, "2");
  System a = test::make_system(with), b = test::make_system(without);
  const auto ra = test::run_system(a), rb = test::run_system(b);
  EXPECT_EQ(ra.events.size(), 1u);
  EXPECT_EQ(rb.events.size(), 0u);
  // The outputs are identical (the level only decides events), so only events differ.
  EXPECT_NE(ra.digest, rb.digest);
}

}  // namespace
}  // namespace tactus
