#include "viz/hand_skin.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <cstddef>
#include <stdexcept>

#include "components/kernel/error.h"

namespace tactus::viz {
namespace {

using hand::LinkId;
using V3 = std::array<double, 3>;

// The bone map of the header: a weighted asset bone, its link, and how it is fitted. A bone fit
// needs the bone's asset length: to the joint `end`, or (distal bones, end null) to the farthest
// skin along the bone.
struct BoneMap {
  const char* bone;
  LinkId link;
  bool palm_fit;
  const char* end;
};
constexpr BoneMap kBones[] = {
    {"wrist", hand::kPalm, true, nullptr},
    {"index-finger-metacarpal", hand::kPalm, true, nullptr},
    {"middle-finger-metacarpal", hand::kPalm, true, nullptr},
    {"ring-finger-metacarpal", hand::kPalm, true, nullptr},
    {"pinky-finger-metacarpal", hand::kLittleMetacarpal, true, nullptr},
    {"thumb-metacarpal", hand::kThumbMetacarpal, false, "thumb-phalanx-proximal"},
    {"thumb-phalanx-proximal", hand::kThumbProximal, false, "thumb-phalanx-distal"},
    {"thumb-phalanx-distal", hand::kThumbDistal, false, nullptr},
    {"index-finger-phalanx-proximal", hand::kIndexProximal, false,
     "index-finger-phalanx-intermediate"},
    {"index-finger-phalanx-intermediate", hand::kIndexIntermediate, false,
     "index-finger-phalanx-distal"},
    {"index-finger-phalanx-distal", hand::kIndexDistal, false, nullptr},
    {"middle-finger-phalanx-proximal", hand::kMiddleProximal, false,
     "middle-finger-phalanx-intermediate"},
    {"middle-finger-phalanx-intermediate", hand::kMiddleIntermediate, false,
     "middle-finger-phalanx-distal"},
    {"middle-finger-phalanx-distal", hand::kMiddleDistal, false, nullptr},
    {"ring-finger-phalanx-proximal", hand::kRingProximal, false,
     "ring-finger-phalanx-intermediate"},
    {"ring-finger-phalanx-intermediate", hand::kRingIntermediate, false,
     "ring-finger-phalanx-distal"},
    {"ring-finger-phalanx-distal", hand::kRingDistal, false, nullptr},
    {"pinky-finger-phalanx-proximal", hand::kLittleProximal, false,
     "pinky-finger-phalanx-intermediate"},
    {"pinky-finger-phalanx-intermediate", hand::kLittleIntermediate, false,
     "pinky-finger-phalanx-distal"},
    {"pinky-finger-phalanx-distal", hand::kLittleDistal, false, nullptr},
};
// The MCP joints that fix the palm fit, index to little: the asset bone and our link.
constexpr const char* kMcpBones[] = {
    "index-finger-phalanx-proximal", "middle-finger-phalanx-proximal",
    "ring-finger-phalanx-proximal", "pinky-finger-phalanx-proximal"};
constexpr LinkId kMcpLinks[] = {hand::kIndexProximal, hand::kMiddleProximal, hand::kRingProximal,
                                hand::kLittleProximal};

// p -> M p + t, M row-major.
struct Affine {
  std::array<double, 9> M{1, 0, 0, 0, 1, 0, 0, 0, 1};
  V3 t{};
  V3 operator()(const V3& p) const {
    V3 r = t;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r[i] += M[3 * i + j] * p[j];
    return r;
  }
  // The linear part on a direction.
  V3 linear(const V3& d) const {
    V3 r{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r[i] += M[3 * i + j] * d[j];
    return r;
  }
};

// a after b.
Affine compose(const Affine& a, const Affine& b) {
  Affine r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      r.M[3 * i + j] = 0;
      for (int k = 0; k < 3; ++k) r.M[3 * i + j] += a.M[3 * i + k] * b.M[3 * k + j];
    }
  r.t = a(b.t);
  return r;
}

// The cofactor matrix: the inverse transpose times the determinant.
std::array<double, 9> cofactor(const std::array<double, 9>& m) {
  const auto c = [&](int r0, int r1, int c0, int c1) {
    return m[3 * r0 + c0] * m[3 * r1 + c1] - m[3 * r0 + c1] * m[3 * r1 + c0];
  };
  return {c(1, 2, 1, 2),  -c(1, 2, 0, 2), c(1, 2, 0, 1),  -c(0, 2, 1, 2), c(0, 2, 0, 2),
          -c(0, 2, 0, 1), c(0, 1, 1, 2),  -c(0, 1, 0, 2), c(0, 1, 0, 1)};
}

Affine inverse(const Affine& a) {
  const std::array<double, 9> C = cofactor(a.M);
  const double det = a.M[0] * C[0] + a.M[1] * C[1] + a.M[2] * C[2];
  Affine r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.M[3 * i + j] = C[3 * j + i] / det;
  const V3 t = r.linear(a.t);
  r.t = {-t[0], -t[1], -t[2]};
  return r;
}

Affine from_assimp(const aiMatrix4x4& m) {  // row-major, translation in a4 b4 c4
  return {{m.a1, m.a2, m.a3, m.b1, m.b2, m.b3, m.c1, m.c2, m.c3}, {m.a4, m.b4, m.c4}};
}

// A pose's rotation (row-major) and origin; the quaternion is normalised first.
std::array<double, 12> frame(const devices::Pose& X) {
  const Eigen::Matrix3d R = to_eigen(X.q).normalized().toRotationMatrix();
  return {R(0, 0), R(0, 1), R(0, 2), R(1, 0),  R(1, 1),  R(1, 2),
          R(2, 0), R(2, 1), R(2, 2), X.p_m[0], X.p_m[1], X.p_m[2]};
}

Affine to_affine(const devices::Pose& X) {
  const std::array<double, 12> f = frame(X);
  Affine a;
  std::copy(f.begin(), f.begin() + 9, a.M.begin());
  a.t = {f[9], f[10], f[11]};
  return a;
}

V3 unit(const V3& v) {
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return {v[0] / n, v[1] / n, v[2] / n};
}

const aiMesh& skinned_mesh(const aiScene& scene, const std::string& path) {
  for (unsigned i = 0; i < scene.mNumMeshes; ++i) {
    const aiMesh& m = *scene.mMeshes[i];
    if (m.mNumBones > 0 && m.HasNormals()) return m;
  }
  throw SpecError(SourceLoc{path}, "hand skin: no skinned mesh with normals");
}

}  // namespace

HandSkin::HandSkin(const std::string& glb_path, const hand::HandDimensions& dims) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(glb_path, aiProcess_Triangulate);
  if (!scene)
    throw SpecError(SourceLoc{glb_path},
                    std::string("hand skin: cannot read: ") + importer.GetErrorString());
  const aiMesh& mesh = skinned_mesh(*scene, glb_path);
  const auto fail = [&](const std::string& why) {
    return SpecError(SourceLoc{glb_path}, "hand skin: " + why);
  };
  // Inverse bind matrices by bone name: the mesh's coordinates in the bone's bind frame.
  const auto offset = [&](const std::string& name) -> const aiBone& {
    for (unsigned b = 0; b < mesh.mNumBones; ++b)
      if (name == mesh.mBones[b]->mName.C_Str()) return *mesh.mBones[b];
    throw fail("no bone " + name);
  };
  const Affine O_wrist = from_assimp(offset("wrist").mOffsetMatrix);  // mesh -> H
  const auto origin_H = [&](const char* bone) {
    return O_wrist(inverse(from_assimp(offset(bone).mOffsetMatrix)).t);
  };

