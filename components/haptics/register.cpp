#include "components/haptics/register.h"

#include "components/haptics/penetration.h"

namespace tactus::haptics {

void register_haptics(Registry& reg) {
  reg.add<Penetration>("haptics.penetration", "components/haptics/penetration.h",
                       "vibrotactile amplitude per hand region, proportional to penetration depth");
}

}  // namespace tactus::haptics
