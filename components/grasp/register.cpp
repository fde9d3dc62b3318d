#include "components/grasp/register.h"

#include "components/grasp/classifier.h"
#include "components/grasp/coupling.h"
#include "components/grasp/types.h"

namespace tactus::grasp {

void register_grasp(Registry& reg, const physics::SceneLoaders& loaders) {
  reg.add_type<ObjectGrasp>();
  reg.add<Classifier>("grasp.classifier", "components/grasp/classifier.h",
                      "force closure per object from the hand's contacts, and the grasp state",
                      loaders);
  reg.add<Coupling>("grasp.coupling", "components/grasp/coupling.h",
                    "pulls a held object to its place in the hand with a 6-DOF spring-damper",
                    loaders);
}

}  // namespace tactus::grasp
