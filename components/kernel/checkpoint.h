// The checkpoint file: everything a run needs to continue bit for bit from an instant.
//
// Layout (kernel/bytes.h encoding): the magic "TACTUSCP", the format version (u32), then the
// run (schedule digest, seed, build profile, time reached, instants, run and state digests,
// the next timeline stimulus), then per instance in declaration order: its activation index,
// its digest, its random streams' counters, the committed value of every output, the default
// of every input (timelines write them), every declared state (kernel/state.h), and the bytes
// of its foreign state (Component::save); then the events so far and the expectation checker.
// Each value is a length-prefixed blob, so a reader can tell which instance left bytes unread.
//
// Version 2 added declared state and the state digest. A file of another version is refused
// with a message that says which version it is and to make the checkpoint again.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "components/kernel/component.h"

namespace tactus {

inline constexpr uint32_t kCheckpointVersion = 2;

struct InstanceCheckpoint {
  int64_t k = 0;
  uint64_t digest = 0;
  std::vector<uint64_t> rng_counters;
  std::vector<std::string> outputs, inputs, states;  // encoded values
  std::string foreign;                               // Component::save's bytes
};

struct Checkpoint {
  uint64_t schedule_digest = 0, seed = 0;
  std::string profile;
  int64_t reached_ns = 0;
  uint64_t instants = 0, digest = 0, state_digest = 0, next_stimulus = 0;
  std::vector<InstanceCheckpoint> instances;
  std::vector<Event> events;
  std::string expectations;  // ExpectChecker::save's bytes
};

// Throws RunError naming the file if it cannot be written whole.
void write_checkpoint(const std::string& path, const Checkpoint& cp);
// Throws SpecError at the file if it cannot be read, is not a checkpoint, is of another
// version, or is truncated.
Checkpoint read_checkpoint(const std::string& path);

}  // namespace tactus
