#include "components/kernel/executor.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>

#include <xxhash.h>

namespace tactus {
namespace {

constexpr char kCheckpointMagic[8] = {'T', 'A', 'C', 'T', 'U', 'S', 'C', 'P'};
constexpr uint32_t kCheckpointVersion = 1;

uint64_t hash(const Bytes& b, uint64_t seed, size_t from = 0) {
  return XXH3_64bits_withSeed(b.data() + from, b.size() - from, seed);
}

void encode_event(ByteWriter& w, const Event& e) {
  w.i64(e.t.ns);
  w.str(e.source);
  w.str(e.type);
  w.u32(static_cast<uint32_t>(e.values.size()));
  for (const auto& f : e.values) {
    w.str(f.name);
    w.f64(f.value);
  }
}

Event decode_event(ByteReader& r) {
  Event e;
  e.t = Time{r.i64()};
  e.source = r.str();
  e.type = r.str();
  const uint32_t n = r.u32();
  for (uint32_t i = 0; i < n; ++i) {
    std::string name = r.str();
    e.values.push_back({std::move(name), r.f64()});
  }
  return e;
}

}  // namespace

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
    return h;
  };
  auto port_of = [](const Instance& in, const OutputBase& o, bool qualified) {
    return TracePort{qualified ? in.name + "." + o.name() : o.name(), o.type().name,
                     o.type().schema, o.spec().unit, o.spec().frame};
  };
  const std::string trace_file = !opts_.trace_file.empty()
                                     ? opts_.trace_file
                                     : sys_.schedule.resolve(sys_.schedule.trace.file);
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

void Executor::step(Time now) {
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
  for (Slot* s : due_)
    if (!s->observer) call(s, [s] { s->c->evaluate(s->ctx); });
  for (Slot* s : due_)
    if (!s->observer) call(s, [s] { s->c->update(s->ctx); });
  for (Slot* s : due_)
    for (OutputBase* o : s->c->outputs()) o->commit();
  record(now);
  checker_.after_commit(now, due_flags_);
  for (Slot* s : due_)
    if (s->observer)
      call(s, [s] {
        s->c->evaluate(s->ctx);
        s->c->update(s->ctx);
      });
  for (Slot* s : due_)
    if (!s->observer) call(s, [s] { s->c->emit(s->ctx); });
  if (events_.size() != first_event) digest_events(first_event);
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

void Executor::close_files() {
  for (auto& slot : slots_) slot->c->finish();
  if (trace_) trace_->finish(digest_, instants_);
  for (auto& j : journals_) j->finish(digest_, instants_);
}

void Executor::abort(const std::string& message) {
  const std::string m = "at " + format_time(reached_) + ": " + message;
  if (trace_) trace_->fault(m);
  for (auto& j : journals_) j->fault(m);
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

void Executor::save_checkpoint(const std::string& path) const {
  Bytes b;
  ByteWriter w(b);
  w.bytes(kCheckpointMagic, sizeof kCheckpointMagic);
  w.u32(kCheckpointVersion);
  w.u64(sys_.schedule.digest);
  w.u64(sys_.schedule.seed);
  w.str(opts_.profile);
  w.i64(reached_.ns);
  w.u64(instants_);
  w.u64(digest_);
  w.u64(next_stimulus_);
  w.u32(static_cast<uint32_t>(by_instance_.size()));
  Bytes state;
  for (const Slot* s : by_instance_) {
    w.i64(s->k);
    w.u64(s->digest);
    w.u32(static_cast<uint32_t>(s->c->rngs().size()));
    for (const auto& rng : s->c->rngs()) w.u64(rng->counter());
    for (const OutputBase* o : s->c->outputs()) {
      state.clear();
      ByteWriter sw(state);
      o->type().encode(o->committed(), sw);
      w.str(std::string_view(reinterpret_cast<const char*>(state.data()), state.size()));
    }
    for (InputBase* in : s->c->inputs()) {
      state.clear();
      ByteWriter sw(state);
      in->type().encode(in->default_value(), sw);
      w.str(std::string_view(reinterpret_cast<const char*>(state.data()), state.size()));
    }
    state.clear();
    ByteWriter sw(state);
    s->c->save(sw);
    w.str(std::string_view(reinterpret_cast<const char*>(state.data()), state.size()));
  }
  w.u32(static_cast<uint32_t>(events_.size()));
  for (const auto& e : events_) encode_event(w, e);
  checker_.save(w);
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
  if (!out) throw RunError("cannot write checkpoint " + path + ": " + std::strerror(errno));
}

void Executor::load_checkpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw SpecError(SourceLoc{path},
                    std::string("cannot open checkpoint: ") + std::strerror(errno));
  const std::vector<uint8_t> b((std::istreambuf_iterator<char>(in)),
                               std::istreambuf_iterator<char>());
  ByteReader r(b);
  try {
    if (std::memcmp(r.bytes(sizeof kCheckpointMagic), kCheckpointMagic, 8) != 0 ||
        r.u32() != kCheckpointVersion)
      throw SpecError(SourceLoc{path}, "not a tactus checkpoint (or from another version)");
    if (r.u64() != sys_.schedule.digest)
      throw SpecError(SourceLoc{path},
                      "checkpoint was made from a different schedule file "
                      "than " +
                          sys_.schedule.file);
    if (r.u64() != sys_.schedule.seed)
      throw SpecError(SourceLoc{path},
                      "checkpoint was made with another seed; pass the same "
                      "--seed");
    const std::string profile = r.str();
    if (profile != opts_.profile)
      throw SpecError(SourceLoc{path}, "checkpoint was made by a '" + profile +
                                           "' build; this build is '" + opts_.profile + "'");
    reached_ = Time{r.i64()};
    instants_ = r.u64();
    digest_ = r.u64();
    next_stimulus_ = r.u64();
    if (r.u32() != by_instance_.size()) throw DecodeError("instance count differs");
    for (Slot* s : by_instance_) {
      s->k = r.i64();
      s->next = s->rate.activation(s->k);
      s->digest = r.u64();
      if (r.u32() != s->c->rngs().size()) throw DecodeError("random stream count differs");
      for (const auto& rng : s->c->rngs()) rng->set_counter(r.u64());
      for (OutputBase* o : s->c->outputs()) {
        const std::string v = r.str();
        ByteReader vr(reinterpret_cast<const uint8_t*>(v.data()), v.size());
        o->type().decode(vr, o->next_mut());
        o->commit();
      }
      for (InputBase* inp : s->c->inputs()) {
        const std::string v = r.str();
        ByteReader vr(reinterpret_cast<const uint8_t*>(v.data()), v.size());
        inp->type().decode(vr, inp->default_value());
      }
      const std::string state = r.str();
      ByteReader sr(reinterpret_cast<const uint8_t*>(state.data()), state.size());
      s->c->load(sr);
      if (!sr.at_end())
        throw DecodeError("instance '" + s->c->name() + "' left state bytes unread");
    }
    events_.clear();
    const uint32_t n = r.u32();
    for (uint32_t i = 0; i < n; ++i) events_.push_back(decode_event(r));
    checker_.load(r);
  } catch (const DecodeError& e) {
    throw SpecError(SourceLoc{path}, std::string("corrupt or mismatched checkpoint: ") + e.what());
  }
}

}  // namespace tactus
