// Model import on real files: the Stanford bunny (models/assets/bunny), Debian's
// assimp-testmodels (/usr/share/assimp/models), and bad inputs written to the test's temp dir.
#include "models/scene/import.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "components/kernel/error.h"
#include "tests/support/run_helpers.h"

namespace tactus::models {
namespace {

using geometry::TriMesh;
using geometry::Vec3;
using test::source_path;
using test::temp_path;

const std::string kAssimp = "/usr/share/assimp/models/";

struct Box {
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  void add(const Vec3& v) {
    for (int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], v[i]), hi[i] = std::max(hi[i], v[i]);
  }
};

Box bounds(const TriMesh& m) {
  Box b;
  for (const auto& v : m.vertices) b.add(v);
  return b;
}

// Edges used by exactly one triangle (0 for a closed mesh).
size_t boundary_edges(const TriMesh& m) {
  std::map<std::pair<uint32_t, uint32_t>, int> count;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) ++count[std::minmax(t[k], t[(k + 1) % 3])];
  size_t n = 0;
  for (const auto& [e, c] : count) n += c == 1;
  return n;
}

std::string write(const std::string& name, const std::string& text) {
  const std::string p = temp_path(name);
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

// The SpecError message import_model gives, or "" if it succeeds.
std::string import_error(const std::string& path) {
  try {
    import_model(path);
  } catch (const SpecError& e) {
    return e.what();
  }
  return "";
}

const SceneNode* find(const SceneNode& n, const std::string& name) {
  if (n.name == name) return &n;
  for (const auto& c : n.children)
    if (const SceneNode* f = find(c, name)) return f;
  return nullptr;
}

size_t count_named(const SceneNode& n, const std::string& name) {
  size_t k = n.name == name;
  for (const auto& c : n.children) k += count_named(c, name);
  return k;
}

// ---------------------------------------------------------------------------------------------
// The Stanford bunny.

struct PlyFile {
  size_t header_vertices = 0, header_faces = 0;
  TriMesh mesh;  // every vertex of the file, faces as written
};

// A minimal reader for the bunny's ASCII PLY (x y z first, then other properties; faces as
// "3 a b c"), independent of assimp.
PlyFile read_ascii_ply(const std::string& path) {
  std::ifstream in(path);
  PlyFile f;
  std::string line;
  while (std::getline(in, line) && line != "end_header") {
    std::istringstream s(line);
    std::string w1, w2;
    size_t n = 0;
    s >> w1 >> w2 >> n;
    if (w1 == "element" && w2 == "vertex") f.header_vertices = n;
    if (w1 == "element" && w2 == "face") f.header_faces = n;
  }
  for (size_t i = 0; i < f.header_vertices && std::getline(in, line); ++i) {
    std::istringstream s(line);
    Vec3 v{};
    s >> v[0] >> v[1] >> v[2];
    f.mesh.vertices.push_back(v);
  }
  for (size_t i = 0; i < f.header_faces && std::getline(in, line); ++i) {
    std::istringstream s(line);
    int n = 0;
    std::array<uint32_t, 3> t{};
    s >> n >> t[0] >> t[1] >> t[2];
    if (n == 3) f.mesh.triangles.push_back(t);
  }
  return f;
}

TEST(ImportBunny, CountsAndBoxAsTheFileStates) {
  const std::string path = source_path("models/assets/bunny/bun_zipper_res3.ply");
  const PlyFile file = read_ascii_ply(path);
  ASSERT_GT(file.header_vertices, 0u);
  ASSERT_EQ(file.mesh.triangles.size(), file.header_faces);  // all faces are triangles
  // The raw data has no problem import would drop or reject.
  EXPECT_TRUE(geometry::mesh_problems(file.mesh).empty());

  const ImportedModel m = import_model(path);
  ASSERT_EQ(m.meshes.size(), 1u);
  const TriMesh& mesh = m.meshes[0];
  EXPECT_EQ(mesh.triangles.size(), file.header_faces);
  EXPECT_EQ(m.dropped_triangles, 0u);
  // Import keeps the vertices that triangles use, one per distinct position.
  std::set<Vec3> used;
  Box file_box;
  for (const auto& t : file.mesh.triangles)
    for (uint32_t k : t) {
      used.insert(file.mesh.vertices[k]);
      file_box.add(file.mesh.vertices[k]);
    }
  EXPECT_EQ(mesh.vertices.size(), used.size());
  EXPECT_LE(mesh.vertices.size(), file.header_vertices);

  // Same box as the file's numbers (assimp reads floats: 1e-7 m), in metres: ~0.15 m tall.
  const TriMesh merged = merged_mesh(m);
  EXPECT_EQ(merged.triangles.size(), file.header_faces);
  const Box b = bounds(merged);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(b.lo[i], file_box.lo[i], 1e-7) << i;
    EXPECT_NEAR(b.hi[i], file_box.hi[i], 1e-7) << i;
  }
  EXPECT_NEAR(b.hi[1] - b.lo[1], 0.15, 0.005);  // height along +y

  // The scan is open (holes in the base), so a divergence-theorem volume is only an estimate:
  // check that it is open, and only that the estimate is positive and below the box's volume.
  EXPECT_GT(boundary_edges(mesh), 0u);
  const auto p = geometry::mass_properties(mesh, 1000, "bunny");
  EXPECT_GT(p.volume_m3, 0);
  EXPECT_LT(p.volume_m3, (b.hi[0] - b.lo[0]) * (b.hi[1] - b.lo[1]) * (b.hi[2] - b.lo[2]));
}

