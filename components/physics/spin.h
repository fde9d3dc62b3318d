// Torque-free rotation that keeps its angular momentum (docs/scenes.md, "Rotation").
//
// A rigid body with no joint, no contact and no input torque in a step is torque-free about its
// centre of mass, so its angular momentum L = I_W ω in W (I_W = R I Rᵀ) is constant. ODE's
// first-order update of ω (its gyroscopic term included) gains about 1 % of |L| in 3 s for a
// box tumbling about its intermediate axis at 5 ms; taking ω = I_W'⁻¹ L from the new
// orientation R' after the step keeps L to rounding. Bodies with a joint or a contact joint,
// a torque on their input (a held object's coupling: the wrench changes L), kinematic,
// sleeping and isotropic bodies (a sphere or a cube: L ∥ ω, nothing to correct) are left to
// ODE.
#pragma once

#include <array>
#include <vector>

#include <ode/ode.h>

namespace tactus::physics {

class SpinKeeper {
 public:
  // Before the step (its contact joints attached, its forces added): L of every free body.
  void before(const std::vector<dBodyID>& bodies);
  // After the step: ω = I_W⁻¹ L for the bodies before() kept.
  void after() const;

 private:
  struct Kept {
    dBodyID body;
    std::array<double, 3> L;
  };
  std::vector<Kept> kept_;
};

}  // namespace tactus::physics
