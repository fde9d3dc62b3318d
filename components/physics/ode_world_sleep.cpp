// OdeWorld's sleep (ode_world.h, WorldParams::sleep_steps): each free body's window of
// stillness, and the touching groups put to sleep together.
#include <cmath>
#include <vector>

#include "components/physics/islands.h"
#include "components/physics/ode_world.h"

namespace tactus::physics {

void OdeWorld::restart_window(size_t i) {
  const dReal* p = dBodyGetPosition(bodies_[i]);
  const dReal* q = dBodyGetQuaternion(bodies_[i]);
  still_[i] = {0, false, {p[0], p[1], p[2]}, {q[0], q[1], q[2], q[3]}};
}

void OdeWorld::update_sleep() {
  // |q0* q| = cos(angle / 2): the window's rotation stays under sleep_angle_rad.
  const double cos_half = std::cos(0.5 * params_.sleep_angle_rad);
  const double d2 = params_.sleep_distance_m * params_.sleep_distance_m;
  if (params_.sleep_steps <= 0) return;
  const size_t nb = bodies_.size();
  std::vector<char>& still = scratch_still_;
  still.assign(nb, 0);
  for (size_t i = 0; i < nb; ++i) {
    const dBodyID b = bodies_[i];
    if (!may_sleep_[i] || !dBodyIsEnabled(b)) continue;
    Stillness& s = still_[i];
    if (s.asleep) {  // woken by ODE: something awake touched it; judge it afresh
      restart_window(i);
      continue;
    }
    const dReal* p = dBodyGetPosition(b);
    const dReal* q = dBodyGetQuaternion(b);
    const double dx = p[0] - s.p[0], dy = p[1] - s.p[1], dz = p[2] - s.p[2];
    const double dot_q = s.q[0] * q[0] + s.q[1] * q[1] + s.q[2] * q[2] + s.q[3] * q[3];
    if (dx * dx + dy * dy + dz * dz > d2 || std::fabs(dot_q) < cos_half) {
      restart_window(i);
      continue;
    }
    if (s.steps < params_.sleep_steps) ++s.steps;
    still[i] = s.steps >= params_.sleep_steps;
  }
  // Bodies touching or joined to each other sleep together or not at all: ODE wakes a whole
  // touching group as soon as one of its bodies is awake.
  Islands is(scratch_root_, nb);
  for (const Contact& c : contacts_) is.join(c.body1, c.body2);
  for (const Joint& j : scene_.joints) is.join(j.body1, j.body2);
  std::vector<char>& group_still = scratch_group_;
  group_still.assign(nb, 1);
  for (size_t i = 0; i < nb; ++i)
    if (dBodyIsEnabled(bodies_[i]) && !still[i]) group_still[is.find(i)] = 0;
  for (size_t i = 0; i < nb; ++i) {
    if (!still[i] || !group_still[is.find(i)]) continue;
    dBodySetLinearVel(bodies_[i], 0, 0, 0);
    dBodySetAngularVel(bodies_[i], 0, 0, 0);
    dBodyDisable(bodies_[i]);
    restart_window(i);
    still_[i].asleep = true;
  }
}

size_t OdeWorld::sleeping() const {
  size_t n = 0;
  for (const dBodyID b : bodies_) n += !dBodyIsEnabled(b);
  return n;
}

}  // namespace tactus::physics
