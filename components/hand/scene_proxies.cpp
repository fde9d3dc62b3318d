#include "components/hand/scene_proxies.h"

#include "components/hand/hand_model.h"

namespace tactus::hand {
namespace {

// The model of the scene's hand, with every joint at zero (the flat pose), in H.
HandModel flat_model(const physics::HandSpec& spec) {
  HandDimensions dims;
  dims.length_m = spec.length_m;
  dims.breadth_m = spec.breadth_m;
  dims.side = spec.left ? devices::Hand::kLeft : devices::Hand::kRight;
  return HandModel(dims);  // the constructor leaves it flat
}

// The articulated joints: the model's joint (and the second pin of a two-DOF joint, or -1),
// the link it is mounted on and the link it moves.
struct Articulated {
  int first, second, mounted, moved;
};
constexpr std::array<Articulated, 15> kArticulated = {{
    {kThumbMetacarpalRot, kThumbMetacarpalAbd, kPalm, kThumbMetacarpal},
    {kThumbProximalFlex, -1, kThumbMetacarpal, kThumbProximal},
    {kThumbDistalFlex, -1, kThumbProximal, kThumbDistal},
    {kIndexProximalAbd, kIndexProximalFlex, kPalm, kIndexProximal},
    {kIndexIntermediateFlex, -1, kIndexProximal, kIndexIntermediate},
    {kIndexDistalFlex, -1, kIndexIntermediate, kIndexDistal},
    {kMiddleProximalFlex, -1, kPalm, kMiddleProximal},
    {kMiddleIntermediateFlex, -1, kMiddleProximal, kMiddleIntermediate},
    {kMiddleDistalFlex, -1, kMiddleIntermediate, kMiddleDistal},
    {kRingProximalAbd, kRingProximalFlex, kPalm, kRingProximal},
    {kRingIntermediateFlex, -1, kRingProximal, kRingIntermediate},
    {kRingDistalFlex, -1, kRingIntermediate, kRingDistal},
    {kLittleProximalAbd, kLittleProximalFlex, kLittleMetacarpal, kLittleProximal},
    {kLittleIntermediateFlex, -1, kLittleProximal, kLittleIntermediate},
    {kLittleDistalFlex, -1, kLittleIntermediate, kLittleDistal},
}};

}  // namespace

std::vector<physics::Body> proxy_bodies(const physics::HandSpec& spec) {
  const HandModel model = flat_model(spec);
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

physics::HandArticulation articulation(const physics::HandSpec& spec) {
  using A = physics::HandArticulation;
  const HandModel model = flat_model(spec);
  const auto& proxies = model.proxies();
  std::array<int, kLinkCount> proxy_of{};  // the little metacarpal rides on the palm (0)
  A a;
  for (size_t i = 0; i < proxies.size(); ++i) {
    const int link = proxies[i].link;
    proxy_of[static_cast<size_t>(link)] = static_cast<int>(i);
    const std::string& n = model.link_name(link);
    a.bone.push_back(link == kPalm                  ? A::kPalm
                     : link == kThumbMetacarpal     ? A::kMetacarpal
                     : n.ends_with("_proximal")     ? A::kProximal
                     : n.ends_with("_intermediate") ? A::kIntermediate
                                                    : A::kDistal);
  }
  for (int l = 0; l < kLinkCount; ++l) {
    const int p = proxy_of[static_cast<size_t>(l)];
    a.link_proxy.push_back(p);
    a.X_proxy_link.push_back(relative(model.proxy_pose(p), model.link_pose(l)));
  }
  for (const Articulated& j : kArticulated) {
    const devices::Pose& X_HM = model.link_pose(j.mounted);
    const JointInfo& first = model.joints()[static_cast<size_t>(j.first)];
    physics::HandJointSpec s;
    s.name = std::string(first.name);
    s.parent = proxy_of[static_cast<size_t>(j.mounted)];
    s.child = proxy_of[static_cast<size_t>(j.moved)];
    s.axes = j.second < 0 ? 1 : 2;
    s.anchor_m = transform(X_HM, first.origin);
    for (int k = 0; k < s.axes; ++k) {
      // A second pin's axis is given in the intermediate frame, which is the mounted link's
      // frame at the flat pose.
      const JointInfo& pin = model.joints()[static_cast<size_t>(k == 0 ? j.first : j.second)];
      s.axis[static_cast<size_t>(k)] = rotate(X_HM.q, pin.axis);
      s.lo_rad[static_cast<size_t>(k)] = pin.min_rad;
      s.hi_rad[static_cast<size_t>(k)] = pin.max_rad;
    }
    a.joints.push_back(std::move(s));
  }
  return a;
}

}  // namespace tactus::hand
