#include "hw/register.h"

#include "hw/cyberglove_adapters.h"
#include "hw/fastrak_adapter.h"

namespace tactus::hw {

void register_hw(Registry& reg) {
  // `tactus list` shows the adapters against their emulators, never opening a real port.
  const char* kShownWith = "{port: emulator}";
  reg.add<GloveAdapter>("glove.hw.cyberglove", "hw/cyberglove_adapters.h",
                        "a real CyberGlove/CyberTouch on a serial port (or its emulator)")
      .contract("glove")
      .list_params(kShownWith);
  reg.add<TouchAdapter>("haptic.hw.cybertouch", "hw/cyberglove_adapters.h",
                        "the CyberTouch's six vibrotactile actuators, on the glove's line")
      .contract("haptic")
      .list_params(kShownWith);
  reg.add<FastrakAdapter>("tracker.hw.fastrak", "hw/fastrak_adapter.h",
                          "a real Polhemus FASTRAK on a serial port (or its emulator)")
      .contract("tracker")
      .list_params(kShownWith);
}

}  // namespace tactus::hw