TEST(ImportBunny, ScaleMultipliesCoordinates) {
  const std::string path = source_path("models/assets/bunny/bun_zipper_res3.ply");
  const Box b1 = bounds(merged_mesh(import_model(path)));
  const Box b2 = bounds(merged_mesh(import_model(path, 1000.0)));  // to mm
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(b2.lo[i], 1000 * b1.lo[i], 1e-9);
    EXPECT_NEAR(b2.hi[i], 1000 * b1.hi[i], 1e-9);
  }
}

// ---------------------------------------------------------------------------------------------
// Wuson: the same model as VRML97 (Coin3D) and as OBJ and STL (assimp).

TEST(ImportWuson, VrmlThroughCoinMatchesObjThroughAssimp) {
  const ImportedModel wrl = import_model(kAssimp + "WRL/Wuson.wrl");
  const ImportedModel obj = import_model(kAssimp + "OBJ/WusonOBJ.obj");
  const ImportedModel stl = import_model(kAssimp + "STL/Wuson.stl");
  const TriMesh a = merged_mesh(wrl), b = merged_mesh(obj), c = merged_mesh(stl);
  // Same mesh: 3732 triangles on 2117 points in all three files.
  EXPECT_EQ(a.triangles.size(), b.triangles.size());
  EXPECT_EQ(a.triangles.size(), c.triangles.size());
  EXPECT_EQ(a.vertices.size(), b.vertices.size());
  // The VRML export is y-up, the OBJ z-up: OBJ = Rx(+90°) · VRML, (x, y, z) → (x, -z, y).
  // The OBJ prints 6 decimals, the VRML 12 digits: 1e-6 m covers the rounding.
  TriMesh rotated = a;
  for (auto& v : rotated.vertices) v = {v[0], -v[2], v[1]};
  const Box ra = bounds(rotated), bb = bounds(b);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(ra.lo[i], bb.lo[i], 1e-6) << i;
    EXPECT_NEAR(ra.hi[i], bb.hi[i], 1e-6) << i;
  }
  // Every rotated VRML point has an OBJ point within 1e-6 m (same geometry, not only the box).
  std::multimap<double, Vec3> by_x;
  for (const auto& v : b.vertices) by_x.emplace(v[0], v);
  size_t unmatched = 0;
  for (const auto& v : rotated.vertices) {
    bool found = false;
    for (auto it = by_x.lower_bound(v[0] - 1e-6); it != by_x.end() && it->first <= v[0] + 1e-6;
         ++it) {
      const Vec3& w = it->second;
      if (std::abs(w[1] - v[1]) <= 1e-6 && std::abs(w[2] - v[2]) <= 1e-6) found = true;
    }
    unmatched += !found;
  }
  EXPECT_EQ(unmatched, 0u);
}

