// OdeWorld's checkpoint state (ode_world.h, save and load): the bodies bit for bit, their sleep
// windows, the friction anchors and the stacks' quiet times.
#include <algorithm>
#include <cstdint>

#include "components/physics/ode_world.h"

namespace tactus::physics {

void OdeWorld::save(ByteWriter& w) const {
  for (const dBodyID b : bodies_) {
    for (const dReal* v : {dBodyGetPosition(b), dBodyGetLinearVel(b), dBodyGetAngularVel(b)})
      for (int k = 0; k < 3; ++k) w.f64(v[k]);
    for (int k = 0; k < 4; ++k) w.f64(dBodyGetQuaternion(b)[k]);
    for (int k = 0; k < 12; ++k) w.f64(dBodyGetRotation(b)[k]);
  }
  for (size_t i = 0; i < bodies_.size(); ++i) {
    w.u8(dBodyIsEnabled(bodies_[i]) ? 1 : 0);
    w.u32(static_cast<uint32_t>(still_[i].steps));
    w.u8(still_[i].asleep ? 1 : 0);
    for (double x : still_[i].p) w.f64(x);
    for (double x : still_[i].q) w.f64(x);
  }
  if (anchors_in_use()) anchors_.save(w);
  if (params_.stack_substeps > 1)
    for (const double q : quiet_s_) w.f64(q);
}

void OdeWorld::load(ByteReader& r) {
  for (const dBodyID b : bodies_) {
    double p[3], v[3], w[3], q[4], R[12];
    for (double* x : {p, v, w})
      for (int k = 0; k < 3; ++k) x[k] = r.f64();
    for (double& x : q) x = r.f64();
    for (double& x : R) x = r.f64();
    dBodySetPosition(b, p[0], p[1], p[2]);
    dBodySetQuaternion(b, q);  // marks the body and its geoms as moved
    // dBodyGetQuaternion/dBodyGetRotation point at the body's own storage; writing the saved
    // bits back undoes the setter's renormalisation.
    std::copy(q, q + 4, const_cast<dReal*>(dBodyGetQuaternion(b)));
    std::copy(R, R + 12, const_cast<dReal*>(dBodyGetRotation(b)));
    dBodySetLinearVel(b, v[0], v[1], v[2]);
    dBodySetAngularVel(b, w[0], w[1], w[2]);
  }
  for (size_t i = 0; i < bodies_.size(); ++i) {
    if (r.u8())
      dBodyEnable(bodies_[i]);
    else
      dBodyDisable(bodies_[i]);
    still_[i].steps = static_cast<int32_t>(r.u32());
    still_[i].asleep = r.u8() != 0;
    for (double& x : still_[i].p) x = r.f64();
    for (double& x : still_[i].q) x = r.f64();
  }
  if (anchors_in_use()) anchors_.load(r);
  if (params_.stack_substeps > 1)
    for (double& q : quiet_s_) q = r.f64();
  cached_pairs_.clear();
}

}  // namespace tactus::physics
