#include "components/hand/scene_proxies.h"

#include "components/hand/hand_model.h"

namespace tactus::hand {

std::vector<physics::Body> proxy_bodies(const physics::HandSpec& spec) {
  HandDimensions dims;
  dims.length_m = spec.length_m;
  dims.breadth_m = spec.breadth_m;
  dims.side = spec.left ? devices::Hand::kLeft : devices::Hand::kRight;
  HandModel model(dims);
  model.set_state({});
  std::vector<physics::Body> bodies;
  const auto& proxies = model.proxies();
  for (size_t i = 0; i < proxies.size(); ++i) {
    const HandModel::Proxy& p = proxies[i];
    physics::Body b;
    b.name = spec.name + "_" + p.name;
    b.kinematic = true;
    b.material = spec.material;
    b.region = p.region;
    if (p.shape == HandModel::Proxy::kCapsule) {
      b.shape.kind = physics::Shape::kCapsule;
      b.shape.radius_m = p.size[0];
      b.shape.length_m = 2 * p.size[1];
    } else {
      b.shape.kind = physics::Shape::kBox;
      b.shape.size_m = {2 * p.size[0], 2 * p.size[1], 2 * p.size[2]};
    }
    b.pose = compose(spec.wrist, model.proxy_pose(static_cast<int>(i)));  // X_WP = X_WH X_HP
    bodies.push_back(std::move(b));
  }
  return bodies;
}

}  // namespace tactus::hand