TEST(ImportWuson, VrmlNodesKeepNamesAndTransforms) {
  const ImportedModel m = import_model(kAssimp + "WRL/Wuson.wrl");
  EXPECT_EQ(m.root.name, "Wuson.wrl");
  ASSERT_EQ(m.root.children.size(), 3u);
  EXPECT_EQ(m.root.children[0].name, "OB_Mesh");
  EXPECT_EQ(m.root.children[1].name, "OB_Lamp");
  EXPECT_EQ(m.root.children[2].name, "OB_Camera");
  const SceneNode* mesh_node = find(m.root, "ME_Mesh");
  ASSERT_NE(mesh_node, nullptr);
  ASSERT_EQ(mesh_node->meshes.size(), 1u);
  EXPECT_EQ(m.mesh_material[mesh_node->meshes[0]], -1);  // Appearance without Material
  // OB_Lamp: translation 4.076245 5.903862 -1.005454, rotation 0.205942 0.920698 -0.331517
  // 1.926274 (axis, angle). Coin stores the rotation as a float quaternion: 1e-6.
  const auto& t = m.root.children[1].to_parent;
  EXPECT_NEAR(t[3], 4.076245, 1e-6);
  EXPECT_NEAR(t[7], 5.903862, 1e-6);
  EXPECT_NEAR(t[11], -1.005454, 1e-6);
  const double ax[3] = {0.205942, 0.920698, -0.331517}, angle = 1.926274;
  const double n = std::sqrt(ax[0] * ax[0] + ax[1] * ax[1] + ax[2] * ax[2]);
  const double x = ax[0] / n, y = ax[1] / n, z = ax[2] / n, c = std::cos(angle),
               s = std::sin(angle), u = 1 - c;
  const double r[9] = {u * x * x + c,     u * x * y - s * z, u * x * z + s * y,
                       u * x * y + s * z, u * y * y + c,     u * y * z - s * x,
                       u * x * z - s * y, u * y * z + s * x, u * z * z + c};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(t[i * 4 + j], r[i * 3 + j], 1e-6) << i << j;
  EXPECT_EQ(t[12], 0);
  EXPECT_EQ(t[15], 1);
}

// A VRML Transform with every field, a named Group, a Material, and the Box primitive.
TEST(ImportVrml, TransformFieldsGroupAndMaterial) {
  const std::string path = write("frame.wrl",
                                 "#VRML V2.0 utf8\n"
                                 "DEF Frame Transform {\n"
                                 "  translation 1 2 3  rotation 0 0 1 1.5707963267948966\n"
                                 "  scale 2 2 2  center 0.5 0 0\n"
                                 "  children [ DEF Body Group { children [ Shape {\n"
                                 "    appearance Appearance { material DEF Red Material {\n"
                                 "      diffuseColor 1 0 0 transparency 0.25 } }\n"
                                 "    geometry Box { size 1 1 1 } } ] } ] }\n");
  const ImportedModel m = import_model(path);
  ASSERT_EQ(m.root.children.size(), 1u);
  const SceneNode& frame = m.root.children[0];
  EXPECT_EQ(frame.name, "Frame");
  // T · C · R · S · C⁻¹: rotation by 90° about z times 2, translation t + c − R S c.
  const double expected[16] = {0, -2, 0, 1.5, 2, 0, 0, 1, 0, 0, 2, 3, 0, 0, 0, 1};
  for (int i = 0; i < 16; ++i) EXPECT_NEAR(frame.to_parent[i], expected[i], 1e-6) << i;
  ASSERT_EQ(frame.children.size(), 1u);
  EXPECT_EQ(frame.children[0].name, "Body");
  ASSERT_EQ(frame.children[0].meshes.size(), 1u);
  const int mesh = frame.children[0].meshes[0];
  EXPECT_EQ(m.meshes[mesh].triangles.size(), 12u);
  const int mat = m.mesh_material[mesh];
  ASSERT_GE(mat, 0);
  EXPECT_EQ(m.materials[mat].name, "Red");
  EXPECT_NEAR(m.materials[mat].diffuse_rgba[0], 1, 1e-7);
  EXPECT_NEAR(m.materials[mat].diffuse_rgba[1], 0, 1e-7);
  EXPECT_NEAR(m.materials[mat].diffuse_rgba[3], 0.75, 1e-7);
  // The unit box scaled by 2 and moved: x 0.5..2.5, y 0..2, z 2..4; a closed solid of 8 m³.
  const TriMesh merged = merged_mesh(m);
  const Box b = bounds(merged);
  const Vec3 lo{0.5, 0, 2}, hi{2.5, 2, 4};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(b.lo[i], lo[i], 1e-6);
    EXPECT_NEAR(b.hi[i], hi[i], 1e-6);
  }
  EXPECT_NEAR(geometry::mass_properties(merged, 1, "box").volume_m3, 8, 1e-5);
}

