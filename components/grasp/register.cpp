#include "grasp/register.h"

#include "grasp/classifier.h"
#include "grasp/coupling.h"
#include "grasp/types.h"

namespace tactus::grasp {

void register_grasp(Registry& reg) {
  reg.add_type<ObjectGrasp>();
  reg.add<Classifier>("grasp.classifier",
                      "force closure per object from the hand's contacts, and the grasp state");
  reg.add<Coupling>("grasp.coupling",
                    "pulls a held object to its place in the hand with a 6-DOF spring-damper");
}

}  // namespace tactus::grasp
