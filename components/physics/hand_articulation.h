// The articulation of a scene hand (docs/scenes.md, "Simulated hand"): how its proxy bodies are
// jointed when physics.ode simulates the hand (`hand_mode: simulated`), which bone each body is,
// and where each of the hand model's 17 link frames sits in its body. Plain data in the wrist
// frame H at the flat pose (every joint at zero), supplied by the hand model
// (hand/scene_proxies.h) through SceneLoaders, so that physics does not depend on the hand.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "components/geometry/spatial.h"

namespace tactus::physics {

struct HandSpec;

// One joint between two proxy bodies of a hand: a hinge (one axis) or two pins through one
// point (the model's two-DOF joints: the first axis turns with the parent, the second with the
// child, perpendicular to it).
struct HandJointSpec {
  std::string name;            // the model's joint (the first pin of a two-DOF joint)
  int parent = 0, child = 0;   // proxy indices within the hand (0 is the palm)
  int axes = 1;                // 1 or 2
  Vec3 anchor_m{0, 0, 0};      // joint centre in H, flat pose
  std::array<Vec3, 2> axis{};  // unit axes in H, flat pose (axis[1] unused for a hinge)
  std::array<double, 2> lo_rad{}, hi_rad{};  // limits per axis, from the flat pose
};

struct HandArticulation {
  // What each proxy is: 0 palm, 1 metacarpal (the thumb's), 2 proximal, 3 intermediate,
  // 4 distal phalanx.
  enum Bone { kPalm, kMetacarpal, kProximal, kIntermediate, kDistal };
  std::vector<int> bone;              // per proxy
  std::vector<HandJointSpec> joints;  // parents before children
  std::vector<int> link_proxy;        // per link (HandModel::LinkId order): its proxy body
  std::vector<Pose> X_proxy_link;     // per link: the link frame in its proxy body's frame
};

using HandArticulator = std::function<HandArticulation(const HandSpec& hand)>;

}  // namespace tactus::physics
