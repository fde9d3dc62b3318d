#include "components/physics/register.h"

#include "components/physics/contact_solver.h"

namespace tactus::physics {

void register_physics(Registry& reg, const SceneLoaders& loaders) {
  reg.add_type<BodyState>();
  reg.add_type<Wrench>();
  reg.add_type<ContactList>();
  reg.add_type<Diagnostics>();
  reg.add_type<BodyPairs>();
  reg.add_type<HandProxies>();
  reg.add<ContactSolver>("physics.ode", "components/physics/contact_solver.h",
                         "rigid bodies, joints and contacts on ODE (the contact solver)", loaders);
}

}  // namespace tactus::physics
