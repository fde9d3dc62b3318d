#include "tools/app/registry.h"

#include "components/devices/contracts.h"
#include "components/grasp/register.h"
#include "components/hand/register.h"
#include "components/hand/scene_proxies.h"
#include "components/haptics/register.h"
#include "components/kernel/register.h"
#include "components/physics/register.h"
#include "components/signal/register.h"
#include "hw/register.h"
#include "models/devices/register.h"
#include "models/scene/import.h"
#include "models/users/register.h"
#include "viz/register.h"

namespace tactus::app {

physics::SceneLoaders scene_loaders() {
  return {[](const std::string& path, double scale) {
            return models::node_meshes(models::import_model(path, scale));
          },
          hand::proxy_bodies, hand::articulation};
}

Registry make_registry() {
  Registry reg;
  const physics::SceneLoaders loaders = scene_loaders();
  register_kernel(reg);
  signal::register_signal(reg);
  devices::register_devices(reg);
  devices::register_models(reg);
  hw::register_hw(reg);
  haptics::register_haptics(reg);
  hand::register_hand(reg);
  grasp::register_grasp(reg, loaders);
  physics::register_physics(reg, loaders);
  users::register_users(reg, loaders);
  viz::register_viz(reg, loaders);
  return reg;
}

}  // namespace tactus::app
