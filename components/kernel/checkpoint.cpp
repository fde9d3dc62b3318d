#include "components/kernel/checkpoint.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

namespace tactus {
namespace {

constexpr char kMagic[8] = {'T', 'A', 'C', 'T', 'U', 'S', 'C', 'P'};

void blobs(ByteWriter& w, const std::vector<std::string>& v) {
  for (const auto& b : v) w.str(b);
}

std::vector<std::string> blobs(ByteReader& r, uint32_t n) {
  std::vector<std::string> v(n);
  for (auto& b : v) b = r.str();
  return v;
}

}  // namespace

void write_checkpoint(const std::string& path, const Checkpoint& cp) {
  Bytes b;
  ByteWriter w(b);
  w.bytes(kMagic, sizeof kMagic);
  w.u32(kCheckpointVersion);
  w.u64(cp.schedule_digest);
  w.u64(cp.seed);
  w.str(cp.profile);
  w.i64(cp.reached_ns);
  w.u64(cp.instants);
  w.u64(cp.digest);
  w.u64(cp.state_digest);
  w.u64(cp.next_stimulus);
  w.u32(static_cast<uint32_t>(cp.instances.size()));
  for (const auto& in : cp.instances) {
    w.i64(in.k);
    w.u64(in.digest);
    w.u32(static_cast<uint32_t>(in.rng_counters.size()));
    for (const uint64_t c : in.rng_counters) w.u64(c);
    w.u32(static_cast<uint32_t>(in.outputs.size()));
    blobs(w, in.outputs);
    w.u32(static_cast<uint32_t>(in.inputs.size()));
    blobs(w, in.inputs);
    w.u32(static_cast<uint32_t>(in.states.size()));
    blobs(w, in.states);
    w.str(in.foreign);
  }
  w.u32(static_cast<uint32_t>(cp.events.size()));
  for (const auto& e : cp.events) encode_event(w, e);
  w.str(cp.expectations);
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
  out.close();
  if (!out) throw RunError("cannot write checkpoint " + path + ": " + std::strerror(errno));
}

Checkpoint read_checkpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw SpecError(SourceLoc{path},
                    std::string("cannot open checkpoint: ") + std::strerror(errno));
  const std::vector<uint8_t> b((std::istreambuf_iterator<char>(in)),
                               std::istreambuf_iterator<char>());
  ByteReader r(b);
  Checkpoint cp;
  try {
    if (b.size() < sizeof kMagic || std::memcmp(r.bytes(sizeof kMagic), kMagic, 8) != 0)
      throw SpecError(SourceLoc{path}, "not a tactus checkpoint");
    const uint32_t version = r.u32();
    if (version != kCheckpointVersion)
      throw SpecError(SourceLoc{path},
                      "checkpoint format version " + std::to_string(version) +
                          "; this build reads version " + std::to_string(kCheckpointVersion) +
                          " only: make it again with `tactus run ... --checkpoint FILE`");
    cp.schedule_digest = r.u64();
    cp.seed = r.u64();
    cp.profile = r.str();
    cp.reached_ns = r.i64();
    cp.instants = r.u64();
    cp.digest = r.u64();
    cp.state_digest = r.u64();
    cp.next_stimulus = r.u64();
    cp.instances.resize(r.u32());
    for (auto& ic : cp.instances) {
      ic.k = r.i64();
      ic.digest = r.u64();
      ic.rng_counters.resize(r.u32());
      for (uint64_t& c : ic.rng_counters) c = r.u64();
      ic.outputs = blobs(r, r.u32());
      ic.inputs = blobs(r, r.u32());
      ic.states = blobs(r, r.u32());
      ic.foreign = r.str();
    }
    const uint32_t n = r.u32();
    for (uint32_t i = 0; i < n; ++i) cp.events.push_back(decode_event(r));
    cp.expectations = r.str();
    if (!r.at_end()) throw DecodeError("bytes after the end");
  } catch (const DecodeError& e) {
    throw SpecError(SourceLoc{path}, std::string("corrupt or truncated checkpoint: ") + e.what());
  }
  return cp;
}

}  // namespace tactus
