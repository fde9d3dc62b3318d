#include "models/devices/register.h"

#include "models/devices/glove_model.h"
#include "models/devices/tracker_model.h"
#include "models/devices/vibration_motor.h"
#include "models/devices/virtual_user.h"

namespace tactus::devices {

void register_device_models(Registry& reg) {
  reg.add<ScriptedUser>("user.scripted",
                        "scripted virtual user: keyframed postures and wrist poses, minimum jerk");
  reg.add<GloveSim>("glove.sim", "simulated CyberGlove: lag, noise, 8-bit counts, calibration",
                    "glove");
  reg.add<TrackerSim>("tracker.sim", "simulated FASTRAK: round-robin stations, noise, range",
                      "tracker");
  reg.add<HapticSim>("haptic.sim",
                     "six ERM vibration motors (exact steps of the linear model, or CVODE)",
                     "haptic");
}

}  // namespace tactus::devices
