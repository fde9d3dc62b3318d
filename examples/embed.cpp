// Running a schedule from your own program: the same steps `tactus run` takes.
#include <cstdio>

#include "components/kernel/executor.h"
#include "tools/app/registry.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s SCHEDULE.yaml\n", argv[0]);
    return 2;
  }
  try {
    // Every implementation and value type of this build (tools/app/registry.h).
    const tactus::Registry registry = tactus::app::make_registry();
    tactus::System system = tactus::elaborate(tactus::load_schedule(argv[1]), registry);

    tactus::Executor executor(system, {.trace_file = "", .profile = "example", .hooks = nullptr});
    executor.initialize();
    executor.run_until(tactus::Time{system.schedule.duration.ns});
    executor.close_files();

    bool ok = true;
    for (const auto& e : executor.expectations()) {
      std::printf("%s  %s: %s\n", e.passed ? "ok  " : "FAIL", e.name.c_str(), e.detail.c_str());
      ok = ok && e.passed;
    }
    std::printf("%llu instants, digest %016llx\n",
                static_cast<unsigned long long>(executor.instants()),
                static_cast<unsigned long long>(executor.digest()));
    return ok ? 0 : 1;
  } catch (const tactus::SpecError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fault: %s\n", e.what());
    return 3;
  }
}
