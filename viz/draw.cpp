#include "viz/draw.h"

#include <algorithm>
#include <cmath>

namespace tactus::viz {

namespace {

constexpr int kSegments = 32;  // around the axis of spheres, capsules and cylinders
constexpr int kRings = 8;      // per quarter circle of spheres and capsule caps
const double kPi = std::acos(-1.0);

void add_vertex(DrawMesh& m, const Vec3& p, const Vec3& n) {
  for (int k = 0; k < 3; ++k) {
    m.xyz_m.push_back(static_cast<float>(p[k]));
    m.normals.push_back(static_cast<float>(n[k]));
  }
}

Vec3 face_normal(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  Vec3 n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (len > 0)
    for (double& x : n) x /= len;
  return n;
}

// Counter-clockwise seen from the side `n` points to.
void add_quad(DrawMesh& m, const std::array<Vec3, 4>& p, const Vec3& n) {
  for (int i : {0, 1, 2, 0, 2, 3}) add_vertex(m, p[static_cast<size_t>(i)], n);
}

void add_box(DrawMesh& m, const Vec3& size_m) {
  const Vec3 h{size_m[0] / 2, size_m[1] / 2, size_m[2] / 2};
  for (int a = 0; a < 3; ++a)
    for (double s : {1.0, -1.0}) {
      // u × v = +axis a; mirroring u on the negative face keeps the corners counter-clockwise
      // around the outward normal.
      const int ui = (a + 1) % 3, vi = (a + 2) % 3;
      std::array<Vec3, 4> p{};
      const double cu[4] = {-1, 1, 1, -1}, cv[4] = {-1, -1, 1, 1};
      for (int c = 0; c < 4; ++c) {
        p[static_cast<size_t>(c)][static_cast<size_t>(a)] = s * h[static_cast<size_t>(a)];
        p[static_cast<size_t>(c)][static_cast<size_t>(ui)] = s * cu[c] * h[static_cast<size_t>(ui)];
        p[static_cast<size_t>(c)][static_cast<size_t>(vi)] = cv[c] * h[static_cast<size_t>(vi)];
      }
      Vec3 n{0, 0, 0};
      n[static_cast<size_t>(a)] = s;
      add_quad(m, p, n);
    }
}

// A profile point of a surface of revolution about z: radius, height and the normal's radial
// and axial parts.
struct ProfilePoint {
  double r, z, nr, nz;
};

void add_lathe(DrawMesh& m, const std::vector<ProfilePoint>& profile) {
  for (int j = 0; j < kSegments; ++j) {
    const double f0 = 2 * kPi * j / kSegments, f1 = 2 * kPi * (j + 1) / kSegments;
    auto at = [](const ProfilePoint& p, double f) {
      return std::array<Vec3, 2>{Vec3{p.r * std::cos(f), p.r * std::sin(f), p.z},
                                 Vec3{p.nr * std::cos(f), p.nr * std::sin(f), p.nz}};
    };
    for (size_t i = 0; i + 1 < profile.size(); ++i) {
      const auto a = at(profile[i], f0), b = at(profile[i], f1);
      const auto c = at(profile[i + 1], f1), d = at(profile[i + 1], f0);
      for (const auto* v : {&a, &b, &c, &a, &c, &d}) add_vertex(m, (*v)[0], (*v)[1]);
    }
  }
}

// Quarter circles of radius r from angle th0 to th1 (from the equator, up positive), at z0.
void add_arc(std::vector<ProfilePoint>& p, double r, double z0, double th0, double th1) {
  for (int i = 0; i <= kRings; ++i) {
    const double th = th0 + (th1 - th0) * i / kRings;
    p.push_back({r * std::cos(th), z0 + r * std::sin(th), std::cos(th), std::sin(th)});
  }
}

std::array<double, 9> rotation(const std::array<double, 4>& q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return {1 - 2 * (y * y + z * z), 2 * (x * y - w * z),     2 * (x * z + w * y),
          2 * (x * y + w * z),     1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
          2 * (x * z - w * y),     2 * (y * z + w * x),     1 - 2 * (x * x + y * y)};
}

// The body-to-world matrix of a state, column-major.
Mat4 frame_matrix(const physics::BodyState& s) {
  const auto r = rotation(s.q);
  return {r[0], r[3], r[6], 0, r[1],     r[4],     r[7],     0,
          r[2], r[5], r[8], 0, s.p_m[0], s.p_m[1], s.p_m[2], 1};
}

}  // namespace

Colour colour_from_name(std::string_view name) {
  uint32_t h = 2166136261u;
  for (char c : name) h = (h ^ static_cast<uint8_t>(c)) * 16777619u;
  // Hue from the hash; saturation 0.6 and value 0.85 in HSV.
  const double hue = (h % 360u) / 60.0, v = 0.85, s = 0.6;
  const double c = v * s, x = c * (1 - std::abs(std::fmod(hue, 2.0) - 1)), m = v - c;
  double rgb[3];
  switch (static_cast<int>(hue)) {
    case 0:
      rgb[0] = c, rgb[1] = x, rgb[2] = 0;
      break;
    case 1:
      rgb[0] = x, rgb[1] = c, rgb[2] = 0;
      break;
    case 2:
      rgb[0] = 0, rgb[1] = c, rgb[2] = x;
      break;
    case 3:
      rgb[0] = 0, rgb[1] = x, rgb[2] = c;
      break;
    case 4:
      rgb[0] = x, rgb[1] = 0, rgb[2] = c;
      break;
    default:
      rgb[0] = c, rgb[1] = 0, rgb[2] = x;
      break;
  }
  auto byte = [m](double u) { return static_cast<uint8_t>(std::lround((u + m) * 255)); };
  return {byte(rgb[0]), byte(rgb[1]), byte(rgb[2])};
}

std::vector<bool> hand_bodies(const physics::Scene& scene) {
  std::vector<bool> in_hand(scene.bodies.size(), false);
  for (const auto& h : scene.hands)
    for (int i = h.first_body; i < h.first_body + h.body_count; ++i)
      in_hand[static_cast<size_t>(i)] = true;
  return in_hand;
}

DrawMesh tessellate(const physics::Shape& shape, const Vec3& shift_m) {
  using physics::Shape;
  DrawMesh m;
  const double r = shape.radius_m, half = shape.length_m / 2;
  std::vector<ProfilePoint> profile;
  switch (shape.kind) {
    case Shape::kBox:
      add_box(m, shape.size_m);
      break;
    case Shape::kSphere:
      add_arc(profile, r, 0, -kPi / 2, 0);
      add_arc(profile, r, 0, 0, kPi / 2);
      add_lathe(m, profile);
      break;
    case Shape::kCapsule:
      add_arc(profile, r, -half, -kPi / 2, 0);
      add_arc(profile, r, half, 0, kPi / 2);
      add_lathe(m, profile);
      break;
    case Shape::kCylinder:
      profile = {{0, -half, 0, -1}, {r, -half, 0, -1}, {r, -half, 1, 0},
                 {r, half, 1, 0},   {r, half, 0, 1},   {0, half, 0, 1}};
      add_lathe(m, profile);
      break;
    case Shape::kMesh: {
      const auto& rgb = shape.mesh.triangle_rgb;
      const bool coloured = rgb.size() == shape.mesh.triangles.size();
      for (size_t ti = 0; ti < shape.mesh.triangles.size(); ++ti) {
        const auto& t = shape.mesh.triangles[ti];
        std::array<Vec3, 3> p;
        for (int k = 0; k < 3; ++k)
          for (int a = 0; a < 3; ++a)
            p[static_cast<size_t>(k)][static_cast<size_t>(a)] =
                shape.mesh.vertices[t[static_cast<size_t>(k)]][static_cast<size_t>(a)] +
                shift_m[static_cast<size_t>(a)];
        const Vec3 n = face_normal(p[0], p[1], p[2]);
        for (const auto& v : p) add_vertex(m, v, n);
        if (coloured)
          for (int k = 0; k < 3; ++k) m.rgb.insert(m.rgb.end(), rgb[ti].begin(), rgb[ti].end());
      }
      break;
    }
    case Shape::kPlane:
      break;
  }
  return m;
}

SceneDrawer::SceneDrawer(const physics::Scene& scene, SceneStyle style)
    : style_(std::move(style)), hands_(scene.hands) {
  const std::vector<bool> in_hand = hand_bodies(scene);
  for (size_t i = 0; i < scene.bodies.size(); ++i) {
    const physics::Body& b = scene.bodies[i];
    Item item;
    physics::BodyState s;
    s.p_m = b.pose.p_m;
    s.q = b.pose.q;
    Vec3 shift_m{0, 0, 0};
    if (b.shape.kind == physics::Shape::kMesh && !b.is_static) {
      // A moving mesh's frame is at its centre of mass (as in physics/ode_world.cpp).
      const auto com = geometry::mass_properties(b.shape.mesh, 1.0, b.name).com_m;
      const auto rot = rotation(b.pose.q);
      for (int r = 0; r < 3; ++r) {
        shift_m[static_cast<size_t>(r)] = -com[static_cast<size_t>(r)];
        for (int c = 0; c < 3; ++c)
          s.p_m[static_cast<size_t>(r)] +=
              rot[static_cast<size_t>(3 * r + c)] * com[static_cast<size_t>(c)];
      }
    }
    item.mesh = tessellate(b.shape, shift_m);
    item.plane = b.shape.kind == physics::Shape::kPlane;
    item.normal = b.shape.normal;
    item.offset_m = b.shape.offset_m;
    const auto given = style_.colours.find(b.name);
    if (given != style_.colours.end()) item.mesh.rgb.clear();  // the schedule's colour wins
    item.colour = given != style_.colours.end() ? given->second
                  : item.plane                  ? style_.ground
                  : in_hand[i]                  ? style_.hand
                                                : colour_from_name(b.name);
    items_.push_back(std::move(item));
    initial_.push_back(s);
  }
}

void draw_mesh(const GlApi& gl, const DrawMesh& mesh, bool flat) {
  if (mesh.vertices() == 0) return;
  const bool coloured = !flat && !mesh.rgb.empty();
  gl.VertexPointer(3, GL_FLOAT, 0, mesh.xyz_m.data());
  gl.NormalPointer(GL_FLOAT, 0, mesh.normals.data());
  if (coloured) {
    gl.EnableClientState(GL_COLOR_ARRAY);
    gl.ColorPointer(3, GL_FLOAT, 0, mesh.rgb.data());
  }
  gl.DrawArrays(GL_TRIANGLES, 0, mesh.vertices());
  if (coloured) gl.DisableClientState(GL_COLOR_ARRAY);
}

void SceneDrawer::draw_plane(const GlApi& gl, const Item& item, const Camera& camera) const {
  const Vec3& n = item.normal;
  const Vec3& t = camera.target_m;
  const double d = n[0] * t[0] + n[1] * t[1] + n[2] * t[2] - item.offset_m;
  const Vec3 c{t[0] - d * n[0], t[1] - d * n[1], t[2] - d * n[2]};
  // e1 ⟂ n, e2 = n × e1: (e1, e2, n) is right-handed.
  Vec3 e1 = std::abs(n[2]) < 0.9 ? Vec3{-n[1], n[0], 0} : Vec3{0, -n[2], n[1]};
  const double len = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
  for (double& x : e1) x /= len;
  const Vec3 e2{n[1] * e1[2] - n[2] * e1[1], n[2] * e1[0] - n[0] * e1[2],
                n[0] * e1[1] - n[1] * e1[0]};
  const double h = 40 * camera.distance_m();
  std::array<Vec3, 4> p{};
  const double s1[4] = {-1, 1, 1, -1}, s2[4] = {-1, -1, 1, 1};
  for (size_t k = 0; k < 4; ++k)
    for (size_t a = 0; a < 3; ++a) p[k][a] = c[a] + h * (s1[k] * e1[a] + s2[k] * e2[a]);
  DrawMesh quad;
  add_quad(quad, p, n);
  draw_mesh(gl, quad);
}

Colour highlight(const Colour& c) {
  const auto mix = [](uint8_t a, uint8_t b) { return static_cast<uint8_t>((a + b + 1) / 2); };
  return {mix(c.r, 255), mix(c.g, 225), mix(c.b, 70)};
}

void SceneDrawer::draw(const GlApi& gl, const Camera& camera, int width_px, int height_px,
                       const std::vector<physics::BodyState>& states,
                       const std::vector<char>& marks) const {
  gl.Viewport(0, 0, width_px, height_px);
  const Colour& bg = style_.background;
  gl.ClearColor(bg.r / 255.0f, bg.g / 255.0f, bg.b / 255.0f, 1.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LEQUAL);
  gl.ShadeModel(GL_SMOOTH);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadMatrixd(projection_matrix(camera, double(width_px) / height_px).data());
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  if (style_.lighting) {
    const float ambient[4] = {0.35f, 0.35f, 0.35f, 1}, diffuse[4] = {0.7f, 0.7f, 0.7f, 1};
    const float black[4] = {0, 0, 0, 1}, from_viewer[4] = {-0.4f, 0.5f, 1.0f, 0};
    const float two_sided[1] = {1};
    gl.LightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    gl.LightModelfv(GL_LIGHT_MODEL_TWO_SIDE, two_sided);
    gl.Lightfv(GL_LIGHT0, GL_POSITION, from_viewer);  // in eye coordinates
    gl.Lightfv(GL_LIGHT0, GL_AMBIENT, black);
    gl.Lightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    gl.Lightfv(GL_LIGHT0, GL_SPECULAR, black);
    gl.Materialfv(GL_FRONT_AND_BACK, GL_SPECULAR, black);
    gl.ColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    gl.Enable(GL_COLOR_MATERIAL);
    gl.Enable(GL_LIGHTING);
    gl.Enable(GL_LIGHT0);
  } else {
    gl.Disable(GL_LIGHTING);
  }
  gl.LoadMatrixd(view_matrix(camera).data());
  gl.EnableClientState(GL_VERTEX_ARRAY);
  gl.EnableClientState(GL_NORMAL_ARRAY);
  for (size_t i = 0; i < items_.size(); ++i) {
    const Item& item = items_[i];
    const char mark = i < marks.size() ? marks[i] : char{kPlain};
    if (mark == kHidden) continue;
    const Colour c = mark == kHighlighted ? highlight(item.colour) : item.colour;
    gl.Color3ub(c.r, c.g, c.b);
    if (item.plane) {
      draw_plane(gl, item, camera);
      continue;
    }
    gl.PushMatrix();
    gl.MultMatrixd(frame_matrix(states[i]).data());
    draw_mesh(gl, item.mesh, mark == kHighlighted);  // a held body in its tint
    gl.PopMatrix();
  }
  gl.DisableClientState(GL_NORMAL_ARRAY);
  gl.Disable(GL_LIGHTING);
}

void SceneDrawer::draw_ghost(const GlApi& gl, size_t hand,
                             const std::vector<physics::BodyState>& states, const DrawMesh* skin,
                             double alpha) const {
  if (!(alpha > 0)) return;
  const auto first = static_cast<size_t>(hands_[hand].first_body);
  const auto geometry = [&] {
    if (skin != nullptr) return draw_mesh(gl, *skin, true);
    for (size_t j = 0; j < states.size(); ++j) {
      gl.PushMatrix();
      gl.MultMatrixd(frame_matrix(states[j]).data());
      draw_mesh(gl, items_[first + j].mesh, true);
      gl.PopMatrix();
    }
  };
  if (style_.lighting) gl.Enable(GL_LIGHTING);
  gl.EnableClientState(GL_VERTEX_ARRAY);
  gl.EnableClientState(GL_NORMAL_ARRAY);
  gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  geometry();  // depth only: the ghost's nearest surface
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.DepthMask(GL_FALSE);
  gl.Enable(GL_BLEND);
  gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  const Colour& c = style_.hand;
  gl.Color4ub(c.r, c.g, c.b, static_cast<uint8_t>(std::lround(std::min(alpha, 1.0) * 255)));
  geometry();  // colour where the depth is the nearest surface's
  gl.Disable(GL_BLEND);
  gl.DepthMask(GL_TRUE);
  gl.DisableClientState(GL_NORMAL_ARRAY);
  gl.Disable(GL_LIGHTING);
}

}  // namespace tactus::viz
