// The mass and inertia grasp.coupling uses for a held body: the body alone, or the compound of
// the bodies jointed to it (coupling.h, parameter `compound`).
//
// The compound of body b is b and every dynamic body reached from it through scene joints
// (physics::Joint) whose two ends are dynamic bodies; a joint to the world (-1), to static
// geometry or to a kinematic body is not followed, so a handle hinged to the world does not
// carry the world, and two trays on one table stay apart. Measured at the scene's initial
// pose (exact for fixed joints; for hinges and sliders the inertia of that configuration):
//   M = Σ m_i   (c_i the centre of mass of body i in W),
//   J_b = Σ [R_i I_i R_iᵀ + m_i (|d_i|² 1 − d_i d_iᵀ)],  d_i = c_i − p_b
// i.e. the inertia about b's own centre of mass p_b (the point the coupling's wrench acts at),
// returned in b's body axes so that it turns with b. Each body's own share (m_i, R_i I_i R_iᵀ
// about c_i, d_i) is returned too, in the same axes: the coupling gives each body its own
// weight and release wrench (coupling.h).
#pragma once

#include <vector>

#include "components/devices/types.h"
#include "components/grasp/impedance.h"
#include "components/physics/scene.h"

namespace tactus::grasp {

// One body of a compound: its scene index, mass, inertia about its own centre of mass and that
// centre of mass from the held body's (both in the held body's axes).
struct CompoundPart {
  int body = -1;
  double mass_kg = 0;
  Mat3 I_kg_m2{};
  Vec3 d_m{};
};

struct CompoundInertia {
  double mass_kg = 0;
  Mat3 I_kg_m2{};                   // about the held body's centre of mass, its body axes
  std::vector<CompoundPart> parts;  // the held body first (d = 0)
};

// `jointed` false: the body alone (physics::mass_inertia, one part).
CompoundInertia compound_inertia(const physics::Scene& scene, int body, bool jointed);

}  // namespace tactus::grasp
