#include "components/kernel/register.h"

#include "components/kernel/external.h"
#include "components/kernel/replay.h"

namespace tactus {

void register_kernel(Registry& reg) {
  reg.add_type<bool>();
  reg.add_type<double>();
  reg.add_type<float>();
  reg.add_type<int32_t>();
  reg.add_type<int64_t>();
  reg.add_type<uint8_t>();
  reg.add_type<uint32_t>();
  reg.add_type<uint64_t>();
  reg.add<External>("external", "components/kernel/external.h",
                    "outputs set by the program that runs the schedule (Python, docs/python.md)");
  reg.add<Replay>("replay", "components/kernel/replay.h",
                  "plays back a journal in place of the instance that recorded it");
}

}  // namespace tactus