TEST(ImportVrml, ClockwiseFacesAreTurnedOutward) {
  const std::string face =
      " coord Coordinate { point [0 0 0, 1 0 0, 0 1 0] } coordIndex [0 1 2 -1]";
  const auto normal_z = [](const TriMesh& m) {
    const auto& t = m.triangles.at(0);
    const Vec3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
  };
  const auto ccw = merged_mesh(import_model(
      write("ccw.wrl", "#VRML V2.0 utf8\nShape { geometry IndexedFaceSet {" + face + " } }\n")));
  const auto cw = merged_mesh(import_model(write(
      "cw.wrl", "#VRML V2.0 utf8\nShape { geometry IndexedFaceSet { ccw FALSE" + face + " } }\n")));
  EXPECT_GT(normal_z(ccw), 0);
  EXPECT_LT(normal_z(cw), 0);
}

TEST(ImportVrml, DeepHierarchyOfMotionCapture) {
  // 3ds Max export: nested DEF'd Transforms, one mesh per bone.
  const ImportedModel m = import_model(kAssimp + "WRL/MotionCaptureROM.WRL");
  const SceneNode* head = find(m.root, "Bip01_Kopf");
  ASSERT_NE(head, nullptr);
  EXPECT_EQ(head->meshes.size(), 1u);
  ASSERT_EQ(m.root.children.size() >= 1, true);
  EXPECT_NE(find(m.root, "Bip01_L_Hand"), nullptr);
  EXPECT_NE(find(m.root, "Bip01_R_Hand"), nullptr);
}

// ---------------------------------------------------------------------------------------------
// X3D and glTF through assimp.

TEST(ImportX3d, KeepsNodeNamesAndTransforms) {
  const ImportedModel m = import_model(kAssimp + "X3D/HelloX3dTrademark.x3d");
  const SceneNode* earth = find(m.root, "EarthCoordinateSystem");
  ASSERT_NE(earth, nullptr);
  EXPECT_NE(find(*earth, "MiniWorld"), nullptr);
  const SceneNode* sat = find(*earth, "SimpleGeoStationarySatellite");
  ASSERT_NE(sat, nullptr);
  // scale='0.1 0.3 0.1' translation='0 0 4'
  const double expected[16] = {0.1, 0, 0, 0, 0, 0.3, 0, 0, 0, 0, 0.1, 4, 0, 0, 0, 1};
  for (int i = 0; i < 16; ++i) EXPECT_NEAR(sat->to_parent[i], expected[i], 1e-7) << i;
  EXPECT_FALSE(find(*earth, "MiniWorld")->meshes.empty());  // the globe

  // The DEF'd key keeps its name and transform: rotation -1.571 about x, translation
  // (0.1, 0.95, -0.065). USE instances are named like their DEF, but assimp 5.2 expands only the
  // first two of the file's 57 USEs (a limitation of its X3D reader), so only "more than one".
  const ImportedModel k = import_model(kAssimp + "X3D/ComputerKeyboard.x3d");
  const SceneNode* key = find(k.root, "EscapeButton");
  ASSERT_NE(key, nullptr);
  const double c = std::cos(-1.571), s = std::sin(-1.571);
  const double key_expected[16] = {1, 0, 0, 0.1, 0, c, -s, 0.95, 0, s, c, -0.065, 0, 0, 0, 1};
  for (int i = 0; i < 16; ++i) EXPECT_NEAR(key->to_parent[i], key_expected[i], 1e-6) << i;
  EXPECT_GT(count_named(k.root, "EscapeButton"), 1u);
}

