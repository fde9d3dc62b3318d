// The simulated hand against triangle meshes (OdeWorld's mesh-pair contacts, docs/scenes.md
// "Simulated hand"): what ODE's trimesh colliders give for a grown hand geom, the exact geom's
// overlap with a contact's triangle (physics/mesh_hand_contact.h), and a simulated finger
// pressed, slowly and fast, into a plate made of triangles, against the plate's analytic top.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <ode/ode.h>

#include "components/physics/mesh_hand_contact.h"
#include "tests/support/sim_hand_rig.h"

namespace tactus::test {
namespace {

using physics::triangle_overlap_m;

constexpr double kRadius_m = 0.008;  // a finger's capsule
constexpr double kGrowth_m = 0.004;  // the simulated hand's contact_margin_m

// A closed box mesh of half size h (12 triangles, outward), for ODE directly.
struct BoxMesh {
  explicit BoxMesh(float h) {
    for (int i = 0; i < 8; ++i)
      for (int a = 0; a < 3; ++a) v.push_back((i >> a) & 1 ? h : -h);
    data = dGeomTriMeshDataCreate();
    dGeomTriMeshDataBuildSingle(data, v.data(), 3 * sizeof(float), 8, idx.data(),
                                static_cast<int>(idx.size()), 3 * sizeof(dTriIndex));
    geom = dCreateTriMesh(nullptr, data, nullptr, nullptr, nullptr);
  }
  ~BoxMesh() {
    dGeomDestroy(geom);
    dGeomTriMeshDataDestroy(data);
  }
  std::vector<float> v;
  std::vector<dTriIndex> idx = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                                2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
  dTriMeshDataID data;
  dGeomID geom;
};

// A capsule of radius r along W's y, its axis `distance_m` from the box's edge at x = z = h,
// in the direction `angle_rad` from +z toward +x (0: over the top face).
dGeomID capsule_by_edge(double r, double h, double angle_rad, double distance_m) {
  dGeomID g = dCreateCapsule(nullptr, r, 0.03);
  dMatrix3 R;
  dRFromAxisAndAngle(R, 1, 0, 0, M_PI / 2);
  dGeomSetRotation(g, R);
  dGeomSetPosition(g, h + distance_m * std::sin(angle_rad), 0,
                   h + distance_m * std::cos(angle_rad));
  return g;
}

double deepest_m(dGeomID g, dGeomID mesh) {
  dContactGeom c[16];
  const int n = dCollide(g, mesh, 16, c, sizeof(dContactGeom));
  double d = -INFINITY;
  for (int k = 0; k < n; ++k) d = std::max(d, static_cast<double>(c[k].depth));
  return d;
}

// ODE's capsule-trimesh collider for a grown capsule (the simulated hand's speculative
// contacts): its depth less the growth is the capsule's own, gap or penetration, over the face
// and across an edge (measured here before the mesh pairs got speculative contacts).
TEST(MeshHand, AGrownCapsulesDepthLessTheGrowthIsItsOwnOnAFaceAndAcrossAnEdge) {
  dInitODE2(0);
  const double h = 0.02;
  BoxMesh box(static_cast<float>(h));
  for (const double angle_deg : {0.0, 30.0, 45.0, 60.0})
    for (const double gap_m : {0.003, 0.001, 0.0, -0.002}) {
      const double a = angle_deg * M_PI / 180;
      dGeomID grown = capsule_by_edge(kRadius_m + kGrowth_m, h, a, kRadius_m + gap_m);
      EXPECT_NEAR(deepest_m(grown, box.geom) - kGrowth_m, -gap_m, 1e-6)
          << angle_deg << " deg, gap " << gap_m;
      dGeomDestroy(grown);
    }
}

// The exact geom's overlap with one triangle along u: minus the gap over the face, the
// penetration when inside; for a sphere and a box too; NaN for a triangle the mesh has not.
// least_overlap: along the face normal, and whether the capsule's axis is behind the face.
TEST(MeshHand, TheOverlapWithATriangleIsTheExactGeomsAlongTheDirection) {
  dInitODE2(0);
  const double h = 0.02;
  BoxMesh box(static_cast<float>(h));
  const dReal up[3] = {0, 0, 1};
  int top = -1;  // a triangle of the top face (all three vertices at z = h)
  for (int t = 0; t < 12 && top < 0; ++t) {
    dVector3 v[3];
    dGeomTriMeshGetTriangle(box.geom, t, &v[0], &v[1], &v[2]);
    if (v[0][2] > 0 && v[1][2] > 0 && v[2][2] > 0) top = t;
  }
  ASSERT_GE(top, 0);
  for (const double gap_m : {0.003, 0.0, -0.002}) {
    dGeomID c = capsule_by_edge(kRadius_m, h, 0, kRadius_m + gap_m);
    dGeomSetPosition(c, 0, 0, h + kRadius_m + gap_m);
    EXPECT_NEAR(triangle_overlap_m(c, box.geom, top, up), -gap_m, 1e-9);
    dGeomDestroy(c);
    dGeomID s = dCreateSphere(nullptr, kRadius_m);
    dGeomSetPosition(s, 0, 0, h + kRadius_m + gap_m);
    EXPECT_NEAR(triangle_overlap_m(s, box.geom, top, up), -gap_m, 1e-9);
    dGeomDestroy(s);
    dGeomID b = dCreateBox(nullptr, 0.01, 0.02, 0.004);
    dGeomSetPosition(b, 0, 0, h + 0.002 + gap_m);
    EXPECT_NEAR(triangle_overlap_m(b, box.geom, top, up), -gap_m, 1e-9);
    dGeomDestroy(b);
  }
  // In front of the top triangle or 1 mm inside it, and with its centre under it.
  for (const double z_m : {h + 0.004, h + kRadius_m - 0.001, h - 0.001}) {
    dGeomID c = capsule_by_edge(kRadius_m, h, 0, 0);
    dGeomSetPosition(c, 0, 0, z_m);
    const physics::AxisOverlap o = physics::least_overlap(c, box.geom, top, up);
    EXPECT_EQ(o.behind, z_m < h) << z_m;
    // Its radius less the axis's distance from the triangle (the capsule lies across it).
    EXPECT_NEAR(o.overlap_m, kRadius_m - std::abs(z_m - h), 1e-9) << z_m;
    EXPECT_EQ(o.u[2], 1) << z_m;
    dGeomDestroy(c);
  }
  dGeomID s = dCreateSphere(nullptr, kRadius_m);
  EXPECT_TRUE(std::isnan(triangle_overlap_m(s, box.geom, 12, up)));
  EXPECT_TRUE(std::isnan(triangle_overlap_m(s, box.geom, -1, up)));
  dGeomDestroy(s);
}

// A plate 5 mm under the flat index (as sim_hand_test's table, with the index's proximal
// phalanx over it too and the thumb, lower, beside it): x in [0.08, 0.66] m, y in
// [0.01, 0.04] m (under the index only), 10 cm thick, its top of 1 cm cells each cut along a
// diagonal (a mesh), or the box of the same extent.
constexpr double kTop_m = 0.5 - 0.0098 - 0.005;
constexpr double kX0_m = 0.08, kY0_m = 0.01, kCell_m = 0.01, kThick_m = 0.1;
constexpr int kNx = 58, kNy = 3;

std::string plate_box() {
  return "static:\n  - {name: plate, shape: box, size_m: [" + std::to_string(kNx * kCell_m) + ", " +
         std::to_string(kNy * kCell_m) + ", " + std::to_string(kThick_m) + "], p_m: [" +
         std::to_string(kX0_m + 0.5 * kNx * kCell_m) + ", " +
         std::to_string(kY0_m + 0.5 * kNy * kCell_m) + ", " +
         std::to_string(kTop_m - 0.5 * kThick_m) + "]}\n";
}

std::string plate_mesh() {
  const std::filesystem::path file = std::filesystem::path(testing::TempDir()) / "plate.ply";
  std::vector<std::array<double, 3>> v;
  std::vector<std::array<int, 3>> f;
  for (int i = 0; i <= kNx; ++i)
    for (int j = 0; j <= kNy; ++j) v.push_back({kX0_m + i * kCell_m, kY0_m + j * kCell_m, kTop_m});
  auto at = [&](int i, int j) { return i * (kNy + 1) + j; };
  for (int i = 0; i < kNx; ++i)
    for (int j = 0; j < kNy; ++j) {
      f.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      f.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  const int b = static_cast<int>(v.size());  // the bottom's corners
  for (const auto& [i, j] : {std::pair{0, 0}, {kNx, 0}, {kNx, kNy}, {0, kNy}})
    v.push_back({kX0_m + i * kCell_m, kY0_m + j * kCell_m, kTop_m - kThick_m});
  f.push_back({b, b + 2, b + 1});
  f.push_back({b, b + 3, b + 2});
  const int corner[4] = {at(0, 0), at(kNx, 0), at(kNx, kNy), at(0, kNy)};
  for (int k = 0; k < 4; ++k) {  // the sides, from the top's corners
    const int k1 = (k + 1) % 4;
    f.push_back({corner[k], b + k, b + k1});
    f.push_back({corner[k], b + k1, corner[k1]});
  }
  std::ofstream out(file);
  out << "ply\nformat ascii 1.0\nelement vertex " << v.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << f.size()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  out.precision(9);
  for (const auto& p : v) out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  for (const auto& t : f) out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  return "static:\n  - {name: plate, shape: mesh, mesh: " + file.string() + "}\n";
}

physics::WorldParams hand_contacts(double margin_m = physics::SimHandParams{}.contact_margin_m) {
  physics::WorldParams wp;
  wp.hand_margin_m = margin_m;
  wp.exact_hands = true;
  return wp;
}

struct Press {
  double deepest_m = 0;  // the deepest hand contact
  double under_m = 0;    // the simulated fingertip's lowest point under the plate's top
};

// The tracked index flexes at its MCP to mcp_end over T_s (minimum jerk), 0.8 s in all.
Press press(const std::string& scene, const physics::WorldParams& wp, double mcp_end, double T_s) {
  Rig rig(physics::SimHandParams{}, scene, wp);
  Press p;
  for (int n = 1; n <= 160; ++n) {
    std::array<double, 22> q{};
    q[hand::kIndexProximalFlex] = mcp_end * mj(n * kStep_s / T_s);
    rig.step(rig.targets(q, Rig::start(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()));
    p.deepest_m = std::max(p.deepest_m, rig.sim->depth_m(rig.world->contacts()));
    p.under_m = std::max(
        p.under_m, kTop_m - lowest_m(rig.scene, kIndexDistal, rig.sim->bodies()[kIndexDistal]));
  }
  return p;
}

// The tracked index flexes at its MCP until its fingertip would be 2 cm inside the plate, in
// 0.5 s (a press), or by 1 rad in 0.1 s (a slap, the fingertip at about 1.4 m/s; the proximal
// phalanx is then pressed onto the plate too). With the simulated hand's contacts the
// fingertip stays within 0.5 mm (press) and 1.5 mm (slap) of the plate's analytic top (seen,
// with the hand's mesh islands solved exactly: 0.02 and 0.14 mm; on the box 0.10 and 0.07 mm),
// and the deepest contact on the mesh is no deeper than on the box (+0.5 mm; seen: 1.65 mm
// both against 3.37 mm, the proximal phalanx's contact under the drive's force); without
// speculative contacts (the mesh pairs before the fifth session) the slap's tip goes more than
// 1 mm deeper (seen: 2.17 mm) and its deepest contact deeper too (2.28 mm).
TEST(MeshHand, AFingerPressedIntoAPlateOfTrianglesStopsAtItsSurfaceAsOnABox) {
  const std::string mesh = plate_mesh(), box = plate_box();
  // The MCP flexion that puts the tracked fingertip 2 cm under the top.
  Rig probe(box);
  double mcp = 0;
  for (;; mcp += 1e-4) {
    std::array<double, 22> q{};
    q[hand::kIndexProximalFlex] = mcp;
    const auto t = probe.targets(q, Rig::start(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    if (kTop_m - lowest_m(probe.scene, kIndexDistal, t[kIndexDistal]) >= 0.02) break;
  }
  const Press slow = press(mesh, hand_contacts(), mcp, 0.5);
  const Press slow_box = press(box, hand_contacts(), mcp, 0.5);
  const Press slap = press(mesh, hand_contacts(), 1.0, 0.1);
  const Press slap_box = press(box, hand_contacts(), 1.0, 0.1);
  const Press plain = press(mesh, hand_contacts(0), 1.0, 0.1);
  EXPECT_GT(slow.deepest_m, 0);  // it touches, and is felt
  EXPECT_LE(slow.under_m, 5e-4);
  EXPECT_LE(slap.under_m, 1.5e-3);
  EXPECT_LE(slow.deepest_m, slow_box.deepest_m + 5e-4);
  EXPECT_LE(slap.deepest_m, slap_box.deepest_m + 5e-4);
  EXPECT_GT(plain.under_m, slap.under_m + 1e-3);
  EXPECT_GT(plain.deepest_m, slap.deepest_m);
  std::printf(
      "plate of triangles (box): press deepest %.3f mm (%.3f), tip %.3f mm under the top "
      "(%.3f); slap %.3f mm (%.3f), tip %.3f mm (%.3f); slap without speculative contacts "
      "%.3f mm, tip %.3f mm\n",
      slow.deepest_m * 1e3, slow_box.deepest_m * 1e3, slow.under_m * 1e3, slow_box.under_m * 1e3,
      slap.deepest_m * 1e3, slap_box.deepest_m * 1e3, slap.under_m * 1e3, slap_box.under_m * 1e3,
      plain.deepest_m * 1e3, plain.under_m * 1e3);
}

}  // namespace
}  // namespace tactus::test
