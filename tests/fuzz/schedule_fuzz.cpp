// libFuzzer target for the schedule loader: the input is a schedule file's bytes, parsed
// (kernel/schedule.h) and elaborated (kernel/elaborate.h) against a registry of the kernel's and
// the signal module's implementations, as `tactus validate` does; nothing runs.
//
// A SpecError (bad input, exit 2) is the documented outcome of a bad schedule; anything else is
// a finding: a crash, an abort, a sanitizer report, any other exception, or a hang (-timeout).
// An elaborated system is checked to be whole: every instance has a component and an
// evaluation order that names each instance once.
//
// Build: tests/fuzz/CMakeLists.txt. Seeds: tests/fuzz/corpus/schedule/.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "components/kernel/elaborate.h"
#include "components/kernel/register.h"
#include "components/signal/register.h"

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

const tactus::Registry& registry() {
  static const tactus::Registry reg = [] {
    tactus::Registry r;
    tactus::register_kernel(r);
    tactus::signal::register_signal(r);
    return r;
  }();
  return reg;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const tactus::System sys =
        tactus::elaborate(tactus::parse_schedule(text, "fuzz.yaml"), registry());
    check(sys.order.size() == sys.instances.size());
    std::vector<bool> seen(sys.instances.size(), false);
    for (int i : sys.order) {
      check(i >= 0 && size_t(i) < seen.size() && !seen[size_t(i)]);
      seen[size_t(i)] = true;
    }
    for (const auto& in : sys.instances) check(in.component != nullptr);
  } catch (const tactus::SpecError&) {
  }
  return 0;
}