// Materials carry through to the merged mesh as one colour per triangle (what the renderer
// draws); a format without materials (PLY) gives none, not assimp's invented default.
TEST(ImportMaterials, TriangleColoursFollowTheMaterials) {
  const std::string path =
      write("two.wrl",
            "#VRML V2.0 utf8\n"
            "Shape { appearance Appearance { material Material { diffuseColor 1 0 0 } }\n"
            "  geometry Box { size 1 1 1 } }\n"
            "Transform { translation 2 0 0 children [ Shape { geometry Box { size 1 1 1 } } ] }\n"
            "Transform { translation 4 0 0 children [ Shape { appearance Appearance {\n"
            "  material Material { diffuseColor 0 0 1 } } geometry Box { size 1 1 1 } } ] }\n");
  const TriMesh merged = merged_mesh(import_model(path));
  ASSERT_EQ(merged.triangles.size(), 36u);
  ASSERT_EQ(merged.triangle_rgb.size(), 36u);
  // Each box's 12 triangles in the order of the file; the box without a material in the
  // default grey (Material{}: 0.8).
  for (size_t t = 0; t < 36; ++t) {
    const std::array<float, 3> want = t < 12   ? std::array<float, 3>{1, 0, 0}
                                      : t < 24 ? std::array<float, 3>{0.8f, 0.8f, 0.8f}
                                               : std::array<float, 3>{0, 0, 1};
    EXPECT_EQ(merged.triangle_rgb[t], want) << t;
  }
  const ImportedModel ply = import_model(source_path("models/assets/bunny/bun_zipper_res3.ply"));
  for (int m : ply.mesh_material) EXPECT_EQ(m, -1);
  EXPECT_TRUE(merged_mesh(ply).triangle_rgb.empty());
}

TEST(ImportGltf, TwoBoxesHierarchyAndTransforms) {
  const ImportedModel m = import_model(kAssimp + "glTF/TwoBoxes/TwoBoxes.gltf");
  // node_1 (the Y-up rotation) holds BottomBox and TopBox, which share one mesh.
  EXPECT_EQ(m.root.name, "node_1");
  ASSERT_EQ(m.root.children.size(), 2u);
  EXPECT_EQ(m.root.children[0].name, "BottomBox");
  EXPECT_EQ(m.root.children[1].name, "TopBox");
  // glTF's column-major [1,0,0,0, 0,0,-1,0, 0,1,0,0, 0,0,0,1], row-major here.
  const std::array<double, 16> yup{1, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1};
  EXPECT_EQ(m.root.to_parent, yup);
  // TopBox: scale 0.5, translation (0, 0, 1).
  const std::array<double, 16> top{0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 0.5, 1, 0, 0, 0, 1};
  EXPECT_EQ(m.root.children[1].to_parent, top);
  ASSERT_EQ(m.meshes.size(), 1u);
  EXPECT_EQ(m.root.children[0].meshes, std::vector<int>{0});
  EXPECT_EQ(m.root.children[1].meshes, std::vector<int>{0});
  ASSERT_GE(m.mesh_material[0], 0);
  const Material& red = m.materials[m.mesh_material[0]];
  EXPECT_EQ(red.name, "Effect-Red");
  EXPECT_NEAR(red.diffuse_rgba[0], 0.8, 1e-7);
  EXPECT_NEAR(red.diffuse_rgba[1], 0, 1e-7);
  // Merged: both boxes in the root frame. TopBox spans z 0.75..1.25 under node_1, which maps
  // (x, y, z) to (x, z, -y): the union spans y -0.5..1.25.
  const TriMesh merged = merged_mesh(m);
  EXPECT_EQ(merged.triangles.size(), 24u);
  const Box b = bounds(merged);
  EXPECT_NEAR(b.lo[1], -0.5, 1e-7);
  EXPECT_NEAR(b.hi[1], 1.25, 1e-7);
  EXPECT_NEAR(b.hi[2], 0.5, 1e-7);
  // Volume: 1 + 0.125 m³ (two closed boxes).
  EXPECT_NEAR(geometry::mass_properties(merged, 1, "boxes").volume_m3, 1.125, 1e-6);
}