  const hand::HandModel model(dims);  // at rest
  const auto rest = [&](int link) { return model.link_pose(link).p_m; };
  // The asset's side: our right thumb is at -x in H, the left's at +x.
  const bool asset_right = origin_H("thumb-metacarpal")[0] < 0;
  if (asset_right != (dims.side == devices::Hand::kRight))
    throw fail(std::string("the asset is a ") + (asset_right ? "right" : "left") +
               " hand, the model a " + (asset_right ? "left" : "right") + " one");

  // Palm fit: x' = a x + b, y' = a y, z' = c z in H.
  std::array<V3, 4> mcp_asset;
  double depth_asset = 0, depth = 0;
  for (int f = 0; f < 4; ++f) {
    mcp_asset[f] = origin_H(kMcpBones[f]);
    depth_asset += mcp_asset[f][2];
    depth += rest(kMcpLinks[f])[2];
  }
  const double a = (rest(hand::kLittleProximal)[0] - rest(hand::kIndexProximal)[0]) /
                   (mcp_asset[3][0] - mcp_asset[0][0]);
  const double b = rest(hand::kIndexProximal)[0] - a * mcp_asset[0][0];
  const Affine palm_fit =
      compose(Affine{{a, 0, 0, 0, a, 0, 0, 0, depth / depth_asset}, {b, 0, 0}}, O_wrist);

