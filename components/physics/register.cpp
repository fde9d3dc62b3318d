#include "physics/register.h"

#include "physics/contact_solver.h"

namespace tactus::physics {

void register_components(Registry& reg, MeshLoader load_mesh) {
  reg.add_type<BodyState>();
  reg.add_type<Wrench>();
  reg.add_type<ContactList>();
  reg.add_type<Diagnostics>();
  reg.add_type<BodyPairs>();
  reg.add_impl({"physics.ode", "rigid bodies, joints and contacts on ODE (the contact solver)",
                [load_mesh](Config& cfg) -> std::unique_ptr<Component> {
                  return std::make_unique<ContactSolver>(cfg, load_mesh);
                },
                "", ""});
}

}  // namespace tactus::physics
