#include "components/hand/register.h"

#include "components/hand/kinematics.h"

namespace tactus::hand {

void register_hand(Registry& reg) {
  reg.add_type<std::vector<devices::Pose>>();
  reg.add<Kinematics>("hand.kinematics", "components/hand/kinematics.h",
                      "the 22-DOF hand on Simbody, driven by the glove and the tracker");
}

}  // namespace tactus::hand
