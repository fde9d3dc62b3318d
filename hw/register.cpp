#include "hw/register.h"

#include "hw/cyberglove_adapters.h"
#include "hw/fastrak_adapter.h"

namespace tactus::hw {

void register_adapters(Registry& reg) {
  // `tactus list` shows the adapters against their emulators, never opening a real port.
  const char* kShownWith = "{port: emulator}";
  reg.add<GloveAdapter>("glove.hw.cyberglove",
                        "a real CyberGlove/CyberTouch on a serial port (or its emulator)", "glove",
                        kShownWith);
  reg.add<TouchAdapter>("haptic.hw.cybertouch",
                        "the CyberTouch's six vibrotactile actuators, on the glove's line",
                        "haptic", kShownWith);
  reg.add<FastrakAdapter>("tracker.hw.fastrak",
                          "a real Polhemus FASTRAK on a serial port (or its emulator)", "tracker",
                          kShownWith);
}

}  // namespace tactus::hw