TEST(ImportGltf, InfiniteCoordinatesAreAnError) {
  const std::string p = kAssimp + "glTF2/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb";
  EXPECT_EQ(import_error(p),
            p + ": mesh \"Mesh\": vertex 0 has a non-finite coordinate (-inf, -0.5, 0.5); "
                "vertex 1 has a non-finite coordinate (inf, -0.5, 0.5); vertex 2 has a "
                "non-finite coordinate (-inf, 0.5, 0.5); vertex 3 has a non-finite coordinate "
                "(inf, 0.5, 0.5); vertex 4 has a non-finite coordinate (inf, -0.5, 0.5); ... "
                "and 19 more vertices with a non-finite coordinate");
}

TEST(Import, ExtensionIsCaseInsensitive) {
  const std::string p = temp_path("Tri.OBJ");
  std::filesystem::copy_file(kAssimp + "OBJ/WusonOBJ.obj", p);
  EXPECT_EQ(merged_mesh(import_model(p)).triangles.size(),
            merged_mesh(import_model(kAssimp + "OBJ/WusonOBJ.obj")).triangles.size());
}

// ---------------------------------------------------------------------------------------------
// Degenerate triangles (docs/import.md): dropped and counted; a mesh of nothing else is an error.

TEST(ImportDegenerate, ZeroAreaTrianglesAreDropped) {
  const std::string p = write("one_flat.obj",
                              "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\n"
                              "f 1 2 3\n"    // collinear
                              "f 1 2 4\n");  // fine
  const ImportedModel m = import_model(p);
  EXPECT_EQ(m.dropped_triangles, 1u);
  ASSERT_EQ(m.meshes.size(), 1u);
  EXPECT_EQ(m.meshes[0].triangles.size(), 1u);
  EXPECT_EQ(m.meshes[0].vertices.size(), 3u);  // vertex 3 (2 0 0) belongs to no triangle now
  EXPECT_TRUE(geometry::mesh_problems(m.meshes[0]).empty());
}

TEST(ImportDegenerate, RealFilesWithZeroAreaTriangles) {
  // The spider exports (OBJ, ASCII and binary STL) hold the same zero-area triangles (56 of
  // them). Kept + dropped is the binary STL's triangle count (the uint32 after its 80-byte
  // header), and all three files agree.
  std::ifstream in(kAssimp + "STL/Spider_binary.stl", std::ios::binary);
  in.seekg(80);
  unsigned char n[4] = {};
  in.read(reinterpret_cast<char*>(n), 4);
  const size_t in_file = n[0] | n[1] << 8 | n[2] << 16 | static_cast<size_t>(n[3]) << 24;
  ASSERT_GT(in_file, 0u);
  std::set<size_t> dropped;
  for (const char* f : {"OBJ/spider.obj", "STL/Spider_ascii.stl", "STL/Spider_binary.stl"}) {
    const ImportedModel m = import_model(kAssimp + f);
    EXPECT_GT(m.dropped_triangles, 0u) << f;
    EXPECT_EQ(merged_mesh(m).triangles.size() + m.dropped_triangles, in_file) << f;
    dropped.insert(m.dropped_triangles);
    for (const auto& mesh : m.meshes) EXPECT_TRUE(geometry::mesh_problems(mesh).empty()) << f;
  }
  EXPECT_EQ(dropped.size(), 1u);
}

TEST(ImportDegenerate, AllZeroAreaIsAnError) {
  const std::string p = write("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\nf 1 1 2\n");
  EXPECT_EQ(import_error(p),
            p + ": mesh \"defaultobject\": all 2 triangles have zero area: triangle 0 has zero "
                "area (vertices 0, 1, 2); triangle 1 has zero area (vertices 0, 0, 1)");
  const std::string w = write("flat.wrl",
                              "#VRML V2.0 utf8\nShape { geometry IndexedFaceSet { coord "
                              "Coordinate { point [0 0 0, 1 0 0, 2 0 0] } coordIndex [0 1 2 -1] "
                              "} }\n");
  EXPECT_EQ(import_error(w), w + ": mesh \"shape 1\": all 1 triangles have zero area: triangle 0 "
                                 "has zero area (vertices 0, 1, 2)");
}