  // Each mapped bone's fit: mesh coordinates -> its link's rest frame.
  const unsigned nv = mesh.mNumVertices;
  const auto vertex = [&](unsigned v) {
    return V3{mesh.mVertices[v].x, mesh.mVertices[v].y, mesh.mVertices[v].z};
  };
  std::vector<std::array<double, hand::kLinkCount>> weights(nv);
  std::array<Affine, hand::kLinkCount> fit{};
  std::array<bool, hand::kLinkCount> mapped{};
  for (const BoneMap& m : kBones) {
    const aiBone& bone = offset(m.bone);
    for (unsigned k = 0; k < bone.mNumWeights; ++k) {
      const aiVertexWeight& w = bone.mWeights[k];
      if (w.mVertexId >= nv) throw fail(std::string("bad vertex index in bone ") + m.bone);
      weights[w.mVertexId][m.link] += w.mWeight;
    }
    if (mapped[m.link]) continue;  // the palm's other bones share its fit
    mapped[m.link] = true;
    if (m.palm_fit) {
      fit[m.link] = compose(inverse(to_affine(model.link_pose(m.link))), palm_fit);
      continue;
    }
    const Affine O = from_assimp(bone.mOffsetMatrix);
    double length_asset = 0;
    if (m.end) {
      const V3 e = O(inverse(from_assimp(offset(m.end).mOffsetMatrix)).t);
      length_asset = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
    } else {
      for (unsigned k = 0; k < bone.mNumWeights; ++k)
        if (bone.mWeights[k].mWeight >= 0.5)
          length_asset = std::max(length_asset, -O(vertex(bone.mWeights[k].mVertexId))[2]);
    }
    if (!(length_asset > 0)) throw fail(std::string("bone ") + m.bone + " has no length");
    const double k = model.link_length(m.link) / length_asset;
    fit[m.link] = compose(Affine{{a, 0, 0, 0, a, 0, 0, 0, k}, {}}, O);
  }
  for (unsigned bi = 0; bi < mesh.mNumBones; ++bi) {
    const aiBone& bone = *mesh.mBones[bi];
    const bool known = std::any_of(std::begin(kBones), std::end(kBones), [&](const BoneMap& m) {
      return bone.mName == aiString(m.bone);
    });
    if (known) continue;
    for (unsigned k = 0; k < bone.mNumWeights; ++k)
      if (bone.mWeights[k].mWeight != 0)
        throw fail(std::string("bone ") + bone.mName.C_Str() + " is weighted but not mapped");
  }

