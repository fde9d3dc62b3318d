#include "components/register_all.h"

#include "components/devices/contracts.h"
#include "models/devices/register.h"
#include "components/grasp/register.h"
#include "components/hand/register.h"
#include "components/hand/scene_proxies.h"
#include "components/haptics/register.h"
#include "hw/register.h"
#include "components/kernel/replay.h"
#include "components/physics/register.h"
#include "models/scene/import.h"
#include "components/signal/register.h"

namespace tactus {

physics::SceneLoaders scene_loaders() {
  return {[](const std::string& path, double scale) {
            return models::node_meshes(models::import_model(path, scale));
          },
          hand::proxy_bodies};
}

void register_all(Registry& reg) {
  reg.add_type<bool>();
  reg.add_type<double>();
  reg.add_type<float>();
  reg.add_type<int32_t>();
  reg.add_type<int64_t>();
  reg.add_type<uint8_t>();
  reg.add_type<uint32_t>();
  reg.add_type<uint64_t>();
  reg.add<Replay>("replay", "plays back a journal in place of the instance that recorded it");
  signal::register_components(reg);
  devices::register_contracts(reg);
  devices::register_device_models(reg);
  hw::register_adapters(reg);
  haptics::register_haptics(reg);
  hand::register_hand(reg);
  grasp::register_grasp(reg, scene_loaders());
  physics::register_components(reg, scene_loaders());
}

}  // namespace tactus
