// Every implementation and value type this build knows, in one registry.
#pragma once

#include "kernel/registry.h"

namespace tactus {

// Registers the kernel's own implementations (replay) and value types, then every module's.
void register_all(Registry& reg);

}  // namespace tactus
