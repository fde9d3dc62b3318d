// VRML97 (and VRML 1.0 / Open Inventor) through Coin3D, giving the same structure as assimp:
// a node tree with names and transforms, meshes in their node's frame. The mapping
// (docs/import.md, "VRML through Coin3D"):
//   - the root SceneNode stands for the file and is named after it (like assimp's OBJ/PLY/STL
//     root); the scene graph hangs below it;
//   - every VRML Transform becomes a SceneNode (named by its DEF name, "" without one) whose
//     to_parent is its translation, rotation, scale, scaleOrientation and center;
//   - every other grouping node (Group, Separator, Switch, LOD, Anchor, Collision, ...) becomes
//     a SceneNode only if it has a DEF name, with the transform from its parent SceneNode's frame
//     to the place where it stands (identity in VRML97, where only Transforms move frames);
//     unnamed ones are transparent;
//   - every shape that yields triangles becomes one mesh of the nearest enclosing SceneNode, in
//     that node's frame (Inventor-style transform nodes between them are applied to the
//     vertices); identical positions within a shape share one vertex;
//   - a VRML Shape's Material gives the diffuse colour and 1 - transparency as alpha; a Shape
//     without Material has no material (-1); an Inventor shape takes the current material.
#include <Inventor/SbMatrix.h>
#include <Inventor/SbRotation.h>
#include <Inventor/SoDB.h>
#include <Inventor/SoInput.h>
#include <Inventor/SoPath.h>
#include <Inventor/SoPrimitiveVertex.h>
#include <Inventor/VRMLnodes/SoVRMLAppearance.h>
#include <Inventor/VRMLnodes/SoVRMLCoordinate.h>
#include <Inventor/VRMLnodes/SoVRMLElevationGrid.h>
#include <Inventor/VRMLnodes/SoVRMLExtrusion.h>
#include <Inventor/VRMLnodes/SoVRMLIndexedFaceSet.h>
#include <Inventor/VRMLnodes/SoVRMLMaterial.h>
#include <Inventor/VRMLnodes/SoVRMLShape.h>
#include <Inventor/VRMLnodes/SoVRMLTransform.h>
#include <Inventor/actions/SoCallbackAction.h>
#include <Inventor/errors/SoDebugError.h>
#include <Inventor/errors/SoReadError.h>
#include <Inventor/nodes/SoGroup.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoShape.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>

#include "components/kernel/error.h"
#include "models/scene/import_detail.h"

