// OdeWorld (ode_world.h): construction, the bodies' state and inputs, springs, the step and the
// solver's call. Its parts: ode_world_build.cpp (the ODE objects from the scene),
// ode_world_collide.cpp (broad phase and near callback), ode_world_contact_joints.cpp (contact
// surfaces and joints), ode_world_islands.cpp (island groups and their passes),
// ode_world_sleep.cpp, ode_world_checkpoint.cpp (save and load).
#include "components/physics/ode_world.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "components/physics/ode_world_build.h"
#include "components/physics/substeps.h"

namespace tactus::physics {
namespace {

// The shape grown by `margin_m` all round (a box's corners stay square: a little more than
// the margin there).
Shape grown(Shape s, double margin_m) {
  s.radius_m += margin_m;
  if (s.kind == Shape::kCylinder) s.length_m += 2 * margin_m;
  for (double& x : s.size_m) x += 2 * margin_m;
  return s;
}

}  // namespace

double OdeWorld::dot(const dReal* a, const double* b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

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
  cacheable_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const Body& b = scene.bodies[i];
    cacheable_[i] = b.shape.kind != Shape::kMesh && !hand_body_[i] && region_[i] < 0 &&
                    !exact_[i] && !b.kinematic;
  }
  last_pose_.resize(bodies_.size());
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
  cached_pairs_.clear();  // which pairs only sense may have changed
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
    make_joint(i, stack ? h / (g - kStack) : h, stack || params_.friction_anchor, g != kAsleep,
               anchored, in_pair);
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
