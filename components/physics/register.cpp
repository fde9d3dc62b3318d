#include "components/physics/register.h"

#include "components/physics/contact_solver.h"

namespace tactus::physics {

void register_components(Registry& reg, SceneLoaders loaders) {
  reg.add_type<BodyState>();
  reg.add_type<Wrench>();
  reg.add_type<ContactList>();
  reg.add_type<Diagnostics>();
  reg.add_type<BodyPairs>();
  reg.add_type<HandProxies>();
  reg.add_impl({"physics.ode", "rigid bodies, joints and contacts on ODE (the contact solver)",
                [loaders](Config& cfg) -> std::unique_ptr<Component> {
                  return std::make_unique<ContactSolver>(cfg, loaders);
                },
                "", ""});
}

}  // namespace tactus::physics
