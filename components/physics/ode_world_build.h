// Building the ODE side of an OdeWorld (ode_world.h) from a scene: the world with its solver
// settings, one geom per scene body (with its triangle mesh data for a mesh), one ODE body with
// mass per non-static scene body, and the scene's joints. OdeWorld's constructor calls these in
// scene order; each makes its ODE calls in a fixed order, which the golden digests depend on.
#pragma once

#include <cstddef>
#include <vector>

#include <ode/ode.h>

#include "components/geometry/trimesh.h"
#include "components/physics/ode_world.h"
#include "components/physics/scene.h"

namespace tactus::physics::ode_build {

// Initialises ODE once per process, then creates a world with the scene's gravity and the
// params' ERP, CFM, QuickStep settings and surface layer. ODE's auto-disable stays off: the
// OdeWorld puts bodies to sleep itself.
dWorldID create_world(const Vec3& gravity_m_s2, const WorldParams& params);

// The combined contact parameters of every material pair, [material1 * M + material2].
std::vector<Material> combined_materials(const Scene& scene);

// Mass of a shape: `mass_kg` if given, else from density; the body frame is the COM. `mesh`
// holds a mesh body's mass properties at its density. Sets `min_radius_m` to the smallest
// distance from the body frame to the collision surface.
dMass shape_mass(const Body& b, const geometry::MassProperties& mesh, double& min_radius_m);

// A dynamic mesh's mass properties (its centre of mass becomes its body frame); zero for any
// other body: static meshes need no mass and may be open surfaces.
geometry::MassProperties mesh_mass_properties(const Body& b);

// Triangle mesh data for a mesh body. The vertices (shifted by -COM unless static) go into
// `vertices_m`, the triangle indices into `indices`: ODE reads both for as long as the data
// lives, and the caller destroys the data after its geom.
dTriMeshDataID create_trimesh_data(const Body& b, const geometry::MassProperties& mp,
                                   std::vector<double>& vertices_m,
                                   std::vector<dTriIndex>& indices);

// The geom of scene body `index` in `space`, with the index as its user data. `mesh` is the
// body's triangle mesh data if it is a mesh, else unused.
dGeomID create_geom(dSpaceID space, const Shape& s, dTriMeshDataID mesh, size_t index);

// Places a static body's geom at its pose (planes have none).
void place_static_geom(dGeomID g, const Body& b);

struct CreatedBody {
  dBodyID body;
  double min_radius_m;
  double mass_kg;  // 0 for a kinematic body
};
// An ODE body in `world` for non-static scene body `b`, with its mass, pose (a mesh's at its
// centre of mass), velocities and kinematic flag, carrying geom `g`.
CreatedBody create_body(dWorldID world, const Body& b, const geometry::MassProperties& mp,
                        dGeomID g);

// A joint in `world` between the ODE bodies of its scene bodies (`bodies` by scene index; -1
// is the world), with its axis, anchor, stops and motor.
dJointID create_joint(dWorldID world, const Joint& j, const std::vector<dBodyID>& bodies);

// Per ODE body: whether it may be put to sleep (sleep_steps > 0 and no kinematic drive, joint
// or spring).
std::vector<char> may_sleep(const Scene& scene, size_t body_count, int sleep_steps);

}  // namespace tactus::physics::ode_build
