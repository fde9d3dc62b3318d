// The hand's collision proxies as bodies of a physics scene (a scene file's `hands:` entry,
// physics/scene.h): one kinematic body per HandModel proxy, in the model's proxy order, named
// "<hand>_<proxy>" (hand_palm, hand_thumb_metacarpal, ..., hand_little_distal), with the proxy's
// shape (a capsule of its radius and segment length along its local z, or the palm box), its
// region, the hand's material, and its pose in W for the flat hand (every joint at zero) with
// the wrist frame H at the hand's `wrist` pose. hand.kinematics' `proxies` output drives them.
#pragma once

#include <vector>

#include "components/physics/scene.h"

namespace tactus::hand {

std::vector<physics::Body> proxy_bodies(const physics::HandSpec& hand);

// The same proxies' articulation for physics.ode's simulated hand (physics/hand_articulation.h):
// one joint per finger joint of the model between the proxies of its links, in H at the flat
// pose with the model's axes and limits (the two-DOF thumb CMC and finger MCPs as two pins);
// the middle MCP has no abduction. The palm arch is not articulated: the little metacarpal
// link rides on the palm body at its flat pose, and the little MCP is a joint of the palm.
physics::HandArticulation articulation(const physics::HandSpec& hand);

}  // namespace tactus::hand
