#include "components/hand/scene_proxies.h"

#include <Eigen/Geometry>

#include "components/hand/hand_model.h"

namespace tactus::hand {

std::vector<physics::Body> proxy_bodies(const physics::HandSpec& spec) {
  HandDimensions dims;
  dims.length_m = spec.length_m;
  dims.breadth_m = spec.breadth_m;
  dims.side = spec.left ? devices::Hand::kLeft : devices::Hand::kRight;
  HandModel model(dims);
  model.set_state({});
  const Eigen::Quaterniond q_WH(spec.wrist.q[0], spec.wrist.q[1], spec.wrist.q[2], spec.wrist.q[3]);
  const Eigen::Vector3d p_WH(spec.wrist.p_m[0], spec.wrist.p_m[1], spec.wrist.p_m[2]);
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
    const devices::Pose& X_HP = model.proxy_pose(static_cast<int>(i));
    const Eigen::Vector3d p_W =
        p_WH + q_WH * Eigen::Vector3d(X_HP.p_m[0], X_HP.p_m[1], X_HP.p_m[2]);
    const Eigen::Quaterniond q_W =
        (q_WH * Eigen::Quaterniond(X_HP.q[0], X_HP.q[1], X_HP.q[2], X_HP.q[3])).normalized();
    b.pose.p_m = {p_W.x(), p_W.y(), p_W.z()};
    b.pose.q = {q_W.w(), q_W.x(), q_W.y(), q_W.z()};
    bodies.push_back(std::move(b));
  }
  return bodies;
}

}  // namespace tactus::hand
