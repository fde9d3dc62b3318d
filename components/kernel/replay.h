// replay — plays a journal back in place of the instance that recorded it.
//
// Rate: the recorded rate (leave `rate:` out of the schedule). At each activation it delivers
// the values journaled for that instant; if the journal has no record at this instant, or ends
// early, the run stops with a RunError naming both times. The whole journal is checked when the
// schedule is elaborated: a damaged one is refused with the byte offset of the damage; one
// that was cut off (a killed recording) plays back up to where it ends. A journal is written by any
// instance with `journal: FILE`. A device contract's replay (glove.replay, ...) also accepts the
// contract's inputs, so the recorded instance's connections stay valid; it ignores them
// (components/devices/contracts.h).
// Ports:
//   out <port>  *  unit *  frame *  exactly the recorded instance's outputs (names, types, units,
//                                   frames from the journal header); no inputs
// Parameters:
//   file  default ""  unit ""  range -  the journal to play back (required)
#pragma once

#include <memory>
#include <vector>

#include "components/kernel/component.h"
#include "components/kernel/trace.h"

namespace tactus {

// An input a replay accepts and ignores.
struct IgnoredInput {
  PortSpec spec;
  const TypeInfo* type;
};

class Replay final : public Component {
 public:
  explicit Replay(Config& cfg, const std::vector<IgnoredInput>& accepted = {});
  void evaluate(Context& ctx) override;
  void save(ByteWriter& w) const override;
  void load(ByteReader& r) override;
  std::vector<FileRole> files_read() const override;

 private:
  void verify() const;  // reads the whole journal: SpecError with the offset if it is damaged
  void open();
  std::string file_;
  std::unique_ptr<TraceReader> reader_;
  std::vector<std::unique_ptr<ErasedOutput>> outs_;
  std::vector<std::unique_ptr<ErasedInput>> ignored_;
  uint64_t consumed_ = 0;  // records delivered so far
  TraceInstant rec_;
};

}  // namespace tactus
