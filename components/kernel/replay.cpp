#include "components/kernel/replay.h"

#include "components/kernel/registry.h"

namespace tactus {

Replay::Replay(Config& cfg, const std::vector<IgnoredInput>& accepted) : Component(cfg) {
  file_ = cfg.path("file", "", "journal to play back (written by an instance with `journal:`)");
  if (file_.empty()) cfg.fail("file", "required: the journal file to replay");
  try {
    verify();
    open();
  } catch (const SpecError& e) {
    cfg.fail("file", e.what());
  }
  const TraceHeader& h = reader_->header();
  if (h.kind != "journal")
    cfg.fail("file", file_ + " is a " + h.kind + ", not a journal; record one with `journal:`");
  for (const auto& p : h.ports) {
    const TypeInfo* t = cfg.registry().find_type(p.type);
    if (!t)
      cfg.fail("file", "journal port '" + p.name + "' has type '" + p.type +
                           "', which this build does not know");
    if (t->schema != p.schema)
      cfg.fail("file", "journal port '" + p.name + "' was recorded with fields " + p.schema +
                           " but type '" + p.type + "' now has " + t->schema);
    outs_.push_back(std::make_unique<ErasedOutput>(
        this, PortSpec{p.name, p.unit, p.frame, "replayed from " + file_}, *t));
  }
  for (const auto& in : accepted)
    ignored_.push_back(std::make_unique<ErasedInput>(this, in.spec, *in.type));
  set_no_feedthrough();
  set_default_rate(Rate(h.rate_num, h.rate_den, Duration{h.rate_offset_ns}));
}

void Replay::verify() const {
  TraceReader r(file_);
  TraceInstant in;
  while (r.next(in)) {
  }
}

void Replay::open() {
  reader_ = std::make_unique<TraceReader>(file_);
  consumed_ = 0;
}

void Replay::evaluate(Context& ctx) {
  if (!reader_->next(rec_))
    throw RunError(
        "replay '" + name() + "': journal " + file_ + " has no more records at " +
        format_time(ctx.now()) +
        (reader_->fault() ? " (the recorded run stopped: " + *reader_->fault() + ")" : "") +
        (reader_->cut_off()
             ? " (the journal ends at byte offset " + std::to_string(*reader_->cut_off()) +
                   " without an end record: the recording was cut off)"
             : ""));
  if (rec_.t != ctx.now())
    throw RunError("replay '" + name() + "': journal " + file_ + " has its next record at " +
                   format_time(rec_.t) + " but this activation is at " + format_time(ctx.now()) +
                   "; replay with the recorded rate (omit `rate:`)");
  ++consumed_;
  for (const auto& [port, bytes] : rec_.values) {
    OutputBase& o = *outs_[port];
    ByteReader r(bytes);
    try {
      o.type().decode(r, o.next_mut());
    } catch (const DecodeError& e) {
      throw RunError("replay '" + name() + "': corrupt value of " + o.name() + " at " +
                     format_time(rec_.t) + ": " + e.what());
    }
  }
}

std::vector<FileRole> Replay::files_read() const {
  return {{file_, "the journal instance '" + name() + "' replays"}};
}

void Replay::save(ByteWriter& w) const {
  w.u64(consumed_);
}

void Replay::load(ByteReader& r) {
  const uint64_t n = r.u64();
  open();
  for (uint64_t i = 0; i < n; ++i)
    if (!reader_->next(rec_)) throw DecodeError("journal shorter than the checkpoint");
  consumed_ = n;
}

}  // namespace tactus
