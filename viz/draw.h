// Drawing a scene's bodies with fixed-function OpenGL: shared by every back-end (the headless
// frames today, the window later).
//
// Each body's shape is turned once into triangles with normals in its body frame: boxes
// exactly, spheres, capsules and cylinders with 32 segments around, meshes with one normal
// per face. A static plane is drawn as a square of 80 × the camera distance around the point
// below the camera's target. Lighting is one directional light from the viewer's upper left
// (70 % diffuse) over a 35 % ambient, both sides lit; without lighting each body has exactly
// its colour.
//
// Colours: a body's colour is given by name (SceneStyle::colours), else the hand colour for a
// hand's bodies, the ground colour for planes, or a colour derived from the body's name alone
// (colour_from_name): the same name always gets the same colour.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "components/physics/scene.h"
#include "components/physics/types.h"
#include "viz/camera.h"
#include "viz/gl_api.h"

namespace tactus::viz {

struct Colour {
  uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Colour&, const Colour&) = default;
};

// A saturated, mid-bright colour whose hue is a hash (FNV-1a) of the name.
Colour colour_from_name(std::string_view name);
// The tint of a highlighted (held) body: halfway from `c` to (255, 225, 70), rounded.
Colour highlight(const Colour& c);

// Per scene body: true if it is one of a hand's proxies.
std::vector<bool> hand_bodies(const physics::Scene& scene);

// Triangles: three vertices each, positions and unit normals (x, y, z per vertex), and
// optionally a colour per vertex (r, g, b in 0..1; empty: the body's colour).
struct DrawMesh {
  std::vector<float> xyz_m, normals, rgb;
  int vertices() const { return static_cast<int>(xyz_m.size() / 3); }
};

// The triangles of a shape in its body frame; a mesh's vertices are moved by shift_m (minus
// its centre of mass for a moving body, whose frame is there), and carry its file's material
// colours if it has them. A plane gives no triangles.
DrawMesh tessellate(const physics::Shape& shape, const Vec3& shift_m = {0, 0, 0});

struct SceneStyle {
  std::map<std::string, Colour> colours;  // by body name
  Colour background{41, 44, 52};
  Colour ground{150, 150, 145};
  Colour hand{222, 178, 146};
  bool lighting = true;
};

class SceneDrawer {
 public:
  SceneDrawer(const physics::Scene& scene, SceneStyle style);
  // Every body's frame as physics.ode reports it at the start (the centre of mass of a moving
  // mesh; the geometry's pose for static bodies), in scene order.
  const std::vector<physics::BodyState>& initial_states() const { return initial_; }
  Colour colour(size_t body) const { return items_[body].colour; }
  // How draw() shows a body.
  enum Mark : char { kPlain = 0, kHighlighted = 1, kHidden = 2 };
  // Sets viewport and matrices for `camera`, clears, and draws each scene body at its state
  // (one per body, in scene order): as marked in `marks` (by body; missing = plain), in its
  // colour, its highlight() tint, or not at all. Leaves the camera's view matrix loaded.
  void draw(const GlApi& gl, const Camera& camera, int width_px, int height_px,
            const std::vector<physics::BodyState>& states,
            const std::vector<char>& marks = {}) const;
  // After draw(): a ghost of hand `hand` in the hand colour at opacity `alpha` (0..1) over what
  // is drawn: its proxies at `states` (one per proxy, in scene order), or `skin` (triangles in
  // W) if given. Each pixel gets the ghost's nearest surface once (a depth-only pass first);
  // what is drawn in front of the ghost hides it. alpha 0 draws nothing.
  void draw_ghost(const GlApi& gl, size_t hand, const std::vector<physics::BodyState>& states,
                  const DrawMesh* skin, double alpha) const;
  const SceneStyle& style() const { return style_; }
  // The scene's hands (which bodies are each hand's proxies).
  const std::vector<physics::HandSpec>& hands() const { return hands_; }

 private:
  struct Item {
    DrawMesh mesh;
    Colour colour;
    bool plane = false;
    Vec3 normal{0, 0, 1};
    double offset_m = 0;
  };
  void draw_plane(const GlApi& gl, const Item& item, const Camera& camera) const;
  SceneStyle style_;
  std::vector<physics::HandSpec> hands_;
  std::vector<Item> items_;
  std::vector<physics::BodyState> initial_;
};

// Draws triangles from `mesh` (vertex and normal arrays, and its colours unless `flat`, which
// keeps the current colour).
void draw_mesh(const GlApi& gl, const DrawMesh& mesh, bool flat = false);

}  // namespace tactus::viz
