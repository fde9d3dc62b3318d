#include "components/kernel/executor.h"

#include <algorithm>

#include <xxhash.h>

namespace tactus {
namespace {

uint64_t hash(const Bytes& b, uint64_t seed, size_t from = 0) {
  return XXH3_64bits_withSeed(b.data() + from, b.size() - from, seed);
}

// One blob of a checkpoint: what `write` writes, and reading it back whole with `read`.
template <class F>
std::string blob(F write) {
  Bytes b;
  ByteWriter w(b);
  write(w);
  return {reinterpret_cast<const char*>(b.data()), b.size()};
}

template <class F>
void read_blob(const std::string& bytes, F read, const std::string& what) {
  ByteReader r(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
  read(r);
  if (!r.at_end()) throw DecodeError(what + " left bytes unread");
}

std::string encoded(const TypeInfo& t, const void* v) {
  return blob([&](ByteWriter& w) { t.encode(v, w); });
}

std::string trace_path(const System& sys, const ExecOptions& opts) {
  return !opts.trace_file.empty() ? opts.trace_file : sys.schedule.resolve(sys.schedule.trace.file);
}

}  // namespace

std::vector<FileRole> files_read(const System& sys) {
  std::vector<FileRole> v{{sys.schedule.file, "the schedule"}};
  for (const auto& in : sys.instances)
    for (auto& f : in.component->files_read()) v.push_back(std::move(f));
  return v;
}

std::vector<FileRole> files_written(const System& sys, const ExecOptions& opts) {
  std::vector<FileRole> v;
  if (const std::string t = trace_path(sys, opts); !t.empty()) v.push_back({t, "the trace"});
  for (const auto& in : sys.instances)
    if (!in.journal.empty()) v.push_back({in.journal, "the journal of instance '" + in.name + "'"});
  return v;
}

struct Executor::Slot {
  int instance;
  uint32_t simulated;  // index among the non-observer instances (what the run digest names)
  Component* c;
  Rate rate;
  bool observer;
  uint32_t first_id;  // global id of the first output
  int64_t k = 0;
  Time next{};
  uint64_t digest = 0;
  TraceWriter* journal = nullptr;
  Context ctx;
};

Executor::Executor(System& sys, ExecOptions opts)
    : sys_(sys), opts_(std::move(opts)), checker_(sys) {
  // Global output ids, in instance then port order; the wiring hash seeds the run digest.
  Bytes wiring;
  ByteWriter ww(wiring);
  uint32_t observers = 0;
  std::vector<uint32_t> first_id, simulated;
  uint32_t id = 0;
  for (const auto& in : sys_.instances) {
    first_id.push_back(id);
    simulated.push_back(static_cast<uint32_t>(first_id.size() - 1 - observers));
    observers += in.component->is_observer() ? 1 : 0;
    // Observers (renderers, printers) change nothing, so the digest does not depend on them.
    if (in.component->is_observer()) continue;
    ww.str(in.name);
    ww.i64(in.rate.num());
    ww.i64(in.rate.den());
    ww.i64(in.rate.offset().ns);
    for (const auto* o : in.component->outputs()) {
      ww.str(o->name());
      ww.str(o->type().name);
      ++id;
    }
  }
  digest_ = hash(wiring, 0);
  by_instance_.resize(sys_.instances.size());
  due_flags_.assign(sys_.instances.size(), 0);
  for (int i : sys_.order) {
    Instance& in = sys_.instances[static_cast<size_t>(i)];
    auto s = std::make_unique<Slot>();
    s->instance = i;
    s->c = in.component.get();
    s->rate = in.rate;
    s->observer = s->c->is_observer();
    s->first_id = first_id[static_cast<size_t>(i)];
    s->simulated = simulated[static_cast<size_t>(i)];
    s->next = s->rate.activation(0);
    s->digest = XXH3_64bits_withSeed(in.name.data(), in.name.size(), 0);
    s->ctx.source_ = &in.name;
    s->ctx.rate_ = &s->rate;
    s->ctx.events_ = &events_;
    by_instance_[static_cast<size_t>(i)] = s.get();
    slots_.push_back(std::move(s));
  }

  auto header = [&](std::string kind) {
    TraceHeader h;
    h.kind = std::move(kind);
    h.schedule_digest = sys_.schedule.digest;
    h.seed = sys_.schedule.seed;
    h.profile = opts_.profile;
    h.schedule_file = sys_.schedule.file;
    h.overrides = sys_.schedule.overrides;
    return h;
  };
  auto port_of = [](const Instance& in, const OutputBase& o, bool qualified) {
    return TracePort{qualified ? in.name + "." + o.name() : o.name(), o.type().name,
                     o.type().schema, o.spec().unit, o.spec().frame};
  };
  const std::string trace_file = trace_path(sys_, opts_);
  trace_index_.assign(id, -1);
  if (!trace_file.empty()) {
    TraceHeader h = header("trace");
    for (const OutputBase* o : sys_.traced) {
      const int i = sys_.find(o->owner().name());
      trace_index_[first_id[static_cast<size_t>(i)] + static_cast<uint32_t>(o->index())] =
          static_cast<int>(h.ports.size());
      h.ports.push_back(port_of(sys_.instances[static_cast<size_t>(i)], *o, true));
    }
    trace_ = std::make_unique<TraceWriter>(trace_file, h);
  }
  for (size_t i = 0; i < sys_.instances.size(); ++i) {
    const Instance& in = sys_.instances[i];
    if (in.journal.empty()) continue;
    TraceHeader h = header("journal");
    h.instance = in.name;
    h.rate_num = in.rate.num();
    h.rate_den = in.rate.den();
    h.rate_offset_ns = in.rate.offset().ns;
    for (const auto* o : in.component->outputs()) h.ports.push_back(port_of(in, *o, false));
    journals_.push_back(std::make_unique<TraceWriter>(in.journal, h));
    by_instance_[i]->journal = journals_.back().get();
  }
}

Executor::~Executor() = default;

template <class F>
void Executor::call(const Slot* s, F f) {
  if (opts_.calls == nullptr) return f();
  opts_.calls->enter(s->instance);
  f();
  opts_.calls->leave(s->instance);
}

void Executor::initialize() {
  for (auto& s : slots_) {
    s->ctx.now_ = reached_;
    s->ctx.k_ = s->k;
    call(s.get(), [&] { s->c->initialize(s->ctx); });
  }
}

Time Executor::next_instant() const {
  Time now = kTimeMax;
  for (const auto& s : slots_) now = std::min(now, s->next);
  return now;
}

bool Executor::run_until(Time end) {
  for (Time now = next_instant(); now < end; now = next_instant()) {
    if (opts_.hooks && !opts_.hooks->before_instant(now)) {
      reached_ = now;
      return false;
    }
    step(now);
  }
  reached_ = std::max(reached_, end);
  return true;
}

// The crunch loop of one instant. Its phases are the rules of executor.h, in this order.
void Executor::step(Time now) {
  instant_ = now;
  // 1. Stimuli: timeline entries due at or before now set their inputs.
  checker_.before_instant(now);
  while (next_stimulus_ < sys_.timeline.size() && sys_.timeline[next_stimulus_].at <= now) {
    const Stimulus& st = sys_.timeline[next_stimulus_++];
    ByteReader r(st.value);
    st.target->type().decode(r, st.target->default_value());
  }
  due_.clear();
  for (const auto& s : slots_) {
    const bool due = s->next == now;
    due_flags_[static_cast<size_t>(s->instance)] = due;
    if (due) {
      s->ctx.now_ = now;
      s->ctx.k_ = s->k;
      due_.push_back(s.get());
    }
  }
  const size_t first_event = events_.size();
  // 2. Evaluate, then update, every due instance in the compiled order.
  for (Slot* s : due_)
    if (!s->observer) call(s, [s] { s->c->evaluate(s->ctx); });
  for (Slot* s : due_)
    if (!s->observer) call(s, [s] { s->c->update(s->ctx); });
  // 3. Commit: every output and declared state of the due instances at once.
  for (Slot* s : due_) {
    if (s->observer) continue;
    for (OutputBase* o : s->c->outputs()) o->commit();
    for (StateBase* x : s->c->states()) x->commit();
  }
  // 4. Record: fold the committed values into the digests, the trace and the journals.
  record(now);
  checker_.after_commit(now, due_flags_);
  // 5. Observe: due observers read the committed values (and commit their own state).
  for (Slot* s : due_)
    if (s->observer) {
      call(s, [s] {
        s->c->evaluate(s->ctx);
        s->c->update(s->ctx);
      });
      for (StateBase* x : s->c->states()) x->commit();
    }
  // 6. Emit: side effects of the due instances; then the instant's events are digested.
  for (Slot* s : due_)
    if (!s->observer) call(s, [s] { s->c->emit(s->ctx); });
  if (events_.size() != first_event) digest_events(first_event);
  // 7. Advance: each due instance's next activation.
  for (Slot* s : due_) s->next = s->rate.activation(++s->k);
  ++instants_;
}

void Executor::record(Time now) {
  rec_.clear();
  spans_.clear();
  ByteWriter w(rec_);
  w.i64(now.ns);
  bool traced = false, simulated = false;
  for (Slot* s : due_) {
    if (s->observer) continue;
    simulated = true;
    w.u32(s->simulated);
    const size_t from = rec_.size();
    w.i64(now.ns);
    uint32_t id = s->first_id;
    for (const OutputBase* o : s->c->outputs()) {
      const size_t off = rec_.size();
      o->type().encode(o->committed(), w);
      spans_.push_back({id, static_cast<uint32_t>(off), static_cast<uint32_t>(rec_.size() - off)});
      traced = traced || trace_index_[id] >= 0;
      ++id;
    }
    s->digest = hash(rec_, s->digest, from);
  }
  if (simulated) digest_ = hash(rec_, digest_);  // an instant only observers saw is not folded
  digest_states();
  if (trace_ && traced) {
    trace_->begin(now);
    for (const Span& sp : spans_)
      if (trace_index_[sp.id] >= 0)
        trace_->value(static_cast<uint32_t>(trace_index_[sp.id]), rec_.data() + sp.offset, sp.len);
    trace_->end();
  }
  if (journals_.empty()) return;
  size_t i = 0;
  for (Slot* s : due_) {
    if (s->observer) continue;
    const size_t n = s->c->outputs().size();
    if (s->journal) {
      s->journal->begin(now);
      for (size_t j = 0; j < n; ++j)
        s->journal->value(static_cast<uint32_t>(j), rec_.data() + spans_[i + j].offset,
                          spans_[i + j].len);
      s->journal->end();
    }
    i += n;
  }
}

void Executor::digest_states() {
  state_bytes_.clear();
  ByteWriter w(state_bytes_);
  for (const Slot* s : due_)
    if (!s->observer)
      for (const StateBase* x : s->c->states()) x->encode(w);
  if (!state_bytes_.empty()) state_digest_ = hash(state_bytes_, state_digest_);
}

void Executor::digest_events(size_t first) {
  Bytes b;
  for (size_t i = first; i < events_.size(); ++i) {
    b.clear();
    ByteWriter w(b);
    encode_event(w, events_[i]);
    digest_ = hash(b, digest_);
    Slot* s = by_instance_[static_cast<size_t>(sys_.find(events_[i].source))];
    s->digest = hash(b, s->digest);
  }
}

void Executor::close_files(const std::string& stopped_by) {
  for (auto& slot : slots_) slot->c->finish();
  const std::string m = "at " + format_time(reached_) + ": " + stopped_by;
  auto end = [&](TraceWriter& w) {
    if (stopped_by.empty())
      w.finish(digest_, instants_);
    else
      w.stop(m);
  };
  if (trace_) end(*trace_);
  for (auto& j : journals_) end(*j);
}

void Executor::abort(const std::string& message) {
  // A fault inside an instant is dated by that instant; one after the run, by its end.
  const std::string m = "at " + format_time(std::max(reached_, instant_)) + ": " + message;
  auto stop = [&](TraceWriter& w) {
    try {
      w.stop(m);
    } catch (const RunError&) {
      // Cut back to its last whole record; the run reports its own error.
    }
  };
  if (trace_) stop(*trace_);
  for (auto& j : journals_) stop(*j);
}

std::vector<ExpectResult> Executor::expectations() {
  return checker_.finish(Time{sys_.schedule.duration.ns}, events_);
}

uint64_t Executor::instance_digest(int instance) const {
  return by_instance_[static_cast<size_t>(instance)]->digest;
}

int64_t Executor::activations(int instance) const {
  return by_instance_[static_cast<size_t>(instance)]->k;
}

std::vector<std::string> Executor::output_files() const {
  std::vector<std::string> v;
  if (trace_) v.push_back(trace_->path());
  for (const auto& j : journals_) v.push_back(j->path());
  return v;
}

Checkpoint Executor::checkpoint() const {
  Checkpoint cp;
  cp.schedule_digest = sys_.schedule.digest;
  cp.seed = sys_.schedule.seed;
  cp.profile = opts_.profile;
  cp.reached_ns = reached_.ns;
  cp.instants = instants_;
  cp.digest = digest_;
  cp.state_digest = state_digest_;
  cp.next_stimulus = next_stimulus_;
  for (const Slot* s : by_instance_) {
    InstanceCheckpoint& ic = cp.instances.emplace_back();
    ic.k = s->k;
    ic.digest = s->digest;
    for (const auto& rng : s->c->rngs()) ic.rng_counters.push_back(rng->counter());
    for (const OutputBase* o : s->c->outputs())
      ic.outputs.push_back(encoded(o->type(), o->committed()));
    for (InputBase* in : s->c->inputs())
      ic.inputs.push_back(encoded(in->type(), in->default_value()));
    for (const StateBase* x : s->c->states())
      ic.states.push_back(encoded(x->type(), x->committed()));
    ic.foreign = blob([&](ByteWriter& w) { s->c->save(w); });
  }
  cp.events = events_;
  cp.expectations = blob([&](ByteWriter& w) { checker_.save(w); });
  return cp;
}

void check_checkpoint(const System& sys, const Checkpoint& cp, const std::string& path,
                      const std::string& profile) {
  const SourceLoc at{path};
  if (cp.schedule_digest != sys.schedule.digest)
    throw SpecError(at, "checkpoint was made from a different schedule file than " +
                            sys.schedule.file + " (or with other --set overrides)");
  if (cp.seed != sys.schedule.seed)
    throw SpecError(at, "checkpoint was made with another seed; pass the same --seed");
  if (cp.profile != profile)
    throw SpecError(
        at, "checkpoint was made by a '" + cp.profile + "' build; this build is '" + profile + "'");
  if (cp.instances.size() != sys.instances.size())
    throw SpecError(at, "checkpoint has " + std::to_string(cp.instances.size()) +
                            " instances, the schedule " + std::to_string(sys.instances.size()));
}

void Executor::load_checkpoint(const Checkpoint& cp, const std::string& path) {
  check_checkpoint(sys_, cp, path, opts_.profile);
  try {
    for (size_t i = 0; i < by_instance_.size(); ++i) {
      Slot* s = by_instance_[i];
      const InstanceCheckpoint& ic = cp.instances[i];
      Component& c = *s->c;
      if (ic.rng_counters.size() != c.rngs().size() || ic.outputs.size() != c.outputs().size() ||
          ic.inputs.size() != c.inputs().size() || ic.states.size() != c.states().size())
        throw DecodeError("instance '" + c.name() + "' has other ports, streams or state");
      s->k = ic.k;
      s->next = s->rate.activation(s->k);
      s->digest = ic.digest;
      for (size_t j = 0; j < ic.rng_counters.size(); ++j)
        c.rngs()[j]->set_counter(ic.rng_counters[j]);
      const std::string of = " of instance '" + c.name() + "'";
      for (size_t j = 0; j < ic.outputs.size(); ++j) {
        OutputBase* o = c.outputs()[j];
        read_blob(
            ic.outputs[j], [&](ByteReader& r) { o->type().decode(r, o->next_mut()); },
            "output '" + o->name() + "'" + of);
        o->commit();
      }
      for (size_t j = 0; j < ic.inputs.size(); ++j) {
        InputBase* in = c.inputs()[j];
        read_blob(
            ic.inputs[j], [&](ByteReader& r) { in->type().decode(r, in->default_value()); },
            "input '" + in->name() + "'" + of);
      }
      for (size_t j = 0; j < ic.states.size(); ++j) {
        StateBase* x = c.states()[j];
        read_blob(
            ic.states[j], [&](ByteReader& r) { x->decode(r); }, "state '" + x->name() + "'" + of);
      }
      read_blob(
          ic.foreign, [&](ByteReader& r) { c.load(r); }, "the foreign state" + of);
    }
    read_blob(
        cp.expectations, [&](ByteReader& r) { checker_.load(r); }, "the expectations");
  } catch (const DecodeError& e) {
    throw SpecError(SourceLoc{path}, std::string("corrupt or mismatched checkpoint: ") + e.what());
  }
  reached_ = Time{cp.reached_ns};
  instants_ = cp.instants;
  digest_ = cp.digest;
  state_digest_ = cp.state_digest;
  next_stimulus_ = cp.next_stimulus;
  events_ = cp.events;
}

}  // namespace tactus