namespace tactus::models::detail {
namespace {

// Coin keeps global state (the database, error handlers): one import at a time.
std::mutex coin_mutex;

Mat4 from_sb(const SbMatrix& m) {
  // SbMatrix multiplies row vectors (p' = p M, translation in row 3): transpose it.
  Mat4 r{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r[i * 4 + j] = m[j][i];
  return r;
}

Mat4 translation(const SbVec3f& t, double sign = 1) {
  Mat4 r = identity();
  for (int i = 0; i < 3; ++i) r[i * 4 + 3] = sign * t[i];
  return r;
}

Mat4 rotation(const SbRotation& q, bool inverse = false) {
  float x, y, z, w;
  q.getValue(x, y, z, w);
  double qx = x, qy = y, qz = z, qw = w;
  const double n = std::sqrt(qx * qx + qy * qy + qz * qz + qw * qw);
  if (n > 0) qx /= n, qy /= n, qz /= n, qw /= n;
  if (inverse) qx = -qx, qy = -qy, qz = -qz;
  return {1 - 2 * (qy * qy + qz * qz),
          2 * (qx * qy - qz * qw),
          2 * (qx * qz + qy * qw),
          0,
          2 * (qx * qy + qz * qw),
          1 - 2 * (qx * qx + qz * qz),
          2 * (qy * qz - qx * qw),
          0,
          2 * (qx * qz - qy * qw),
          2 * (qy * qz + qx * qw),
          1 - 2 * (qx * qx + qy * qy),
          0,
          0,
          0,
          0,
          1};
}

// T · C · R · SR · S · SR⁻¹ · C⁻¹, as VRML97 defines Transform.
Mat4 vrml_transform(const SoVRMLTransform& t) {
  Mat4 s = identity();
  const SbVec3f sc = t.scale.getValue();
  for (int i = 0; i < 3; ++i) s[i * 4 + i] = sc[i];
  const SbRotation so = t.scaleOrientation.getValue();
  Mat4 m = translation(t.translation.getValue());
  m = mul(m, translation(t.center.getValue()));
  m = mul(m, rotation(t.rotation.getValue()));
  m = mul(m, rotation(so));
  m = mul(m, s);
  m = mul(m, rotation(so, true));
  return mul(m, translation(t.center.getValue(), -1));
}

struct TmpNode {
  std::string name;
  Mat4 to_parent = identity();
  std::vector<int> meshes, children;
};

struct Reader {
  struct Open {
    int depth;   // path length of the Coin node (0: the file)
    int node;    // index into nodes
    Mat4 world;  // this SceneNode's frame in world coordinates, as Coin computes it
    bool observed;
  };
  std::vector<TmpNode> nodes;
  std::vector<Open> stack;
  ImportedModel model;
  std::string error;
  // The shape being traversed.
  int mesh = -1;   // created at its first triangle
  int owner = -1;  // SceneNode index
  int material = -1;
  bool flip = false, rel_identity = true;
  std::string shape_name;
  Mat4 rel = identity();  // shape coordinates → owner frame
  std::map<std::array<double, 3>, uint32_t> index;
  int shape_count = 0;
  SoVRMLShape* vrml_shape = nullptr;  // the last VRML Shape entered (its geometry follows)
};

int material_index(Reader& r, const Material& m) {
  for (size_t i = 0; i < r.model.materials.size(); ++i) {
    const auto& o = r.model.materials[i];
    if (o.name == m.name && o.diffuse_rgba == m.diffuse_rgba) return static_cast<int>(i);
  }
  r.model.materials.push_back(m);
  return static_cast<int>(r.model.materials.size()) - 1;
}

// Coin quietly replaces an out-of-range coordIndex; report it instead.
void check_indices(Reader& r, const SoVRMLIndexedFaceSet& ifs) {
  const SoNode* coord = ifs.coord.getValue();
  if (!coord || !coord->isOfType(SoVRMLCoordinate::getClassTypeId())) return;
  const int n = static_cast<const SoVRMLCoordinate*>(coord)->point.getNum();
  const int count = ifs.coordIndex.getNum();
  const int32_t* idx = ifs.coordIndex.getValues(0);
  for (int i = 0; i < count; ++i)
    if (idx[i] < -1 || idx[i] >= n) {
      std::string name = ifs.getName().getString();
      r.error = "IndexedFaceSet" + (name.empty() ? std::string() : " \"" + name + "\"") +
                ": coordIndex " + std::to_string(idx[i]) + " is out of range (" +
                std::to_string(n) + " points)";
      return;
    }
}

void start_shape(Reader& r, SoCallbackAction* action, SoNode* node) {
  Reader::Open& top = r.stack.back();
  r.owner = top.node;
  r.mesh = -1;
  r.index.clear();
  ++r.shape_count;
  const Mat4 m = from_sb(action->getModelMatrix());
  r.rel_identity = m == top.world;
  r.rel = r.rel_identity ? identity() : mul(affine_inverse(top.world), m);
  r.flip = false;
  if (node->isOfType(SoVRMLIndexedFaceSet::getClassTypeId())) {
    auto* ifs = static_cast<SoVRMLIndexedFaceSet*>(node);
    r.flip = !ifs->ccw.getValue();
    check_indices(r, *ifs);
  } else if (node->isOfType(SoVRMLElevationGrid::getClassTypeId()))
    r.flip = !static_cast<SoVRMLElevationGrid*>(node)->ccw.getValue();
  else if (node->isOfType(SoVRMLExtrusion::getClassTypeId()))
    r.flip = !static_cast<SoVRMLExtrusion*>(node)->ccw.getValue();
  // A VRML geometry node belongs to the Shape whose geometry field holds it.
  SoVRMLShape* shape =
      r.vrml_shape && r.vrml_shape->geometry.getValue() == node ? r.vrml_shape : nullptr;
  // The mesh's name: the geometry's DEF name, else its VRML Shape's, else "shape N".
  r.shape_name = node->getName().getString();
  if (r.shape_name.empty() && shape) r.shape_name = shape->getName().getString();
  if (r.shape_name.empty()) r.shape_name = "shape " + std::to_string(r.shape_count);
  // Material.
  r.material = -1;
  if (shape) {
    SoNode* app = shape->appearance.getValue();
    if (app && app->isOfType(SoVRMLAppearance::getClassTypeId())) {
      SoNode* mat = static_cast<SoVRMLAppearance*>(app)->material.getValue();
      if (mat && mat->isOfType(SoVRMLMaterial::getClassTypeId())) {
        const auto* vm = static_cast<SoVRMLMaterial*>(mat);
        const SbColor c = vm->diffuseColor.getValue();
        r.material =
            material_index(r, Material{mat->getName().getString(),
                                       {c[0], c[1], c[2], 1.0 - vm->transparency.getValue()}});
      }
    }
  } else {
    SbColor ambient, diffuse, specular, emission;
    float shininess = 0, transparency = 0;
    action->getMaterial(ambient, diffuse, specular, emission, shininess, transparency, 0);
    r.material =
        material_index(r, Material{"", {diffuse[0], diffuse[1], diffuse[2], 1.0 - transparency}});
  }
}

SoCallbackAction::Response pre_node(void* data, SoCallbackAction* action, const SoNode* cnode) {
  auto& r = *static_cast<Reader*>(data);
  if (!r.error.empty()) return SoCallbackAction::ABORT;
  SoNode* node = const_cast<SoNode*>(cnode);
  const SoPath* path = action->getCurPath();
  const int depth = path->getLength();
  while (r.stack.size() > 1 && r.stack.back().depth >= depth) r.stack.pop_back();
  Reader::Open& top = r.stack.back();
  // The first node inside a SceneNode sees the frame Coin uses for everything in it.
  if (!top.observed && depth == top.depth + 1) {
    top.world = from_sb(action->getModelMatrix());
    top.observed = true;
  }
  try {
    if (node->isOfType(SoShape::getClassTypeId())) {
      start_shape(r, action, node);
      return r.error.empty() ? SoCallbackAction::CONTINUE : SoCallbackAction::ABORT;
    }
    if (node->isOfType(SoVRMLShape::getClassTypeId())) {
      r.vrml_shape = static_cast<SoVRMLShape*>(node);
      return SoCallbackAction::CONTINUE;
    }
    if (!node->isOfType(SoGroup::getClassTypeId())) return SoCallbackAction::CONTINUE;
    const bool is_transform = node->isOfType(SoVRMLTransform::getClassTypeId());
    const std::string name = node->getName().getString();
    if (!is_transform && name.empty()) return SoCallbackAction::CONTINUE;
    const Mat4 here = from_sb(action->getModelMatrix());
    const Mat4 local =
        is_transform ? vrml_transform(*static_cast<SoVRMLTransform*>(node)) : identity();
    TmpNode n;
    n.name = name;
    n.to_parent = here == top.world ? local : mul(mul(affine_inverse(top.world), here), local);
    const int id = static_cast<int>(r.nodes.size());
    r.nodes[top.node].children.push_back(id);
    r.nodes.push_back(std::move(n));
    // Until a child shows Coin's own matrix, the frame is computed from the fields.
    r.stack.push_back({depth, id, mul(here, local), !is_transform});
  } catch (const std::exception&) {
    r.error = "a transform above \"" + std::string(node->getName().getString()) + "\" is singular";
    return SoCallbackAction::ABORT;
  }
  return SoCallbackAction::CONTINUE;
}

void triangle(void* data, SoCallbackAction*, const SoPrimitiveVertex* v1,
              const SoPrimitiveVertex* v2, const SoPrimitiveVertex* v3) {
  auto& r = *static_cast<Reader*>(data);
  if (!r.error.empty() || r.owner < 0) return;
  if (r.mesh < 0) {
    r.mesh = static_cast<int>(r.model.meshes.size());
    r.model.meshes.push_back(geometry::TriMesh{r.shape_name, {}, {}});
    r.model.mesh_material.push_back(r.material);
    r.nodes[r.owner].meshes.push_back(r.mesh);
  }
  auto& mesh = r.model.meshes[r.mesh];
  const auto vertex = [&](const SoPrimitiveVertex* v) {
    const SbVec3f& p = v->getPoint();
    geometry::Vec3 q{p[0], p[1], p[2]};
    if (!r.rel_identity) q = transform_point(r.rel, q);
    const auto [it, fresh] = r.index.emplace(q, static_cast<uint32_t>(mesh.vertices.size()));
    if (fresh) mesh.vertices.push_back(q);
    return it->second;
  };
  const uint32_t a = vertex(v1), b = vertex(v2), c = vertex(v3);
  mesh.triangles.push_back(r.flip ? std::array<uint32_t, 3>{a, c, b}
                                  : std::array<uint32_t, 3>{a, b, c});
}

SceneNode build(const std::vector<TmpNode>& nodes, int i) {
  SceneNode out;
  out.name = nodes[i].name;
  out.to_parent = nodes[i].to_parent;
  out.meshes = nodes[i].meshes;
  for (int c : nodes[i].children) out.children.push_back(build(nodes, c));
  return out;
}

// Coin reports through handlers: keep the messages.
void collect(const SoError* e, void* data) {
  std::string s = e->getDebugString().getString();
  // One line: runs of white space (Coin uses newlines and tabs) become one space.
  std::string line;
  for (char c : s) {
    const bool space = c == ' ' || c == '\n' || c == '\t' || c == '\r';
    if (!space)
      line += c;
    else if (!line.empty() && line.back() != ' ')
      line += ' ';
  }
  while (!line.empty() && line.back() == ' ') line.pop_back();
  static_cast<std::vector<std::string>*>(data)->push_back(line);
}

}  // namespace

ImportedModel read_with_coin(const std::string& path) {
  const std::lock_guard<std::mutex> lock(coin_mutex);
  static std::once_flag init;
  std::call_once(init, [] { SoDB::init(); });

  std::vector<std::string> messages;
  SoErrorCB* old_read = SoReadError::getHandlerCallback();
  SoErrorCB* old_debug = SoDebugError::getHandlerCallback();
  SoReadError::setHandlerCallback(collect, &messages);
  SoDebugError::setHandlerCallback(collect, &messages);
  struct Restore {
    SoErrorCB *read, *debug;
    ~Restore() {
      SoReadError::setHandlerCallback(read, nullptr);
      SoDebugError::setHandlerCallback(debug, nullptr);
    }
  } restore{old_read, old_debug};

  const auto fail = [&](const std::string& what) {
    std::string s = "cannot parse model: " + what;
    if (!messages.empty()) s += ": " + messages.front();
    throw SpecError(SourceLoc{path}, s);
  };
  SoInput in;
  if (!in.openFile(path.c_str(), TRUE)) fail("Coin3D cannot open it");
  if (!in.isValidFile()) fail("not a VRML or Open Inventor file (bad header)");
  SoSeparator* root = SoDB::readAll(&in);
  in.closeFile();
  if (!root) fail("Coin3D could not read the scene");
  root->ref();

  Reader r;
  r.nodes.push_back(TmpNode{std::filesystem::path(path).filename().string(), identity(), {}, {}});
  r.stack.push_back({0, 0, identity(), true});
  r.model.file = path;
  SoCallbackAction action;
  action.addPreCallback(SoNode::getClassTypeId(), pre_node, &r);
  action.addTriangleCallback(SoShape::getClassTypeId(), triangle, &r);
  action.apply(root);
  root->unref();
  if (!r.error.empty()) throw SpecError(SourceLoc{path}, r.error);
  r.model.root = build(r.nodes, 0);
  return r.model;
}

}  // namespace tactus::models::detail
