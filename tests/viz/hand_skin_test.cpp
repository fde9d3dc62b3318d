// The skinned hand (viz/hand_skin.h) on the real assets of models/assets/hand/.
//
// Reference numbers (vertex, triangle and per-bone counts) were read from the .glb files'
// glTF JSON and binary buffers with a separate script, not through assimp or this code.
#include "viz/hand_skin.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <vector>

#include "components/kernel/error.h"

namespace tactus::viz {
namespace {

using hand::HandDimensions;
using hand::HandModel;
using V3 = std::array<double, 3>;
using Q = std::array<double, 4>;
constexpr double kPi = 3.14159265358979323846;

std::string asset(const char* file) {
  return std::string(TACTUS_SOURCE_DIR) + "/models/assets/hand/" + file;
}
std::string asset_for(devices::Hand side) {
  return asset(side == devices::Hand::kRight ? "right.glb" : "left.glb");
}

HandDimensions dims(devices::Hand side) {
  HandDimensions d;
  d.side = side;
  return d;
}

Q axis_angle(const V3& axis, double angle_rad) {
  return to_quat(from_rotation_vector(to_eigen(axis).normalized() * angle_rad));
}
double dist(const V3& a, const V3& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}
double norm(const V3& a) {
  return std::hypot(a[0], a[1], a[2]);
}

// Every link frame of `model` in W, with H placed at X_WH.
std::vector<devices::Pose> links_W(const HandModel& model, const devices::Pose& X_WH = {}) {
  std::vector<devices::Pose> out;
  for (int l = 0; l < model.links(); ++l) out.push_back(compose(X_WH, model.link_pose(l)));
  return out;
}

// A proxy's point nearest to p, and p's signed distance to the proxy's surface (negative
// inside); both in H with the proxy at pose X.
double signed_distance(const HandModel::Proxy& proxy, const devices::Pose& X, const V3& p_H) {
  const V3 p = transform(inverse(X), p_H);  // in the proxy's frame
  if (proxy.shape == HandModel::Proxy::kCapsule) {
    const double z = std::clamp(p[2], -proxy.size[1], proxy.size[1]);
    return std::hypot(p[0], p[1], p[2] - z) - proxy.size[0];
  }
  V3 out{}, in{};
  for (int i = 0; i < 3; ++i) {
    const double d = std::abs(p[i]) - proxy.size[i];
    out[i] = std::max(d, 0.0);
    in[i] = d;
  }
  const double outside = norm(out);
  return outside > 0 ? outside : std::max({in[0], in[1], in[2]});
}

TEST(HandSkin, LoadsBothSidesWithTheAssetsCounts) {
  for (devices::Hand side : {devices::Hand::kRight, devices::Hand::kLeft}) {
    SCOPED_TRACE(side == devices::Hand::kRight ? "right" : "left");
    HandSkin skin(asset_for(side), dims(side));
    EXPECT_EQ(skin.vertices(), 1360);
    EXPECT_EQ(skin.triangles(), 2314);
    const HandModel model(dims(side));
    EXPECT_EQ(skin.pose(links_W(model)).vertices(), 3 * 2314);
    // Vertices with any weight on each link: the asset's bones merged by the bone map (palm =
    // wrist and index, middle, ring metacarpals; tips carry none).
    const std::array<int, hand::kLinkCount> expected = {686, 248, 191, 117, 217, 110, 85,  270, 107,
                                                        82,  276, 108, 71,  204, 192, 106, 92};
    for (int l = 0; l < hand::kLinkCount; ++l) {
      int n = 0;
      for (int v = 0; v < skin.vertices(); ++v) n += skin.weight(v, l) > 0;
      EXPECT_EQ(n, expected[l]) << model.link_name(l);
    }
    for (int v = 0; v < skin.vertices(); ++v) {
      double total = 0;
      for (int l = 0; l < hand::kLinkCount; ++l) total += skin.weight(v, l);
      ASSERT_NEAR(total, 1.0, 1e-12) << "vertex " << v;
    }
  }
}

TEST(HandSkin, RefusesTheOtherSideAndFilesThatAreNoSkinnedHand) {
  try {
    HandSkin skin(asset("right.glb"), dims(devices::Hand::kLeft));
    FAIL() << "a right hand fitted to a left model";
  } catch (const SpecError& e) {
    EXPECT_NE(std::string(e.what()).find("the asset is a right hand"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(HandSkin(asset("left.glb"), dims(devices::Hand::kRight)), SpecError);
  EXPECT_THROW(HandSkin(asset("missing.glb"), dims(devices::Hand::kRight)), SpecError);
  // Not a model at all (the profile is JSON), and a model without a skinned mesh.
  EXPECT_THROW(HandSkin(asset("profile.json"), dims(devices::Hand::kRight)), SpecError);
  EXPECT_THROW(HandSkin(std::string(TACTUS_SOURCE_DIR) + "/models/assets/bunny/bun_zipper_res3.ply",
                        dims(devices::Hand::kRight)),
               SpecError);
  HandSkin skin(asset("right.glb"), dims(devices::Hand::kRight));
  EXPECT_THROW(skin.pose(std::vector<devices::Pose>(3)), std::invalid_argument);
}

// Joint angles (rad, model order) of a fist with the thumb across it, and of a spread hand
// with the wrist flexed; both within the model's limits.
std::array<double, HandModel::kJoints> fist() {
  std::array<double, HandModel::kJoints> q{};
  const double d = kPi / 180;
  for (int j : {hand::kIndexProximalFlex, hand::kMiddleProximalFlex, hand::kRingProximalFlex,
                hand::kLittleProximalFlex})
    q[j] = 80 * d;
  for (int j : {hand::kIndexIntermediateFlex, hand::kMiddleIntermediateFlex,
                hand::kRingIntermediateFlex, hand::kLittleIntermediateFlex})
    q[j] = 95 * d;
  for (int j : {hand::kIndexDistalFlex, hand::kMiddleDistalFlex, hand::kRingDistalFlex,
                hand::kLittleDistalFlex})
    q[j] = 60 * d;
  q[hand::kThumbMetacarpalRot] = 60 * d;
  q[hand::kThumbMetacarpalAbd] = 40 * d;
  q[hand::kThumbProximalFlex] = 30 * d;
  q[hand::kThumbDistalFlex] = 30 * d;
  q[hand::kLittleMetacarpalArch] = 20 * d;
  return q;
}
std::array<double, HandModel::kJoints> spread() {
  std::array<double, HandModel::kJoints> q{};
  q[hand::kWristPitch] = 0.5;
  q[hand::kWristYaw] = -0.2;
  q[hand::kIndexProximalAbd] = 0.3;
  q[hand::kRingProximalAbd] = 0.3;
  q[hand::kLittleProximalAbd] = 0.4;
  q[hand::kThumbMetacarpalRot] = 1.2;
  q[hand::kThumbMetacarpalAbd] = 0.7;
  return q;
}

// Where the wrist frame is put in W for tests that do not need W = H.
const devices::Pose kX_WH{{0.3, -0.4, 0.9}, axis_angle({0.3, -1, 0.5}, 2.1)};

// Triangles of `mesh` whose corners run counter-clockwise around their vertex normals.
int outward_triangles(const DrawMesh& mesh) {
  int n = 0;
  for (int t = 0; t < mesh.vertices() / 3; ++t) {
    const float* p = &mesh.xyz_m[9 * t];
    const float* m = &mesh.normals[9 * t];
    const V3 u{p[3] - p[0], p[4] - p[1], p[5] - p[2]}, w{p[6] - p[0], p[7] - p[1], p[8] - p[2]};
    const V3 c{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    double s = 0;
    for (int k = 0; k < 3; ++k) s += c[k] * (m[k] + m[3 + k] + m[6 + k]);
    n += s > 0;
  }
  return n;
}

// At rest the skin lies on the proxies: the vertices that follow one link (weight >= 0.9) are
// within a stated distance of its proxy's surface, inside or out; measured extremes in brackets.
TEST(HandSkin, CoversTheProxiesAtRest) {
  for (devices::Hand side : {devices::Hand::kRight, devices::Hand::kLeft}) {
    SCOPED_TRACE(side == devices::Hand::kRight ? "right" : "left");
    HandSkin skin(asset_for(side), dims(side));
    const HandModel model(dims(side));
    skin.pose(links_W(model, kX_WH));
    for (size_t i = 0; i < model.proxies().size(); ++i) {
      const HandModel::Proxy& proxy = model.proxies()[i];
      SCOPED_TRACE(proxy.name);
      const devices::Pose X_W_proxy = compose(kX_WH, model.proxy_pose(i));
      // Finger distal pads within 2.5 mm [-1.8, 1.1]; other phalanges 5 mm [-3.9, 3.7]; the
      // thumb metacarpal's skin is the thenar eminence, outside its capsule [1.1, 12.6]; the
      // palm box is a 25.5 mm slab, the skin's palm is thicker (thenar, hypothenar) and thinner
      // at the edges [-11.1, 22.0], over the box's z span (the wrist stub lies beyond it).
      double lo = -5e-3, hi = 5e-3;
      if (proxy.link == hand::kIndexDistal || proxy.link == hand::kMiddleDistal ||
          proxy.link == hand::kRingDistal || proxy.link == hand::kLittleDistal)
        lo = -2.5e-3, hi = 2.5e-3;
      if (proxy.link == hand::kThumbMetacarpal) lo = 0, hi = 15e-3;
      if (proxy.link == hand::kPalm) lo = -15e-3, hi = 25e-3;
      int n = 0;
      for (int v = 0; v < skin.vertices(); ++v) {
        if (skin.weight(v, proxy.link) < 0.9) continue;
        const V3 p = skin.vertex_W_m(v);
        if (proxy.link == hand::kPalm &&
            std::abs(transform(inverse(X_W_proxy), p)[2]) > proxy.size[2])
          continue;
        const double d = signed_distance(proxy, X_W_proxy, p);
        EXPECT_GE(d, lo) << "vertex " << v;
        EXPECT_LE(d, hi) << "vertex " << v;
        ++n;
      }
      EXPECT_GE(n, 9);  // the fewest: the thumb metacarpal's
    }
    // The skin reaches each fingertip: its nearest vertex is within 3 mm [0.4, 2.3].
    for (int f = 0; f < HandModel::kFingers; ++f) {
      const V3 tip = transform(kX_WH, model.fingertip(f));
      double nearest = 1;
      for (int v = 0; v < skin.vertices(); ++v)
        nearest = std::min(nearest, dist(skin.vertex_W_m(v), tip));
      EXPECT_LT(nearest, 3e-3) << "finger " << f;
    }
  }
}

// Moving every link by one rigid motion T moves every vertex and normal by T (the weights sum
// to 1): 1e-9 m and 1e-9 in double, 1e-6 in the float triangles.
TEST(HandSkin, ARigidMotionOfEveryLinkMovesTheSkinByIt) {
  HandSkin skin(asset("right.glb"), dims(devices::Hand::kRight));
  HandModel model(dims(devices::Hand::kRight));
  model.set_state(fist());
  const devices::Pose T{{0.25, -0.6, 0.35}, axis_angle({1, 2, 3}, 0.7)};
  const std::vector<devices::Pose> X = links_W(model, kX_WH),
                                   TX = links_W(model, compose(T, kX_WH));
  skin.pose(X);
  std::vector<V3> p, n;
  for (int v = 0; v < skin.vertices(); ++v) {
    p.push_back(skin.vertex_W_m(v));
    n.push_back(skin.normal_W(v));
  }
  const DrawMesh before = skin.pose(X);
  const DrawMesh& after = skin.pose(TX);
  for (int v = 0; v < skin.vertices(); ++v) {
    EXPECT_LT(dist(skin.vertex_W_m(v), transform(T, p[v])), 1e-9) << "vertex " << v;
    EXPECT_LT(dist(skin.normal_W(v), rotate(T.q, n[v])), 1e-9) << "vertex " << v;
  }
  for (int c = 0; c < after.vertices(); ++c) {
    const V3 b{before.xyz_m[3 * c], before.xyz_m[3 * c + 1], before.xyz_m[3 * c + 2]};
    const V3 a{after.xyz_m[3 * c], after.xyz_m[3 * c + 1], after.xyz_m[3 * c + 2]};
    ASSERT_LT(dist(a, transform(T, b)), 1e-6) << "corner " << c;
  }
}

// Bending the index PIP moves exactly the skin weighted to the index intermediate and distal
// phalanges (132 vertices in the asset); the rest, the thumb's and little finger's included,
// keeps its bits. The 22 vertices on the distal phalanx alone move with it rigidly, palmward.
TEST(HandSkin, BendingTheIndexPipMovesOnlyItsSkin) {
  HandSkin skin(asset("right.glb"), dims(devices::Hand::kRight));
  HandModel model(dims(devices::Hand::kRight));
  std::array<double, HandModel::kJoints> q = spread();
  q[hand::kWristPitch] = 0;  // W = H and the palm at rest: "palmward" is -y
  model.set_state(q);
  const std::vector<devices::Pose> X0 = links_W(model);
  skin.pose(X0);
  std::vector<V3> p0;
  for (int v = 0; v < skin.vertices(); ++v) p0.push_back(skin.vertex_W_m(v));
  q[hand::kIndexIntermediateFlex] = 60 * kPi / 180;
  model.set_state(q);
  const std::vector<devices::Pose> X1 = links_W(model);
  skin.pose(X1);
  const devices::Pose D = compose(X1[hand::kIndexDistal], inverse(X0[hand::kIndexDistal]));
  int moved = 0, rigid = 0, thumb = 0, little = 0;
  for (int v = 0; v < skin.vertices(); ++v) {
    const V3 p1 = skin.vertex_W_m(v);
    const double w = skin.weight(v, hand::kIndexIntermediate) + skin.weight(v, hand::kIndexDistal);
    if (w == 0) {
      EXPECT_EQ(p1, p0[v]) << "vertex " << v;
    } else {
      EXPECT_GT(dist(p1, p0[v]), 0) << "vertex " << v;
      ++moved;
    }
    if (skin.weight(v, hand::kIndexDistal) == 1) {
      EXPECT_LT(dist(p1, transform(D, p0[v])), 1e-12) << "vertex " << v;
      EXPECT_LT(p1[1] - p0[v][1], -0.02) << "vertex " << v;
      ++rigid;
    }
    double w_thumb = 0, w_little = 0;
    for (int l : {hand::kThumbMetacarpal, hand::kThumbProximal, hand::kThumbDistal})
      w_thumb += skin.weight(v, l);
    for (int l : {hand::kLittleMetacarpal, hand::kLittleProximal, hand::kLittleIntermediate,
                  hand::kLittleDistal})
      w_little += skin.weight(v, l);
    if (std::abs(w_thumb - 1) < 1e-12 || std::abs(w_little - 1) < 1e-12) {
      EXPECT_EQ(p1, p0[v]) << "vertex " << v;
      ++(w_thumb > 0.5 ? thumb : little);
    }
  }
  EXPECT_EQ(moved, 132);
  EXPECT_EQ(rigid, 22);
  EXPECT_EQ(thumb, 120);
  EXPECT_EQ(little, 143);
}

// The two assets are mirror images as point sets (the left's vertices are in another order for
// a third of them), so with mirrored models every left vertex has a mirrored right vertex
// nearby: within 3.5 mm [2.7], half of them within 0.5 mm [0.35] (the assets' joints differ by
// up to a few mm between sides, and the fit follows the joints). Among the right vertices at
// that place (the wrist opening's rim has two, with side and cap normals) one has a mirrored
// normal within 30 deg.
TEST(HandSkin, LeftIsTheMirrorOfRight) {
  HandSkin right(asset("right.glb"), dims(devices::Hand::kRight));
  HandSkin left(asset("left.glb"), dims(devices::Hand::kLeft));
  HandModel model_right(dims(devices::Hand::kRight)), model_left(dims(devices::Hand::kLeft));
  model_right.set_state(spread());
  model_left.set_state(spread());
  right.pose(links_W(model_right, kX_WH));
  left.pose(links_W(model_left, kX_WH));
  // The mirror through H's yz plane, in W.
  const auto mirror = [](const V3& a_W, bool direction) {
    V3 a = direction ? rotate(inverse(kX_WH).q, a_W) : transform(inverse(kX_WH), a_W);
    a[0] = -a[0];
    return direction ? rotate(kX_WH.q, a) : transform(kX_WH, a);
  };
  std::vector<V3> p, n;
  for (int k = 0; k < right.vertices(); ++k) {
    p.push_back(mirror(right.vertex_W_m(k), false));
    n.push_back(mirror(right.normal_W(k), true));
  }
  std::vector<double> gaps;
  for (int v = 0; v < left.vertices(); ++v) {
    const V3 pl = left.vertex_W_m(v), nl = left.normal_W(v);
    double gap = 1, cos_best = -1;
    for (const V3& pr : p) gap = std::min(gap, dist(pr, pl));
    for (size_t k = 0; k < p.size(); ++k)
      if (dist(p[k], pl) <= gap + 1e-6)
        cos_best = std::max(cos_best, n[k][0] * nl[0] + n[k][1] * nl[1] + n[k][2] * nl[2]);
    EXPECT_LT(gap, 3.5e-3) << "vertex " << v;
    EXPECT_GT(cos_best, std::cos(kPi / 6)) << "vertex " << v;
    gaps.push_back(gap);
  }
  std::nth_element(gaps.begin(), gaps.begin() + static_cast<std::ptrdiff_t>(gaps.size() / 2),
                   gaps.end());
  EXPECT_LT(gaps[gaps.size() / 2], 0.5e-3);
}

// Normals are unit length (1e-6 in float) and point out of the skin: at every vertex that
// follows a phalanx (weight >= 0.9) the normal is within 72 deg of the direction away from its
// capsule's axis, on both sides. Triangles run counter-clockwise around their normals, all of
// them with the hand spread, but linear blend skinning folds some where the skin between two
// links is bent far from the asset's rest: the palmar creases of a fist (45 right, 57 left of
// 2,314 flip: at least 97 % hold) and the web between an adducted thumb and the index (17 at
// rest, where our thumb lies in the palm plane and the asset's is abducted: at most 20).
TEST(HandSkin, NormalsAreUnitAndPointOut) {
  for (devices::Hand side : {devices::Hand::kRight, devices::Hand::kLeft}) {
    SCOPED_TRACE(side == devices::Hand::kRight ? "right" : "left");
    HandSkin skin(asset_for(side), dims(side));
    HandModel model(dims(side));
    const std::array<std::array<double, HandModel::kJoints>, 2> poses = {fist(), spread()};
    for (const auto& q : poses) {
      model.set_state(q);
      const DrawMesh& mesh = skin.pose(links_W(model, kX_WH));
      for (int c = 0; c < mesh.vertices(); ++c) {
        const V3 n{mesh.normals[3 * c], mesh.normals[3 * c + 1], mesh.normals[3 * c + 2]};
        ASSERT_NEAR(norm(n), 1.0, 1e-6) << "corner " << c;
      }
      if (&q == &poses[0])
        EXPECT_GE(outward_triangles(mesh), 0.97 * skin.triangles());
      else
        EXPECT_EQ(outward_triangles(mesh), skin.triangles());
      for (size_t i = 1; i < model.proxies().size(); ++i) {
        const HandModel::Proxy& proxy = model.proxies()[i];
        const devices::Pose X_proxy_W = inverse(compose(kX_WH, model.proxy_pose(i)));
        for (int v = 0; v < skin.vertices(); ++v) {
          if (skin.weight(v, proxy.link) < 0.9) continue;
          const V3 p = transform(X_proxy_W, skin.vertex_W_m(v)),
                   n = rotate(X_proxy_W.q, skin.normal_W(v));
          const V3 r{p[0], p[1], p[2] - std::clamp(p[2], -proxy.size[1], proxy.size[1])};
          EXPECT_GT((r[0] * n[0] + r[1] * n[1] + r[2] * n[2]) / norm(r), 0.3)
              << proxy.name << " vertex " << v;
        }
      }
    }
    model.set_state({});
    EXPECT_GE(outward_triangles(skin.pose(links_W(model))), skin.triangles() - 20);
  }
}

// pose() depends on its input alone: two skins, or one skin after another pose, give the same
// bytes.
TEST(HandSkin, PoseIsDeterministic) {
  HandSkin a(asset("left.glb"), dims(devices::Hand::kLeft));
  HandSkin b(asset("left.glb"), dims(devices::Hand::kLeft));
  HandModel model(dims(devices::Hand::kLeft));
  model.set_state(fist());
  const std::vector<devices::Pose> X1 = links_W(model, kX_WH);
  model.set_state(spread());
  const std::vector<devices::Pose> X2 = links_W(model);
  const DrawMesh first = a.pose(X1);
  const auto same = [&](const DrawMesh& m) {
    return m.xyz_m.size() == first.xyz_m.size() && m.normals.size() == first.normals.size() &&
           std::memcmp(m.xyz_m.data(), first.xyz_m.data(), 4 * m.xyz_m.size()) == 0 &&
           std::memcmp(m.normals.data(), first.normals.data(), 4 * m.normals.size()) == 0;
  };
  EXPECT_TRUE(same(b.pose(X1)));
  EXPECT_FALSE(same(a.pose(X2)));
  EXPECT_TRUE(same(a.pose(X1)));
}

}  // namespace
}  // namespace tactus::viz