// ---------------------------------------------------------------------------------------------
// Bad inputs, each with its message.

TEST(ImportErrors, MissingFileDirectoryAndScale) {
  const std::string missing = temp_path("missing.ply");
  EXPECT_EQ(import_error(missing), missing + ": cannot open model: No such file or directory");
  const std::string dir = temp_path("a_dir.obj");
  std::filesystem::create_directories(dir);
  EXPECT_EQ(import_error(dir), dir + ": cannot open model: Is a directory");
  const std::string bunny = source_path("models/assets/bunny/bun_zipper_res3.ply");
  for (double s : {0.0, -1.0, std::nan("")}) {
    try {
      import_model(bunny, s);
      ADD_FAILURE() << s;
    } catch (const SpecError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(bunny + ": scale must be positive and finite, got ", 0),
                0u)
          << e.what();
    }
  }
}

TEST(ImportErrors, UnknownExtension) {
  const std::string p = write("scene.dae", "<COLLADA/>");
  EXPECT_EQ(import_error(p), p + ": unknown model format \".dae\"; supported: .gltf .glb .obj .ply "
                                 ".stl .x3d .wrl");
  const std::string q = write("scene", "ply\n");
  EXPECT_EQ(import_error(q), q + ": unknown model format (no extension); supported: .gltf .glb "
                                 ".obj .ply .stl .x3d .wrl");
}

TEST(ImportErrors, EmptyAndGarbageFiles) {
  const std::string ply = write("empty.ply", "");
  EXPECT_EQ(import_error(ply), ply + ": cannot parse model: File " + ply + " is empty.");
  const std::string stl = write("empty.stl", "");
  EXPECT_EQ(import_error(stl), stl + ": cannot parse model: File is empty");
  const std::string wrl = write("empty.wrl", "");
  EXPECT_EQ(import_error(wrl),
            wrl + ": cannot parse model: not a VRML or Open Inventor file (bad header)");
  const std::string gply = write("garbage.ply", "this is not a model\n");
  EXPECT_EQ(import_error(gply), gply +
                                    ": cannot parse model: Invalid .ply file: Incorrect magic "
                                    "number (expected 'ply' or 'PLY').");
  const std::string gwrl = write("garbage.wrl", "this is not a model\n");
  EXPECT_EQ(import_error(gwrl),
            gwrl + ": cannot parse model: not a VRML or Open Inventor file (bad header)");
  const std::string gglb = write("garbage.glb", "this is not a model\n");
  EXPECT_EQ(import_error(gglb), gglb +
                                    ": cannot parse model: No suitable reader found for the "
                                    "file format of file \"" +
                                    gglb + "\".");
  std::string noise;
  for (int i = 0; i < 300; ++i) noise += static_cast<char>((i * 7919 + 13) % 256);
  const std::string gstl = write("noise.stl", noise);
  EXPECT_EQ(import_error(gstl), gstl +
                                    ": cannot parse model: Failed to determine STL storage "
                                    "representation for " +
                                    gstl + ".");
  // A PLY header that never ends (assimp 5.2 would loop forever on it).
  const std::string hply = write("endless.ply", "ply\nformat ascii 1.0\nelement vertex 3\n");
  EXPECT_EQ(import_error(hply), hply + ": cannot parse model: PLY header without end_header");
  // assimp's OBJ reader takes unknown lines as comments: nothing is left.
  const std::string gobj = write("garbage.obj", std::string(20, 'x') + "\nnot an obj file\n");
  EXPECT_EQ(import_error(gobj), gobj + ": no triangles in the model");
}

