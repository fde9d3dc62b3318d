// OdeWorld's contact joints (ode_world.h): each contact's surface parameters (the material
// pair's friction, softness at the step and bounce), its first friction direction, friction
// anchors for resting pairs, and the joint attached for one step.
#include <cmath>
#include <cstddef>

#include "components/physics/contact_model.h"
#include "components/physics/ode_world.h"

namespace tactus::physics {
namespace {

// Below this tangential speed a contact counts as resting for the friction direction.
constexpr double kSlipSpeed_m_s = 1e-3;
// How deep a speculative contact lets a hand body arrive (WorldParams::hand_margin_m): a body
// stopped exactly at the surface would stay a gap of rounding away, touching but never felt.
constexpr double kTouch_m = 1e-4;

}  // namespace

const Material& OdeWorld::pair(int g1, int g2) const {
  const auto m1 = static_cast<size_t>(scene_.bodies[static_cast<size_t>(g1)].material);
  const auto m2 = static_cast<size_t>(scene_.bodies[static_cast<size_t>(g2)].material);
  return pair_[m1 * scene_.materials.size() + m2];
}

ErpCfm OdeWorld::softness(size_t index, double h) const {
  const RawContact& c = raw_[index];
  const Material& m = pair(c.g1, c.g2);
  if (m.softness == Material::kErpCfm) return {m.soft_erp, m.soft_cfm};
  if (m.softness == Material::kSpring) return erp_cfm({m.stiffness_N_m, m.damping_N_s_m}, h);
  // The pair's reduced mass, shared by its contacts of this step (contiguous in raw_).
  double inv_mass = 0;
  for (const int g : {c.g1, c.g2})
    if (static_cast<size_t>(g) < mass_.size() && mass_[static_cast<size_t>(g)] > 0)
      inv_mass += 1.0 / mass_[static_cast<size_t>(g)];
  size_t first = index, last = index + 1;
  auto same = [&](size_t k) { return raw_[k].g1 == c.g1 && raw_[k].g2 == c.g2; };
  while (first > 0 && same(first - 1)) --first;
  while (last < raw_.size() && same(last)) ++last;
  const double m_kg = 1.0 / (inv_mass * static_cast<double>(last - first));
  return erp_cfm(spring_from_frequency(m.contact_frequency_Hz, m.contact_damping_ratio, m_kg), h);
}

void OdeWorld::set_surface(dContact& ct, size_t index, double h) const {
  const RawContact& c = raw_[index];
  const Material& m = pair(c.g1, c.g2);
  ct.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM | dContactFDir1;
  ct.surface.mu = m.mu;
  const ErpCfm soft = softness(index, h);
  ct.surface.soft_erp = soft.erp;
  ct.surface.soft_cfm = soft.cfm;
  if (m.rolling_resistance_m > 0 || m.spin_resistance_m > 0) {  // torques ≤ δ × normal force
    ct.surface.mode |= dContactRolling | dContactAxisDep;       // AxisDep: mu2, rho2, rhoN
    ct.surface.mu2 = m.mu;
    ct.surface.rho = ct.surface.rho2 = m.rolling_resistance_m;
    ct.surface.rhoN = m.spin_resistance_m;
  }
  if (c.speculative) {  // still apart by -depth: approach at most to kTouch_m deep this step
    ct.surface.mode |= dContactMotionN;
    ct.surface.motionN = (c.geom.depth - kTouch_m) / h;
    return;
  }
  // A kinematic body (a hand) is driven through what it touches: a rigid impact row against
  // it would fight a grasp's squeeze, so its contacts keep ODE's bounce.
  const dBodyID b[2] = {dGeomGetBody(c.geom.g1), dGeomGetBody(c.geom.g2)};
  const bool kinematic = (b[0] && dBodyIsKinematic(b[0])) || (b[1] && dBodyIsKinematic(b[1]));
  // Without restitution there is no rebound to shape: the contact stays soft (ODE's).
  if (!m.apex_bounce || kinematic || m.restitution <= 0) {
    if (m.restitution > 0) {
      ct.surface.mode |= dContactBounce;
      ct.surface.bounce = m.restitution;
      ct.surface.bounce_vel = m.bounce_threshold_m_s;
    }
    return;
  }
  // bounce_model apex: the relative normal velocity (positive: separating) and gravity's
  // relative pull along the normal (on the dynamic bodies: static geometry has none).
  const dReal* n = c.geom.normal;
  const dReal* p = c.geom.pos;
  double v_rel = 0, a_n = 0;
  for (int side = 0; side < 2; ++side) {
    if (!b[side]) continue;
    const double sign = side == 0 ? 1.0 : -1.0;
    dVector3 v;
    dBodyGetPointVel(b[side], p[0], p[1], p[2], v);
    v_rel += sign * dot(n, v);
    a_n += sign * dot(n, scene_.gravity_m_s2.data());
  }
  if (-v_rel > m.bounce_threshold_m_s) {
    // An impact: a rigid row (the world's CFM) whose target is the apex rebound velocity.
    ct.surface.mode = (ct.surface.mode & ~dContactSoftCFM) | dContactMotionN;
    ct.surface.soft_erp = 0;
    ct.surface.motionN = apex_rebound_velocity(v_rel, c.geom.depth, a_n, m.restitution, h);
  }
}

dContact OdeWorld::contact_of(const RawContact& c, double h) {
  const dReal* g = scene_.gravity_m_s2.data();
  dContact ct{};
  ct.geom = c.geom;
  set_surface(ct, static_cast<size_t>(&c - raw_.data()), h);
  // Align the first friction direction with the sliding velocity, or with gravity's pull
  // along the surface at rest, so that the friction pyramid bounds the actual slide by
  // mu × normal force (ODE's box-shaped friction would otherwise be up to √2 too strong).
  const dReal* n = c.geom.normal;
  const dBodyID b1 = dGeomGetBody(c.geom.g1), b2 = dGeomGetBody(c.geom.g2);
  dVector3 v1 = {0, 0, 0}, v2 = {0, 0, 0};
  if (b1) dBodyGetPointVel(b1, c.geom.pos[0], c.geom.pos[1], c.geom.pos[2], v1);
  if (b2) dBodyGetPointVel(b2, c.geom.pos[0], c.geom.pos[1], c.geom.pos[2], v2);
  double t[3] = {v1[0] - v2[0], v1[1] - v2[1], v1[2] - v2[2]};
  double tn = t[0] * n[0] + t[1] * n[1] + t[2] * n[2];
  for (int k = 0; k < 3; ++k) t[k] -= tn * n[k];
  double len = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
  if (len < kSlipSpeed_m_s) {  // resting: jitter must not turn the pyramid every step
    tn = g[0] * n[0] + g[1] * n[1] + g[2] * n[2];
    for (int k = 0; k < 3; ++k) t[k] = g[k] - tn * n[k];
    len = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
  }
  if (len >= 1e-9) {
    for (int k = 0; k < 3; ++k) ct.fdir1[k] = t[k] / len;
  } else {
    ct.surface.mode &= ~dContactFDir1;
  }
  return ct;
}

void OdeWorld::attach(const dContact& ct) {
  dJointID j = dJointCreateContact(world_, contact_group_, &ct);
  dJointAttach(j, dGeomGetBody(ct.geom.g1), dGeomGetBody(ct.geom.g2));
}

void OdeWorld::make_joint(size_t i, double h, bool anchor, bool joint, bool& anchored,
                          size_t& in_pair) {
  const RawContact& c = raw_[i];
  if (i == 0 || raw_[i - 1].g1 != c.g1 || raw_[i - 1].g2 != c.g2) {
    anchored = anchor && anchor_pair(i);
    in_pair = 0;
  }
  if (!joint) return;
  dContact ct = contact_of(c, h);
  if (anchored) anchors_.apply(in_pair++, dGeomGetBody(c.geom.g1), ct, h);
  attach(ct);
}

bool OdeWorld::anchor_pair(size_t first) {
  // Hands are driven through what they touch (as for the bounce): their contacts keep ODE's
  // friction; so do kinematic bodies.
  const RawContact& c = raw_[first];
  const size_t g1 = static_cast<size_t>(c.g1), g2 = static_cast<size_t>(c.g2);
  const dBodyID b1 = dGeomGetBody(c.geom.g1), b2 = dGeomGetBody(c.geom.g2);
  if (hand_body_[g1] || hand_body_[g2] || (b1 && dBodyIsKinematic(b1)) ||
      (b2 && dBodyIsKinematic(b2)))
    return false;
  pair_geoms_.clear();
  for (size_t k = first; k < raw_.size() && raw_[k].g1 == c.g1 && raw_[k].g2 == c.g2; ++k)
    pair_geoms_.push_back(raw_[k].geom);
  return anchors_.touch(c.g1, c.g2, b1, b2, pair_geoms_.data(), pair_geoms_.size());
}

}  // namespace tactus::physics
