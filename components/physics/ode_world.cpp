#include "components/physics/ode_world.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "components/physics/contact_model.h"
#include "components/physics/islands.h"
#include "components/physics/mesh_hand_contact.h"
#include "components/physics/ode_world_build.h"
#include "components/physics/substeps.h"

namespace tactus::physics {
namespace {

// Below this tangential speed a contact counts as resting for the friction direction.
constexpr double kSlipSpeed_m_s = 1e-3;
// How deep a speculative contact lets a hand body arrive (WorldParams::hand_margin_m): a body
// stopped exactly at the surface would stay a gap of rounding away, touching but never felt.
constexpr double kTouch_m = 1e-4;
// Bodies whose bounding boxes come this close are neighbours in a stack's height
// (classify_islands).
constexpr double kNear_m = 1e-3;
// How many contacts a hand-mesh pair asks ODE for before keeping the pair's max_contacts.
constexpr int kMeshCandidates = 64;

// The shape grown by `margin_m` all round (a box's corners stay square: a little more than
// the margin there).
Shape grown(Shape s, double margin_m) {
  s.radius_m += margin_m;
  if (s.kind == Shape::kCylinder) s.length_m += 2 * margin_m;
  for (double& x : s.size_m) x += 2 * margin_m;
  return s;
}

double dot(const dReal* a, const double* b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

}  // namespace

MassInertia mass_inertia(const Body& b) {
  geometry::MassProperties mp;
  if (b.shape.kind == Shape::kMesh)
    mp = geometry::mass_properties(b.shape.mesh, b.density_kg_m3, "body '" + b.name + "'");
  double min_radius = 0;
  const dMass m = ode_build::shape_mass(b, mp, min_radius);
  MassInertia out{m.mass, {}};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.I_kg_m2[3 * r + c] = m.I[4 * r + c];
  return out;
}

OdeWorld::OdeWorld(const Scene& scene, const WorldParams& params) : scene_(scene), params_(params) {
  world_ = ode_build::create_world(scene.gravity_m_s2, params);
  space_ = dSimpleSpaceCreate(nullptr);  // iterates in insertion order: deterministic
  contact_group_ = dJointGroupCreate(0);
  pair_ = ode_build::combined_materials(scene);
  const size_t n = scene.bodies.size();
  geoms_.resize(n);
  region_.resize(n);
  hand_body_.assign(n, 0);
  for (const HandSpec& h : scene.hands)
    for (int k = 0; k < h.body_count; ++k) hand_body_[static_cast<size_t>(h.first_body + k)] = 1;
  for (size_t i = 0; i < n; ++i) {
    const Body& b = scene.bodies[i];
    const geometry::MassProperties mp = ode_build::mesh_mass_properties(b);
    dTriMeshDataID mesh = nullptr;
    if (b.shape.kind == Shape::kMesh) {
      auto& vertices_m = mesh_vertices_.emplace_back();
      auto& indices = mesh_indices_.emplace_back();
      mesh = mesh_data_.emplace_back(ode_build::create_trimesh_data(b, mp, vertices_m, indices));
    }
    const bool grow = hand_body_[i] && params.hand_margin_m > 0 && b.shape.kind != Shape::kMesh;
    geoms_[i] = ode_build::create_geom(
        space_, grow ? grown(b.shape, params.hand_margin_m) : b.shape, mesh, i);
    exact_.push_back(grow ? ode_build::create_geom(nullptr, b.shape, mesh, i) : nullptr);
    region_[i] = b.region;
    if (b.is_static) {
      ode_build::place_static_geom(geoms_[i], b);
      continue;
    }
    const ode_build::CreatedBody body = ode_build::create_body(world_, b, mp, geoms_[i]);
    if (exact_[i]) dGeomSetBody(exact_[i], body.body);
    bodies_.push_back(body.body);
    min_radius_.push_back(body.min_radius_m);
    mass_.push_back(body.mass_kg);
    max_radius_.push_back(ccd::max_radius_m(b, mp));
  }
  for (const Joint& j : scene.joints)
    joints_.push_back(ode_build::create_joint(world_, j, bodies_));
  driven_.resize(bodies_.size());
  for (size_t i = 0; i < bodies_.size(); ++i) driven_[i] = scene.bodies[i].kinematic;
  for (const Joint& j : scene.joints)
    for (const int b : {j.body1, j.body2})
      if (b >= 0) driven_[static_cast<size_t>(b)] = 1;
  for (const AxialSpring& sp : scene.springs) driven_[static_cast<size_t>(sp.body)] = 1;
  set_disabled_pairs({});
  may_sleep_ = ode_build::may_sleep(scene, bodies_.size(), params.sleep_steps);
  still_.resize(bodies_.size());
  for (size_t i = 0; i < bodies_.size(); ++i) restart_window(i);
  quiet_s_.assign(bodies_.size(), kRubbleQuiet_s);  // at the start every body counts as settled
}

void OdeWorld::set_disabled_pairs(const std::vector<std::array<int32_t, 2>>& pairs) {
  const size_t n = geoms_.size();
  // Bodies whose pair changes state may now fall or be pushed: wake them.
  auto wake = [&](int i) {
    if (i >= 0 && static_cast<size_t>(i) < bodies_.size()) {
      dBodyEnable(bodies_[static_cast<size_t>(i)]);
      if (!still_.empty()) restart_window(static_cast<size_t>(i));
    }
  };
  for (const auto& p : runtime_pairs_) wake(p[0]), wake(p[1]);
  excluded_.assign(n * n, 0);
  unpushed_.assign(n * n, 0);
  auto off = [&](std::vector<char>& matrix, int a, int b) {
    if (a < 0 || b < 0 || static_cast<size_t>(a) >= n || static_cast<size_t>(b) >= n)
      throw std::out_of_range("body pair [" + std::to_string(a) + ", " + std::to_string(b) +
                              "] is outside the scene's " + std::to_string(n) + " bodies");
    matrix[static_cast<size_t>(a) * n + static_cast<size_t>(b)] = 1;
    matrix[static_cast<size_t>(b) * n + static_cast<size_t>(a)] = 1;
  };
  for (const auto& p : scene_.no_collide) off(excluded_, p[0], p[1]);
  for (const auto& p : pairs) off(unpushed_, p[0], p[1]), wake(p[0]), wake(p[1]);
  runtime_pairs_ = pairs;
}

OdeWorld::~OdeWorld() {
  dJointGroupDestroy(contact_group_);
  dSpaceDestroy(space_);  // destroys its geoms
  for (const dGeomID g : exact_)
    if (g) dGeomDestroy(g);
  for (auto d : mesh_data_) dGeomTriMeshDataDestroy(d);
  dWorldDestroy(world_);  // destroys bodies and joints
}

BodyState OdeWorld::state(size_t i) const {
  const dBodyID b = bodies_[i];
  const dReal* p = dBodyGetPosition(b);
  const dReal* q = dBodyGetQuaternion(b);
  const dReal* v = dBodyGetLinearVel(b);
  const dReal* w = dBodyGetAngularVel(b);
  return {{p[0], p[1], p[2]}, {q[0], q[1], q[2], q[3]}, {v[0], v[1], v[2]}, {w[0], w[1], w[2]}};
}

void OdeWorld::set_state(size_t i, const BodyState& s) {
  const dBodyID b = bodies_[i];
  dBodySetPosition(b, s.p_m[0], s.p_m[1], s.p_m[2]);
  const dQuaternion q = {s.q[0], s.q[1], s.q[2], s.q[3]};
  dBodySetQuaternion(b, q);
  dBodySetLinearVel(b, s.v_m_s[0], s.v_m_s[1], s.v_m_s[2]);
  dBodySetAngularVel(b, s.w_rad_s[0], s.w_rad_s[1], s.w_rad_s[2]);
}

void OdeWorld::add_wrench(size_t i, const Wrench& w) {
  const bool zero = w.f_N == std::array<double, 3>{} && w.tau_N_m == std::array<double, 3>{};
  if (zero) return;
  dBodyEnable(bodies_[i]);  // a pushed body wakes up
  restart_window(i);
  dBodyAddForce(bodies_[i], w.f_N[0], w.f_N[1], w.f_N[2]);
  dBodyAddTorque(bodies_[i], w.tau_N_m[0], w.tau_N_m[1], w.tau_N_m[2]);
}

void OdeWorld::apply_springs() {
  for (size_t i = 0; i < scene_.joints.size(); ++i) {
    const Joint& j = scene_.joints[i];
    if (j.spring_k == 0 && j.spring_c == 0) continue;
    const dJointID id = joints_[i];
    if (j.kind == Joint::kSlider) {
      const double x = dJointGetSliderPosition(id), v = dJointGetSliderPositionRate(id);
      dJointAddSliderForce(id, -j.spring_k * (x - j.spring_x0) - j.spring_c * v);
    } else if (j.kind == Joint::kHinge) {
      const double a = dJointGetHingeAngle(id), w = dJointGetHingeAngleRate(id);
      dJointAddHingeTorque(id, -j.spring_k * (a - j.spring_x0) - j.spring_c * w);
    }
  }
  for (const AxialSpring& sp : scene_.springs) {
    const dBodyID b = bodies_[static_cast<size_t>(sp.body)];
    const double x = dot(dBodyGetPosition(b), sp.axis.data());
    const double v = dot(dBodyGetLinearVel(b), sp.axis.data());
    const double f = sp.force0_N + sp.k_N_m * (sp.x0_m - x) - sp.c_N_s_m * v;
    dBodyAddForce(b, f * sp.axis[0], f * sp.axis[1], f * sp.axis[2]);
  }
}

const Material& OdeWorld::pair(int g1, int g2) const {
  const auto m1 = static_cast<size_t>(scene_.bodies[static_cast<size_t>(g1)].material);
  const auto m2 = static_cast<size_t>(scene_.bodies[static_cast<size_t>(g2)].material);
  return pair_[m1 * scene_.materials.size() + m2];
}

void OdeWorld::collide(dGeomID a, dGeomID b) {
  const dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
  if (!ba && !bb) return;  // static against static
  const int ia = static_cast<int>(reinterpret_cast<intptr_t>(dGeomGetData(a)));
  const int ib = static_cast<int>(reinterpret_cast<intptr_t>(dGeomGetData(b)));
  const bool ka = !ba || dBodyIsKinematic(ba), kb = !bb || dBodyIsKinematic(bb);
  // Nothing dynamic: no force can result. A hand body touching other geometry is still felt:
  // its contacts are reported without a contact joint; hand bodies among themselves are not.
  // Pairs switched off at run time are felt the same way: reported, pushing nothing.
  const size_t pair_index = static_cast<size_t>(ia) * geoms_.size() + static_cast<size_t>(ib);
  if (excluded_[pair_index]) return;
  // Bodies of hands never collide with each other, kinematic (below) or simulated.
  if (hand_body_[static_cast<size_t>(ia)] && hand_body_[static_cast<size_t>(ib)]) return;
  if (ka && kb &&
      (region_[static_cast<size_t>(ia)] >= 0) == (region_[static_cast<size_t>(ib)] >= 0))
    return;
  if (ba && bb && dAreConnectedExcluding(ba, bb, dJointTypeContact)) return;
  const bool sense_only = (ka && kb) || unpushed_[pair_index];
  const dGeomID exact_a = exact_[static_cast<size_t>(ia)],
                exact_b = exact_[static_cast<size_t>(ib)];
  const double margin_m = exact_a || exact_b ? params_.hand_margin_m : 0.0;
  // A grown hand geom against a mesh: ODE's depth less the growth is the hand's own on faces
  // and edges, but a triangle the capsule crosses can give a depth far beyond the overlap (a
  // 12.6 mm contact beside 0.8 mm ones, traced on the bunny), which kicks the object, and an
  // internal edge of a flat part a tilted axis. Each contact's depth is at most the exact
  // geom's overlap with its triangle along the normal or the face normal (mesh_hand_contact.h),
  // the contact taking the axis of the least; a triangle the hand's core lies behind (the far
  // side of a thin part: a 12.4 mm contact on a held bunny) is left out.
  const bool mesh_a = dGeomGetClass(a) == dTriMeshClass, mesh_b = dGeomGetClass(b) == dTriMeshClass;
  const dGeomID hand_exact = mesh_b ? exact_a : mesh_a ? exact_b : nullptr;
  const Material& m = pair(ia, ib);
  // ODE's trimesh colliders stop at the buffer's size, in the order they meet triangles: a
  // grown geom meets many, so a hand-mesh pair asks for kMeshCandidates and keeps the deepest.
  const int wanted = hand_exact ? std::max(m.max_contacts, kMeshCandidates) : m.max_contacts;
  scratch_.resize(static_cast<size_t>(wanted));
  const int n = dCollide(a, b, wanted, scratch_.data(), sizeof(dContactGeom));
  // Pairs arrive in canonical order (lower scene index first); within a pair, order the few
  // contacts by position, then depth.
  const size_t first = raw_.size();
  for (int k = 0; k < n; ++k) {
    dContactGeom cg = scratch_[static_cast<size_t>(k)];
    // ODE's cylinder-sphere test gives a NaN normal for a sphere whose centre lies on the
    // cylinder's axis inside it: a contact without a direction pushes nothing (and NaN in a
    // contact joint would end the step in ODE's abort), so it is left out.
    if (!std::isfinite(cg.normal[0] + cg.normal[1] + cg.normal[2] + cg.depth)) continue;
    if (cg.g1 != a) {  // keep the normal pointing from b into a
      std::swap(cg.g1, cg.g2);
      std::swap(cg.side1, cg.side2);
      for (int d = 0; d < 3; ++d) cg.normal[d] = -cg.normal[d];
    }
    if (margin_m > 0) cg.depth -= margin_m;
    if (hand_exact) {
      dVector3 u;  // from the mesh toward the hand: the normal points from b into a
      const double sign = mesh_b ? 1.0 : -1.0;
      for (int d = 0; d < 3; ++d) u[d] = sign * cg.normal[d];
      const AxisOverlap o =
          least_overlap(hand_exact, mesh_b ? cg.g2 : cg.g1, mesh_b ? cg.side2 : cg.side1, u);
      if (o.behind) continue;
      if (o.overlap_m < cg.depth) {  // NaN (no triangle): ODE's depth and normal
        cg.depth = o.overlap_m;
        for (int d = 0; d < 3; ++d) cg.normal[d] = sign * o.u[d];
      }
    }
    const bool speculative = margin_m > 0 && cg.depth < 0;
    if (speculative && sense_only) continue;  // pushes nothing and is not felt
    raw_.push_back({ia, ib, sense_only, cg, speculative});
  }
  const auto by_position = [](const RawContact& x, const RawContact& y) {
    for (int k = 0; k < 3; ++k)
      if (x.geom.pos[k] != y.geom.pos[k]) return x.geom.pos[k] < y.geom.pos[k];
    return x.geom.depth < y.geom.depth;
  };
  const auto pair_begin = raw_.begin() + static_cast<std::ptrdiff_t>(first);
  if (raw_.end() - pair_begin > m.max_contacts) {  // only the deepest max_contacts
    std::sort(pair_begin, raw_.end(), [&](const RawContact& x, const RawContact& y) {
      return x.geom.depth != y.geom.depth ? x.geom.depth > y.geom.depth : by_position(x, y);
    });
    raw_.erase(pair_begin + m.max_contacts, raw_.end());
  }
  std::sort(raw_.begin() + static_cast<std::ptrdiff_t>(first), raw_.end(), by_position);
  // ODE wakes bodies that touch awake dynamic bodies; a kinematic one must be done here.
  if (n > 0 && !sense_only && ba && bb && (dBodyIsKinematic(ba) || dBodyIsKinematic(bb))) {
    dBodyEnable(dBodyIsKinematic(ba) ? bb : ba);
    restart_window(static_cast<size_t>(dBodyIsKinematic(ba) ? ib : ia));
  }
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

void OdeWorld::broad_phase(int only) {
  raw_.clear();
  near_.clear();
  // Broad phase in scene order, lower index first: ODE's spaces reorder their geoms as they
  // move, and dCollide(a, b) and dCollide(b, a) can differ in the last bits, so the pair order
  // must not depend on the space's history (a restored checkpoint moves every body at once).
  const size_t n = geoms_.size(), nb = bodies_.size();
  const auto take = [&](size_t i) { return only < 0 || i >= nb || group_[i] == only; };
  aabb_.resize(n);
  for (size_t i = 0; i < n; ++i)
    if (take(i)) dGeomGetAABB(geoms_[i], aabb_[i].data());
  for (size_t i = 0; i < n; ++i) {
    if (!take(i)) continue;
    for (size_t j = i + 1; j < n; ++j) {
      if (!take(j)) continue;
      const auto& a = aabb_[i];
      const auto& b = aabb_[j];
      const auto apart = [&](double gap_m) {
        return a[0] > b[1] + gap_m || b[0] > a[1] + gap_m || a[2] > b[3] + gap_m ||
               b[2] > a[3] + gap_m || a[4] > b[5] + gap_m || b[4] > a[5] + gap_m;
      };
      if (apart(kNear_m)) continue;
      if (j < nb) near_.push_back({static_cast<int>(i), static_cast<int>(j)});
      if (!apart(0)) collide(geoms_[i], geoms_[j]);
    }
  }
}

void OdeWorld::make_joint(size_t i, double h, bool anchor, bool& anchored, size_t& in_pair) {
  const RawContact& c = raw_[i];
  if (i == 0 || raw_[i - 1].g1 != c.g1 || raw_[i - 1].g2 != c.g2) {
    anchored = anchor && anchor_pair(i);
    in_pair = 0;
  }
  dContact ct = contact_of(c, h);
  if (anchored) anchors_.apply(in_pair++, dGeomGetBody(c.geom.g1), ct, h);
  attach(ct);
}

void OdeWorld::step(double h, unsigned long seed, int inner, int of) {
  apply_springs();
  if (params_.ccd) sweep(h);
  of_ = of;
  group_.assign(bodies_.size(), kPlain);
  broad_phase(-1);
  classify_islands(h);
  std::vector<Contact>& found = inner == 0 ? contacts_ : inner_contacts_;
  found.clear();
  if (anchors_in_use()) anchors_.begin_step();
  bool anchored = false;
  size_t in_pair = 0;  // the contact's index in its pair's run of raw_
  for (size_t i = 0; i < raw_.size(); ++i) {
    const RawContact& c = raw_[i];
    if (!c.speculative) {  // a speculative contact (still apart) is a joint, not a contact
      Contact out;
      out.body1 = c.g1;
      out.body2 = c.g2;
      out.region = std::max(region_[static_cast<size_t>(c.g1)], region_[static_cast<size_t>(c.g2)]);
      for (int k = 0; k < 3; ++k) out.p_m[k] = c.geom.pos[k], out.n[k] = c.geom.normal[k];
      out.depth_m = c.geom.depth;
      found.push_back(out);
    }
    if (c.sense_only) continue;
    // g1 < g2 and static geoms come last: g1 is a body.
    const int g = group_[static_cast<size_t>(c.g1)];
    const bool stack = g > kStack;
    make_joint(i, stack ? h / (g - kStack) : h, stack || params_.friction_anchor, anchored,
               in_pair);
  }
  if (anchors_in_use()) anchors_.end_step();
  dRandSetSeed(seed);
  if (params_.keep_angular_momentum) spin_.before(bodies_);
  solve_groups(h, seed);
  if (params_.keep_angular_momentum) spin_.after();
  if (params_.ccd) ccd_.restore();
  dJointGroupEmpty(contact_group_);
  if (inner > 0) merge_deepest(contacts_, inner_contacts_);
  if (inner == of - 1) update_sleep();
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

void OdeWorld::solve(double h, bool exact) {
  for (const dBodyID b : bodies_)
    if (dBodyIsEnabled(b)) joint_steps_ += static_cast<uint64_t>(dBodyGetNumJoints(b));
  if (exact || params_.solver == WorldParams::kDantzig)
    dWorldStep(world_, h);
  else
    dWorldQuickStep(world_, h);
}

void OdeWorld::sweep(double h) {
  // A body pushes the geoms that collide() would give it contact joints with. A simulated
  // (dynamic) hand's bodies are not swept: their speculative contacts stop them at a surface, and a
  // cut given back after the step bypasses their joints and drives, so that a phalanx pressed
  // against a held object gained speed step after step (a thumb at 100 m/s in 0.15 s).
  const auto pushes = [this](size_t i, size_t j) {
    const size_t k = i * geoms_.size() + j;
    if (excluded_[k] || unpushed_[k] || (hand_body_[i] && hand_body_[j])) return false;
    if (hand_body_[i] && !dBodyIsKinematic(bodies_[i])) return false;
    const dBodyID other = dGeomGetBody(geoms_[j]);
    return !(other && dAreConnectedExcluding(bodies_[i], other, dJointTypeContact));
  };
  ccd_.limit({bodies_, min_radius_, mass_, geoms_, pushes}, scene_.gravity_m_s2, h);
}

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
}

double OdeWorld::kinetic_energy_J() const {
  double e = 0;
  for (size_t i = 0; i < bodies_.size(); ++i) {
    if (mass_[i] == 0) continue;
    const dReal* v = dBodyGetLinearVel(bodies_[i]);
    const dReal* w = dBodyGetAngularVel(bodies_[i]);
    dMass m;
    dBodyGetMass(bodies_[i], &m);
    // Rotational energy ½ ωᵀ R I Rᵀ ω with the body-frame inertia.
    const dReal* R = dBodyGetRotation(bodies_[i]);
    double wb[3];
    for (int k = 0; k < 3; ++k) wb[k] = R[k] * w[0] + R[4 + k] * w[1] + R[8 + k] * w[2];
    double rot = 0;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) rot += wb[r] * m.I[4 * r + c] * wb[c];
    e += 0.5 * m.mass * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) + 0.5 * rot;
  }
  return e;
}

}  // namespace tactus::physics
