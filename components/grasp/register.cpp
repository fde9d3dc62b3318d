#include "components/grasp/register.h"

#include "components/grasp/classifier.h"
#include "components/grasp/coupling.h"
#include "components/grasp/types.h"

namespace tactus::grasp {

void register_grasp(Registry& reg, physics::SceneLoaders loaders) {
  reg.add_type<ObjectGrasp>();
  reg.add_impl({"grasp.classifier",
                "force closure per object from the hand's contacts, and the grasp state",
                [loaders](Config& cfg) -> std::unique_ptr<Component> {
                  return std::make_unique<Classifier>(cfg, loaders);
                },
                "", ""});
  reg.add_impl({"grasp.coupling",
                "pulls a held object to its place in the hand with a 6-DOF spring-damper",
                [loaders](Config& cfg) -> std::unique_ptr<Component> {
                  return std::make_unique<Coupling>(cfg, loaders);
                },
                "", ""});
}

}  // namespace tactus::grasp
