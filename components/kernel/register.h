#pragma once

#include "components/kernel/registry.h"

namespace tactus {

// Registers the kernel's own implementations (external, replay) and the scalar value types.
void register_kernel(Registry& reg);

}  // namespace tactus
