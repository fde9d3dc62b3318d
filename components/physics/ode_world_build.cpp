#include "components/physics/ode_world_build.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <string>

#include "components/kernel/error.h"

namespace tactus::physics::ode_build {
namespace {

std::string ode_text(int num, const char* msg, va_list ap) {
  char buf[512];
  std::vsnprintf(buf, sizeof buf, msg, ap);
  return "ODE " + std::to_string(num) + ": " + buf;
}

// ODE's errors (dError) and failed internal checks (dDebug: Debian builds ODE with them on)
// would print and abort(); they become a RunError, so the run ends as a run-time fault (exit 3)
// with its trace and journals intact. The scene's physical ranges (scene.h) keep a valid scene
// away from them. Messages (dMessage) are warnings after which ODE goes on: printed.
[[noreturn]] void ode_fault(int num, const char* msg, va_list ap) {
  throw RunError("the physics engine stopped on an internal error (" + ode_text(num, msg, ap) +
                 "); the scene or the step drove it outside what it can compute");
}
void ode_message(int num, const char* msg, va_list ap) {
  std::fprintf(stderr, "tactus: %s\n", ode_text(num, msg, ap).c_str());
}

void init_ode_once() {
  static std::once_flag once;
  std::call_once(once, [] {
    dSetErrorHandler(ode_fault);
    dSetDebugHandler(ode_fault);
    dSetMessageHandler(ode_message);
    dInitODE2(0);
    dAllocateODEDataForThread(dAllocateMaskAll);
  });
}

// Stops and motor of a one-axis joint, through its parameter setter.
void set_limits_and_motor(dJointID id, const Joint& j, void (*set)(dJointID, int, dReal)) {
  if (j.limited) {
    set(id, dParamLoStop, j.lo);
    set(id, dParamHiStop, j.hi);
  }
  if (j.motor_max_force > 0) {
    set(id, dParamVel, j.motor_velocity);
    set(id, dParamFMax, j.motor_max_force);
  }
}

}  // namespace

dWorldID create_world(const Vec3& gravity_m_s2, const WorldParams& params) {
  init_ode_once();
  dWorldID world = dWorldCreate();
  dWorldSetGravity(world, gravity_m_s2[0], gravity_m_s2[1], gravity_m_s2[2]);
  dWorldSetERP(world, params.erp);
  dWorldSetCFM(world, params.cfm);
  dWorldSetQuickStepNumIterations(world, params.iterations);
  dWorldSetQuickStepW(world, params.sor);
  dWorldSetAutoDisableFlag(world, 0);
  dWorldSetContactSurfaceLayer(world, params.surface_layer_m);
  return world;
}

std::vector<Material> combined_materials(const Scene& scene) {
  std::vector<Material> pair;
  const size_t nm = scene.materials.size();
  for (size_t a = 0; a < nm; ++a)
    for (size_t b = 0; b < nm; ++b)
      pair.push_back(scene.combine(static_cast<int>(a), static_cast<int>(b)));
  return pair;
}

dMass shape_mass(const Body& b, const geometry::MassProperties& mesh, double& min_radius_m) {
  dMass m;
  const Shape& s = b.shape;
  const double rho = b.density_kg_m3;
  switch (s.kind) {
    case Shape::kSphere:
      dMassSetSphere(&m, rho, s.radius_m);
      min_radius_m = s.radius_m;
      break;
    case Shape::kBox:
      dMassSetBox(&m, rho, s.size_m[0], s.size_m[1], s.size_m[2]);
      min_radius_m = 0.5 * std::min({s.size_m[0], s.size_m[1], s.size_m[2]});
      break;
    case Shape::kCapsule:
      dMassSetCapsule(&m, rho, 3, s.radius_m, s.length_m);
      min_radius_m = s.radius_m;
      break;
    case Shape::kCylinder:
      dMassSetCylinder(&m, rho, 3, s.radius_m, s.length_m);
      min_radius_m = std::min(s.radius_m, 0.5 * s.length_m);
      break;
    case Shape::kMesh: {
      const auto& I = mesh.inertia;
      dMassSetParameters(&m, mesh.mass_kg, 0, 0, 0, I[0], I[4], I[8], I[1], I[2], I[5]);
      // The smallest half-extent of the mesh's bounding box about its centre of mass.
      double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
      for (const auto& v : s.mesh.vertices)
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], v[k]), hi[k] = std::max(hi[k], v[k]);
      min_radius_m = 0.5 * std::min({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
      break;
    }
    case Shape::kPlane:
      break;
  }
  if (b.mass_kg > 0) dMassAdjust(&m, b.mass_kg);
  return m;
}

geometry::MassProperties mesh_mass_properties(const Body& b) {
  geometry::MassProperties mp;
  if (b.shape.kind == Shape::kMesh && !b.is_static)
    mp = geometry::mass_properties(b.shape.mesh, b.density_kg_m3, "body '" + b.name + "'");
  return mp;
}

dTriMeshDataID create_trimesh_data(const Body& b, const geometry::MassProperties& mp,
                                   std::vector<double>& vertices_m,
                                   std::vector<dTriIndex>& indices) {
  const Shape& s = b.shape;
  // ODE needs the body frame at the centre of mass: shift the vertices by -COM.
  for (const auto& v : s.mesh.vertices)
    for (int k = 0; k < 3; ++k) vertices_m.push_back(b.is_static ? v[k] : v[k] - mp.com_m[k]);
  for (const auto& t : s.mesh.triangles) indices.insert(indices.end(), t.begin(), t.end());
  dTriMeshDataID data = dGeomTriMeshDataCreate();
  dGeomTriMeshDataBuildDouble(data, vertices_m.data(), 3 * sizeof(double),
                              static_cast<int>(vertices_m.size() / 3), indices.data(),
                              static_cast<int>(indices.size()), 3 * sizeof(dTriIndex));
  dGeomTriMeshDataPreprocess2(data, 1U << dTRIDATAPREPROCESS_BUILD_CONCAVE_EDGES, nullptr);
  return data;
}

dGeomID create_geom(dSpaceID space, const Shape& s, dTriMeshDataID mesh, size_t index) {
  dGeomID g = nullptr;
  switch (s.kind) {
    case Shape::kSphere:
      g = dCreateSphere(space, s.radius_m);
      break;
    case Shape::kBox:
      g = dCreateBox(space, s.size_m[0], s.size_m[1], s.size_m[2]);
      break;
    case Shape::kCapsule:
      g = dCreateCapsule(space, s.radius_m, s.length_m);
      break;
    case Shape::kCylinder:
      g = dCreateCylinder(space, s.radius_m, s.length_m);
      break;
    case Shape::kPlane:
      g = dCreatePlane(space, s.normal[0], s.normal[1], s.normal[2], s.offset_m);
      break;
    case Shape::kMesh:
      g = dCreateTriMesh(space, mesh, nullptr, nullptr, nullptr);
      break;
  }
  dGeomSetData(g, reinterpret_cast<void*>(static_cast<intptr_t>(index)));
  return g;
}

void place_static_geom(dGeomID g, const Body& b) {
  if (b.shape.kind == Shape::kPlane) return;
  dGeomSetPosition(g, b.pose.p_m[0], b.pose.p_m[1], b.pose.p_m[2]);
  const dQuaternion q = {b.pose.q[0], b.pose.q[1], b.pose.q[2], b.pose.q[3]};
  dGeomSetQuaternion(g, q);
}

CreatedBody create_body(dWorldID world, const Body& b, const geometry::MassProperties& mp,
                        dGeomID g) {
  double min_radius_m = 0;
  dMass m = shape_mass(b, mp, min_radius_m);
  dBodyID body = dBodyCreate(world);
  dBodySetMass(body, &m);
  // A mesh's pose is that of its file frame; the body sits at the centre of mass.
  double com_w[3] = {0, 0, 0};
  dMatrix3 R;
  const dQuaternion q = {b.pose.q[0], b.pose.q[1], b.pose.q[2], b.pose.q[3]};
  dQtoR(q, R);
  if (b.shape.kind == Shape::kMesh) {
    for (int r = 0; r < 3; ++r)
      com_w[r] = R[4 * r] * mp.com_m[0] + R[4 * r + 1] * mp.com_m[1] + R[4 * r + 2] * mp.com_m[2];
  }
  dBodySetPosition(body, b.pose.p_m[0] + com_w[0], b.pose.p_m[1] + com_w[1],
                   b.pose.p_m[2] + com_w[2]);
  dBodySetQuaternion(body, q);
  dBodySetLinearVel(body, b.v_m_s[0], b.v_m_s[1], b.v_m_s[2]);
  dBodySetAngularVel(body, b.w_rad_s[0], b.w_rad_s[1], b.w_rad_s[2]);
  if (b.kinematic) dBodySetKinematic(body);
  dGeomSetBody(g, body);
  return {body, min_radius_m, b.kinematic ? 0.0 : m.mass};
}

dJointID create_joint(dWorldID world, const Joint& j, const std::vector<dBodyID>& bodies) {
  dBodyID b1 = bodies[static_cast<size_t>(j.body1)];
  dBodyID b2 = j.body2 >= 0 ? bodies[static_cast<size_t>(j.body2)] : nullptr;
  dJointID id = nullptr;
  switch (j.kind) {
    case Joint::kSlider:
      id = dJointCreateSlider(world, nullptr);
      dJointAttach(id, b1, b2);
      dJointSetSliderAxis(id, j.axis[0], j.axis[1], j.axis[2]);
      set_limits_and_motor(id, j, dJointSetSliderParam);
      break;
    case Joint::kHinge:
      id = dJointCreateHinge(world, nullptr);
      dJointAttach(id, b1, b2);
      dJointSetHingeAnchor(id, j.anchor_m[0], j.anchor_m[1], j.anchor_m[2]);
      dJointSetHingeAxis(id, j.axis[0], j.axis[1], j.axis[2]);
      set_limits_and_motor(id, j, dJointSetHingeParam);
      break;
    case Joint::kBall:
      id = dJointCreateBall(world, nullptr);
      dJointAttach(id, b1, b2);
      dJointSetBallAnchor(id, j.anchor_m[0], j.anchor_m[1], j.anchor_m[2]);
      break;
    case Joint::kFixed:
      id = dJointCreateFixed(world, nullptr);
      dJointAttach(id, b1, b2);
      dJointSetFixed(id);
      break;
  }
  return id;
}

std::vector<char> may_sleep(const Scene& scene, size_t body_count, int sleep_steps) {
  std::vector<char> may(body_count, sleep_steps > 0);
  for (size_t i = 0; i < body_count; ++i)
    if (scene.bodies[i].kinematic) may[i] = 0;
  for (const Joint& j : scene.joints)
    for (int b : {j.body1, j.body2})
      if (b >= 0) may[static_cast<size_t>(b)] = 0;
  for (const AxialSpring& sp : scene.springs) may[static_cast<size_t>(sp.body)] = 0;
  return may;
}

}  // namespace tactus::physics::ode_build