  // Influences, heaviest first, weights scaled to sum to 1.
  first_.reserve(nv + 1);
  first_.push_back(0);
  for (unsigned v = 0; v < nv; ++v) {
    double total = 0;
    for (double w : weights[v]) total += w;
    if (!(total > 0)) throw fail("vertex " + std::to_string(v) + " has no weight");
    const V3 p = vertex(v), n = {mesh.mNormals[v].x, mesh.mNormals[v].y, mesh.mNormals[v].z};
    const size_t begin = influences_.size();
    for (int l = 0; l < hand::kLinkCount; ++l)
      if (weights[v][l] > 0)
        influences_.push_back(
            {l, weights[v][l] / total, fit[l](p), unit(Affine{cofactor(fit[l].M), {}}.linear(n))});
    std::stable_sort(influences_.begin() + static_cast<std::ptrdiff_t>(begin), influences_.end(),
                     [](const Influence& x, const Influence& y) { return x.weight > y.weight; });
    first_.push_back(static_cast<int>(influences_.size()));
  }
  for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
    const aiFace& face = mesh.mFaces[f];
    if (face.mNumIndices != 3) continue;  // points and lines
    for (int c = 0; c < 3; ++c) corners_.push_back(static_cast<int>(face.mIndices[c]));
  }
  xyz_W_m_.assign(3 * nv, 0.0);
  n_W_.assign(3 * nv, 0.0);
  mesh_.xyz_m.assign(3 * corners_.size(), 0.0f);
  mesh_.normals.assign(3 * corners_.size(), 0.0f);
}

double HandSkin::weight(int v, int link) const {
  for (int k = first_[v]; k < first_[v + 1]; ++k)
    if (influences_[k].link == link) return influences_[k].weight;
  return 0;
}

const DrawMesh& HandSkin::pose(const std::vector<devices::Pose>& X_W_links) {
  if (X_W_links.size() != static_cast<size_t>(hand::kLinkCount))
    throw std::invalid_argument("HandSkin::pose: " + std::to_string(X_W_links.size()) +
                                " link frames, expected " + std::to_string(hand::kLinkCount));
  for (int l = 0; l < hand::kLinkCount; ++l) X_W_[l] = frame(X_W_links[l]);
  const int nv = vertices();
  for (int v = 0; v < nv; ++v) {
    double p[3] = {0, 0, 0}, n[3] = {0, 0, 0};
    for (int k = first_[v]; k < first_[v + 1]; ++k) {
      const Influence& f = influences_[k];
      const std::array<double, 12>& X = X_W_[f.link];
      for (int i = 0; i < 3; ++i) {
        const double* r = &X[3 * i];
        p[i] += f.weight * (r[0] * f.u_m[0] + r[1] * f.u_m[1] + r[2] * f.u_m[2] + X[9 + i]);
        n[i] += f.weight * (r[0] * f.m[0] + r[1] * f.m[1] + r[2] * f.m[2]);
      }
    }
    double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!(len > 1e-9)) {  // opposite normals cancel (links turned ~180 deg apart): heaviest one
      const Influence& f = influences_[first_[v]];
      const std::array<double, 12>& X = X_W_[f.link];
      for (int i = 0; i < 3; ++i)
        n[i] = X[3 * i] * f.m[0] + X[3 * i + 1] * f.m[1] + X[3 * i + 2] * f.m[2];
      len = 1;
    }
    for (int i = 0; i < 3; ++i) {
      xyz_W_m_[3 * v + i] = p[i];
      n_W_[3 * v + i] = n[i] / len;
    }
  }
  for (size_t c = 0; c < corners_.size(); ++c)
    for (size_t i = 0; i < 3; ++i) {
      const size_t src = 3 * static_cast<size_t>(corners_[c]) + i;
      mesh_.xyz_m[3 * c + i] = static_cast<float>(xyz_W_m_[src]);
      mesh_.normals[3 * c + i] = static_cast<float>(n_W_[src]);
    }
  return mesh_;
}

std::array<double, 3> HandSkin::vertex_W_m(int v) const {
  return {xyz_W_m_[3 * v], xyz_W_m_[3 * v + 1], xyz_W_m_[3 * v + 2]};
}

std::array<double, 3> HandSkin::normal_W(int v) const {
  return {n_W_[3 * v], n_W_[3 * v + 1], n_W_[3 * v + 2]};
}

}  // namespace tactus::viz
