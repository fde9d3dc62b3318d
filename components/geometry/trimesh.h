// Triangle meshes as the physics and the renderer use them, and their mass properties.
//
// A TriMesh is plain data: vertices in metres in the mesh's own frame, triangles as vertex
// indices with counter-clockwise winding seen from outside (outward normals). Importers in
// models/ produce it; the contact solver and the renderer consume it.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "components/geometry/spatial.h"

namespace tactus::geometry {

using tactus::Vec3;

struct TriMesh {
  std::string name;                                // node or file name, for messages
  std::vector<Vec3> vertices;                      // m, in the mesh frame
  std::vector<std::array<uint32_t, 3>> triangles;  // indices into vertices
  // Per triangle, the diffuse colour (r, g, b in 0..1) of its material in the model file; empty
  // when the file gives none. Only drawing uses it.
  std::vector<std::array<float, 3>> triangle_rgb = {};
};

// Mass properties of a closed mesh of uniform density, by the divergence theorem (signed
// tetrahedra from the mean vertex; see docs/import.md). Exact for the polyhedron the mesh
// describes; an open mesh gives a number that depends on where its holes are.
struct MassProperties {
  double volume_m3 = 0;
  double mass_kg = 0;
  Vec3 com_m{};                     // centre of mass in the mesh frame
  std::array<double, 9> inertia{};  // kg m², about the centre of mass, mesh axes, row-major
};

// Throws std::invalid_argument whose message is "<what>: <problem>": a density that is not
// positive and finite, no triangles, an index out of range, a NaN or infinite coordinate, or a
// volume that is not positive and finite. A negative volume means inward winding and says so
// ("... the winding is inverted ..."). Zero-area triangles are harmless here (they add nothing).
MassProperties mass_properties(const TriMesh& mesh, double density_kg_m3, const std::string& what);

// Problems that make a mesh unusable, as one message each; empty if none. In this order:
// "no triangles"; "triangle I has vertex index K out of range (N vertices)"; "vertex I has a
// non-finite coordinate (x, y, z)"; "triangle I has zero area (vertices A, B, C)". Each kind is
// listed up to `max_listed` times, then one "... and N more <kind>" line (with max_listed 0
// only "N <kind>"). Zero area: twice the area is at most 1e-12 times the squared longest edge.
std::vector<std::string> mesh_problems(const TriMesh& mesh, size_t max_listed = 5);

// True if triangle `i` (valid indices, finite vertices) has zero area in mesh_problems' sense.
bool zero_area(const TriMesh& mesh, size_t i);

// The meshes as one (vertices appended, indices shifted); named after the first.
TriMesh concatenate(const std::vector<TriMesh>& parts);

// Largest distance from `p` to a vertex (r in the grasp wrench's torque multiplier 1/r); 0 for
// a mesh without vertices.
double max_distance(const TriMesh& mesh, const Vec3& p);

}  // namespace tactus::geometry