TEST(ImportErrors, BrokenVrmlReportsCoinsMessage) {
  const std::string p = write("broken.wrl",
                              "#VRML V2.0 utf8\nShape { geometry IndexedFaceSet { coord "
                              "Coordinate { point [0 0 0, 1 0 0 }\n");
  EXPECT_EQ(import_error(p), p +
                                 ": cannot parse model: Coin3D could not read the scene: Coin "
                                 "read error: Premature end of array, got '}' Occurred at line 2 "
                                 "in " +
                                 p);
}

TEST(ImportErrors, NoTriangles) {
  const std::string ply = write("points.ply",
                                "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                "property float y\nproperty float z\nend_header\n"
                                "0 0 0\n1 0 0\n0 1 0\n");
  EXPECT_EQ(import_error(ply), ply + ": no triangles in the model");
  const std::string obj = write("lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n");
  EXPECT_EQ(import_error(obj), obj + ": no triangles in the model");
  const std::string wrl = write("points.wrl",
                                "#VRML V2.0 utf8\nShape { geometry PointSet { coord Coordinate { "
                                "point [0 0 0, 1 0 0, 0 1 0] } } }\n");
  EXPECT_EQ(import_error(wrl), wrl + ": no triangles in the model");
}

TEST(ImportErrors, NanCoordinates) {
  const std::string ply = write("nan.ply",
                                "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                "property float y\nproperty float z\nelement face 1\n"
                                "property list uchar int vertex_indices\nend_header\n"
                                "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(import_error(ply),
            ply + ": mesh \"mesh 0\": vertex 1 has a non-finite coordinate (1, nan, 0)");
  const std::string obj = write("nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(import_error(obj),
            obj + ": mesh \"defaultobject\": vertex 0 has a non-finite coordinate (nan, 0, 0)");
  // Coin's VRML parser refuses "nan" as a number.
  const std::string wrl = write("nan.wrl",
                                "#VRML V2.0 utf8\nShape { geometry IndexedFaceSet { coord "
                                "Coordinate { point [nan 0 0, 1 0 0, 0 1 0] } coordIndex [0 1 2 "
                                "-1] } }\n");
  EXPECT_EQ(import_error(wrl), wrl +
                                   ": cannot parse model: Coin3D could not read the scene: Coin "
                                   "read error: Couldn't read value for field \"point\" of "
                                   "VRMLCoordinate Occurred at line 2 in " +
                                   wrl);
}

TEST(ImportErrors, IndexOutOfRange) {
  const std::string obj = write("index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
  EXPECT_EQ(import_error(obj), obj + ": cannot parse model: OBJ: vertex index out of range");
  const std::string wrl = write("index.wrl",
                                "#VRML V2.0 utf8\nShape { geometry IndexedFaceSet { coord "
                                "Coordinate { point [0 0 0, 1 0 0, 0 1 0] } coordIndex [0 1 5 -1] "
                                "} }\n");
  EXPECT_EQ(import_error(wrl), wrl + ": IndexedFaceSet: coordIndex 5 is out of range (3 points)");
}

TEST(ImportErrors, BrokenTestModelsFailCleanly) {
  // Deliberately broken files from assimp-testmodels: a SpecError each, no crash.
  for (const char* f :
       {"invalid/empty.obj", "invalid/empty.ply", "invalid/malformed.obj",
        "glTF2/RecursiveNodes/RecursiveNodes.gltf", "glTF2/MissingBin/BoxTextured.gltf",
        "glTF2/IndexOutOfRange/AllIndicesOutOfRange.gltf", "glTF2/wrongTypes/badArray.gltf",
        "glTF2/TestNoRootNode/NoScene.gltf", "OBJ/point_cloud.obj", "PLY/points.ply"}) {
    const std::string msg = import_error(kAssimp + f);
    EXPECT_EQ(msg.rfind(kAssimp + f + ": ", 0), 0u) << f << ": " << msg;
  }
  EXPECT_EQ(import_error(kAssimp + "glTF2/RecursiveNodes/RecursiveNodes.gltf"),
            kAssimp +
                "glTF2/RecursiveNodes/RecursiveNodes.gltf: cannot parse model: GLTF: Object "
                "at index 0 in array \"nodes\" has recursive reference to itself");
}

}  // namespace
}  // namespace tactus::models
