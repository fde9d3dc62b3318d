#include "models/devices/register.h"

#include "models/devices/glove_model.h"
#include "models/devices/tracker_model.h"
#include "models/devices/vibration_motor.h"
#include "models/devices/virtual_user.h"

namespace tactus::devices {

void register_models(Registry& reg) {
  reg.add<ScriptedUser>("user.scripted", "models/devices/virtual_user.h",
                        "scripted virtual user: keyframed postures and wrist poses, minimum jerk");
  reg.add<GloveSim>("glove.sim", "models/devices/glove_model.h",
                    "simulated CyberGlove: lag, noise, 8-bit counts, calibration")
      .contract("glove");
  reg.add<TrackerSim>("tracker.sim", "models/devices/tracker_model.h",
                      "simulated FASTRAK: round-robin stations, noise, range")
      .contract("tracker");
  reg.add<HapticSim>("haptic.sim", "models/devices/vibration_motor.h",
                     "six ERM vibration motors (exact steps of the linear model, or CVODE)")
      .contract("haptic");
}

}  // namespace tactus::devices
