// Friction anchors: static friction that holds a resting contact where it began (docs/scenes.md,
// "Friction anchors").
//
// QuickStep's friction rows only target zero relative velocity, so what they miss in one step
// (20 iterations do not converge on a stack) is never taken back: a tower of boxes creeps by a
// random walk of these slips. An anchor remembers, for a pair of touching bodies that are not
// sliding, the pose of one relative to the other when the contact began; each step every
// contact point's slip s since then (the displacement along the surface of the material point
// now at the contact, from where it would be at the anchored pose) gets a friction row along s
// whose target velocity is −kGain · s / h. The row keeps ODE's bound mu × normal force, so a push
// that beats friction still slides the body. Rolling without slipping has no slip to first
// order (the material point at the contact is at rest); the pair also re-anchors once the
// bodies have turned by kMaxTurn_rad against each other, which leaves the second order (a
// ball's r (θ − sin θ)) below 1 µm, so a rolling ball is not braked.
// A pair forgets its anchor when it stops touching or slides faster than kSlipSpeed_m_s, and
// re-anchors where it is when a slip exceeds kMaxSlip_m (what it may spring back by).
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include <ode/ode.h>

#include "components/kernel/bytes.h"

namespace tactus::physics {

class FrictionAnchors {
 public:
  // The gain, the sliding speed and the slip bound of the header comment.
  static constexpr double kGain = 0.5;
  static constexpr double kSlipSpeed_m_s = 0.05;
  static constexpr double kMaxSlip_m = 0.001;
  static constexpr double kMaxTurn_rad = 0.05;

  // A step begins: pairs not touched before end_step() forget their anchors.
  void begin_step();
  // The pair of scene geoms (g1, g2) touches at `n` contacts, b1 and b2 their bodies (one may
  // be null: static geometry). Returns whether it is anchored this step (false: it slides).
  bool touch(int g1, int g2, dBodyID b1, dBodyID b2, const dContactGeom* contacts, size_t n);
  // For contact k of the pair touch() last anchored (b1 its first body): the friction direction
  // along the slip and its target velocity, for step h. A contact without slip keeps its fdir1.
  void apply(size_t k, dBodyID b1, dContact& ct, double h) const;
  void end_step();

  void save(ByteWriter& w) const;
  void load(ByteReader& r);

 private:
  struct Anchor {
    std::array<double, 3> p{};  // the anchored body's position in the other's frame
    std::array<double, 9> R{};  // its rotation in the other's frame (row-major)
    bool touched = false;
  };
  std::map<std::pair<int, int>, Anchor> anchors_;
  std::vector<std::array<double, 3>> slips_;  // touch()'s pair: each contact's slip
};

}  // namespace tactus::physics
