#include "components/kernel/checkpoint.h"

#include "components/kernel/records.h"

namespace tactus {
namespace {

constexpr Magic kMagic = {'T', 'A', 'C', 'T', 'U', 'S', 'C', 'P'};
constexpr uint8_t kRun = 'R', kInstance = 'N', kEvents = 'V', kExpectations = 'C';

void blobs(ByteWriter& w, const std::vector<std::string>& v) {
  w.u32(static_cast<uint32_t>(v.size()));
  for (const auto& b : v) w.str(b);
}

// A count of items of at least `bytes_each` bytes, checked against what the record holds.
uint32_t count(ByteReader& r, size_t bytes_each) {
  const uint32_t n = r.u32();
  if (n > r.remaining() / bytes_each)
    throw DecodeError("a count of " + std::to_string(n) + " does not fit in the record");
  return n;
}

std::vector<std::string> blobs(ByteReader& r) {
  std::vector<std::string> v(count(r, 4));
  for (auto& b : v) b = r.str();
  return v;
}

template <class F>
Bytes record(F write) {
  Bytes b;
  ByteWriter w(b);
  write(w);
  return b;
}

}  // namespace

void write_checkpoint(OutputFile& out, const Checkpoint& cp) {
  RecordWriter records(out, kMagic, kCheckpointVersion);
  records.write(kRun, record([&](ByteWriter& w) {
                  w.u64(cp.schedule_digest);
                  w.u64(cp.seed);
                  w.str(cp.profile);
                  w.i64(cp.reached_ns);
                  w.u64(cp.instants);
                  w.u64(cp.digest);
                  w.u64(cp.state_digest);
                  w.u64(cp.next_stimulus);
                  w.u32(static_cast<uint32_t>(cp.instances.size()));
                }));
  for (const auto& in : cp.instances)
    records.write(kInstance, record([&](ByteWriter& w) {
                    w.i64(in.k);
                    w.u64(in.digest);
                    w.u32(static_cast<uint32_t>(in.rng_counters.size()));
                    for (const uint64_t c : in.rng_counters) w.u64(c);
                    blobs(w, in.outputs);
                    blobs(w, in.inputs);
                    blobs(w, in.states);
                    w.str(in.foreign);
                  }));
  records.write(kEvents, record([&](ByteWriter& w) {
                  w.u32(static_cast<uint32_t>(cp.events.size()));
                  for (const auto& e : cp.events) encode_event(w, e);
                }));
  records.write(kExpectations, record([&](ByteWriter& w) { w.str(cp.expectations); }));
  out.close();
}

Checkpoint read_checkpoint(const std::string& path) {
  RecordReader records(path, "checkpoint", kMagic, kCheckpointVersion,
                       "make it again with `tactus run ... --checkpoint FILE`");
  std::vector<uint8_t> body;
  // Reads the next record, which must be `tag` (`what`), whole, through `read`.
  auto next = [&](uint8_t tag, const std::string& what, auto read) {
    uint8_t got = 0;
    if (!records.next(got, body)) records.corrupt("is missing: the file ends before " + what);
    if (got != tag) records.corrupt("should be " + what);
    try {
      ByteReader r(body);
      read(r);
      if (!r.at_end()) throw DecodeError("bytes after its end");
    } catch (const DecodeError& e) {
      records.corrupt("(" + what + ") is unreadable: " + e.what());
    }
  };
  Checkpoint cp;
  uint32_t instances = 0;
  next(kRun, "the run", [&](ByteReader& r) {
    cp.schedule_digest = r.u64();
    cp.seed = r.u64();
    cp.profile = r.str();
    cp.reached_ns = r.i64();
    cp.instants = r.u64();
    cp.digest = r.u64();
    cp.state_digest = r.u64();
    cp.next_stimulus = r.u64();
    instances = r.u32();
  });
  for (uint32_t i = 0; i < instances; ++i)
    next(kInstance, "instance " + std::to_string(i + 1) + " of " + std::to_string(instances),
         [&](ByteReader& r) {
           InstanceCheckpoint& ic = cp.instances.emplace_back();
           ic.k = r.i64();
           ic.digest = r.u64();
           ic.rng_counters.resize(count(r, 8));
           for (uint64_t& c : ic.rng_counters) c = r.u64();
           ic.outputs = blobs(r);
           ic.inputs = blobs(r);
           ic.states = blobs(r);
           ic.foreign = r.str();
         });
  next(kEvents, "the events", [&](ByteReader& r) {
    const uint32_t n = r.u32();
    for (uint32_t i = 0; i < n; ++i) cp.events.push_back(decode_event(r));
  });
  next(kExpectations, "the expectations", [&](ByteReader& r) { cp.expectations = r.str(); });
  uint8_t tag = 0;
  if (records.next(tag, body)) records.corrupt("follows the last record (the expectations)");
  return cp;
}

}  // namespace tactus
