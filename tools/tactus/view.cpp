// placeholder: `tactus view` (in progress)
#include "commands.h"
#include "kernel/error.h"

namespace tactus::cli {

int view(const ViewArgs&) {
  throw SpecError("tactus view is not built yet");
}

}  // namespace tactus::cli
