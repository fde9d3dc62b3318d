#include "components/grasp/classifier.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "components/grasp/contact_patch.h"
#include "components/kernel/suggest.h"

namespace tactus::grasp {
namespace {

double distance2(const Vec3& a, const std::array<double, 3>& b) {
  const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return dx * dx + dy * dy + dz * dz;
}

}  // namespace

double max_radius_m(const physics::Body& b) {
  const physics::Shape& s = b.shape;
  switch (s.kind) {
    case physics::Shape::kSphere:
      return s.radius_m;
    case physics::Shape::kBox:
      return 0.5 * std::sqrt(s.size_m[0] * s.size_m[0] + s.size_m[1] * s.size_m[1] +
                             s.size_m[2] * s.size_m[2]);
    case physics::Shape::kCapsule:
      return s.radius_m + 0.5 * s.length_m;
    case physics::Shape::kCylinder:
      return std::sqrt(s.radius_m * s.radius_m + 0.25 * s.length_m * s.length_m);
    case physics::Shape::kMesh:
      return object_from_mesh(s.mesh).max_radius_m;
    case physics::Shape::kPlane:
      break;
  }
  return 0;
}

std::vector<GraspContact> hand_contacts(const physics::ContactList& list, int object,
                                        const physics::Scene& scene,
                                        const std::vector<char>& hand_body, double merge_distance_m,
                                        int32_t* regions, double torsion_m) {
  struct Group {
    int region;
    std::array<double, 3> first;
    Vec3 p_sum{}, n_sum{};
    int count = 0;
    double mu = 0;
  };
  std::vector<Group> groups;
  *regions = 0;
  const double merge2 = merge_distance_m * merge_distance_m;
  for (const physics::Contact& c : list.contacts) {
    int hand = -1;
    double sign = 1;  // the normal points from body2 into body1
    if (c.body1 == object && c.body2 >= 0 && hand_body[static_cast<size_t>(c.body2)]) {
      hand = c.body2;
    } else if (c.body2 == object && c.body1 >= 0 && hand_body[static_cast<size_t>(c.body1)]) {
      hand = c.body1;
      sign = -1;
    }
    if (hand < 0 || c.region < 0) continue;
    *regions |= 1 << c.region;
    Group* g = nullptr;
    for (Group& e : groups)
      if (e.region == c.region && distance2(c.p_m, e.first) <= merge2) g = &e;
    if (!g) {
      const auto& bodies = scene.bodies;
      const double mu = scene
                            .combine(bodies[static_cast<size_t>(object)].material,
                                     bodies[static_cast<size_t>(hand)].material)
                            .mu;
      groups.push_back({c.region, c.p_m, {}, {}, 0, mu});
      g = &groups.back();
    }
    for (int k = 0; k < 3; ++k) g->p_sum[k] += c.p_m[k], g->n_sum[k] += sign * c.n[k];
    ++g->count;
  }
  std::vector<GraspContact> out;
  for (const Group& g : groups) {
    const double len =
        std::sqrt(g.n_sum[0] * g.n_sum[0] + g.n_sum[1] * g.n_sum[1] + g.n_sum[2] * g.n_sum[2]);
    if (!(len > 1e-9)) continue;  // opposite normals cancel: no usable direction
    GraspContact gc;
    for (int k = 0; k < 3; ++k) gc.p_m[k] = g.p_sum[k] / g.count, gc.n[k] = g.n_sum[k] / len;
    gc.mu = std::min(g.mu, kMaxMu);  // a scene may give more; the pyramid is then about a plane
    gc.torsion_m = torsion_m;
    out.push_back(gc);
  }
  return out;
}

Classifier::Classifier(Config& cfg, const physics::SceneLoaders& loaders)
    : Component(cfg),
      edges_(static_cast<int>(cfg.integer("friction_edges", 8, "",
                                          "edges of each linearised friction cone",
                                          between(kMinEdges, kMaxEdges)))),
      merge_m_(cfg.number("merge_distance_m", 0.01, "m",
                          "contacts of one region closer than this count as one", at_least(0))),
      torsion_m_(cfg.number("torsional_friction_m", 0, "m",
                            "soft fingers: the torque about a contact's normal it resists per "
                            "newton of normal force (0: hard fingers, the paper's)",
                            at_least(0))),
      patch_m_(cfg.number("patch_radius_m", 0, "m",
                          "soft fingers: a fingertip on a box's edge or corner pushes on every "
                          "face within this radius (0: the contact's own normal only)",
                          at_least(0))),
      min_regions_(static_cast<int>(
          cfg.integer("min_regions", 1, "",
                      "hand regions that must touch an object for its grasp to be force closed",
                      between(1, static_cast<double>(physics::kRegions.size()))))),
      contacts_(this, {"contacts", "", "W", "the contact solver's contacts"}),
      joints_(this, {"joints_rad", "rad", "", "the hand's joint angles (for the open rule)"}),
      palm_(this,
            {"palm", "", "W", "the palm frame (release_rule contact with hold_distance_m > 0)"},
            devices::Pose{}),
      collisions_off_(this, {"collisions_off", "", "", "(held object, hand body) pairs"}) {
  rule_.grasp_steps =
      static_cast<int>(cfg.integer("grasp_steps", rule_.grasp_steps, "",
                                   "consecutive force-closed activations that grasp", at_least(1)));
  rule_.release_steps = static_cast<int>(
      cfg.integer("release_steps", rule_.release_steps, "",
                  "consecutive activations without closure that release", at_least(1)));
  rule_.open_release_rad = cfg.number("open_release_rad", rule_.open_release_rad, "rad",
                                      "release when the mean finger flexion falls this far "
                                      "below the flexion at the grasp",
                                      above(0));
  rule_.open_release_fraction =
      cfg.number("open_release_fraction", rule_.open_release_fraction, "",
                 "release when the mean finger flexion falls below this fraction of the flexion "
                 "at the grasp",
                 between(0, 1));
  contact_rule_ = cfg.choice("release_rule", {"closure", "contact"}, "closure",
                             "what keeps a held object held: force closure, or any hand contact "
                             "(or the palm's nearness), which noise does not break") == "contact";
  hold_distance_m_ = cfg.number("hold_distance_m", 0.0, "m",
                                "release_rule contact: an object whose centre of mass is this "
                                "close to the palm input's origin is kept (0: unused)",
                                at_least(0));
  friction_ = cfg.choice("hold", {"coupling", "friction"}, "coupling",
                         "coupling: held objects' hand pairs go on collisions_off for "
                         "grasp.coupling (the paper); friction: report only, the simulated "
                         "hand holds by friction") == "friction";
  const std::string file = cfg.path("scene", "", "the physics.ode instance's scene file");
  const std::string names =
      cfg.text("objects", "", "space-separated body names (default: every dynamic body)");
  if (file.empty()) cfg.fail("scene", "required: the scene file the physics.ode instance reads");
  scene_ = physics::load_scene(file, loaders);
  hand_body_.assign(scene_.bodies.size(), 0);
  for (const physics::HandSpec& h : scene_.hands)
    for (int k = 0; k < h.body_count; ++k) hand_body_[static_cast<size_t>(h.first_body + k)] = 1;
  std::vector<std::string> dynamic;
  for (size_t i = 0; i < scene_.bodies.size(); ++i)
    if (!scene_.bodies[i].is_static && !scene_.bodies[i].kinematic)
      dynamic.push_back(scene_.bodies[i].name);
  std::vector<std::string> chosen;
  std::istringstream in(names);
  for (std::string n; in >> n;) chosen.push_back(n);
  if (chosen.empty()) chosen = dynamic;
  for (const std::string& n : chosen) {
    const int body = scene_.find_body(n);
    if (body < 0 || scene_.bodies[static_cast<size_t>(body)].is_static ||
        scene_.bodies[static_cast<size_t>(body)].kinematic) {
      std::vector<std::string_view> views(dynamic.begin(), dynamic.end());
      const std::string close = closest_name(n, views);
      std::string known;
      for (const auto& d : dynamic) known += (known.empty() ? "" : ", ") + d;
      cfg.fail("objects", "'" + n + "' is not a dynamic body of " + file +
                              (close.empty() ? "" : "; did you mean '" + close + "'?") +
                              " (dynamic bodies: " + (known.empty() ? "none" : known) + ")");
    }
    Object o;
    o.body = body;
    o.radius_m = max_radius_m(scene_.bodies[static_cast<size_t>(body)]);
    o.state = std::make_unique<Input<physics::BodyState>>(
        this, PortSpec{n + "_state", "", "W", "the pose and velocity of " + n + "'s COM"});
    o.out = std::make_unique<Output<ObjectGrasp>>(
        this, PortSpec{n, "", "", "held, force closure, epsilon, regions of " + n});
    objects_.push_back(std::move(o));
  }
  memory_.reset(std::vector<ObjectMemory>(objects_.size()));
  transitions_.resize(objects_.size());
}

void Classifier::evaluate(Context&) {
  const physics::ContactList& list = contacts_.get();
  const double flexion = mean_finger_flexion_rad(joints_.get());
  physics::BodyPairs& off = collisions_off_.value();
  off.pairs.clear();
  const std::vector<ObjectMemory>& was = memory_.get();
  std::vector<ObjectMemory>& next = memory_.next();
  for (size_t i = 0; i < objects_.size(); ++i) {
    const Object& o = objects_[i];
    ObjectGrasp g;
    std::vector<GraspContact> contacts;
    for (const GraspContact& c :
         hand_contacts(list, o.body, scene_, hand_body_, merge_m_, &g.regions, torsion_m_)) {
      ++g.contacts;
      patch_contacts(c, scene_.bodies[static_cast<size_t>(o.body)], o.state->get(), patch_m_,
                     contacts);
    }
    const bool enough = std::popcount(static_cast<uint32_t>(g.regions)) >= min_regions_;
    if (!contacts.empty() && enough) {
      const GraspObject object{o.state->get().p_m, o.radius_m};
      const std::vector<Wrench> w = edge_wrenches(contacts, object, edges_);
      g.force_closure = force_closure(w);
      if (g.force_closure) g.epsilon = closed_epsilon(w);
    }
    bool kept = g.force_closure;
    if (contact_rule_ && !kept) {
      kept = g.regions != 0;
      if (!kept && hold_distance_m_ > 0) {
        const Vec3& p = palm_.get().p_m;
        kept = distance2(p, o.state->get().p_m) <= hold_distance_m_ * hold_distance_m_;
      }
    }
    transitions_[i] = next[i].machine.step(g.force_closure, kept, g.epsilon, flexion, rule_);
    g.held = next[i].machine.held();
    o.out->set(g);
    if (friction_) continue;  // report only: the hand holds by friction
    // After a release the pairs stay off until the hand has let go of the object entirely:
    // fingers still inside it must not kick it away from the velocity it was released with.
    next[i].separating = !g.held && (was[i].machine.held() || was[i].separating) && g.contacts > 0;
    if (g.held || next[i].separating)
      for (size_t b = 0; b < hand_body_.size(); ++b)
        if (hand_body_[b]) off.pairs.push_back({o.body, static_cast<int32_t>(b)});
  }
}

void Classifier::update(Context& ctx) {
  for (size_t i = 0; i < objects_.size(); ++i) {
    ObjectMemory& m = memory_.next()[i];
    const GraspStateMachine& n = m.machine;
    const double object = objects_[i].body;
    if (transitions_[i] == GraspStateMachine::kGrasp) {
      ctx.event("grasp", {{"object", object}, {"epsilon", n.epsilon()}});
      ++m.grasps;
      m.best_epsilon = std::max(m.best_epsilon, n.epsilon());
    }
    if (transitions_[i] == GraspStateMachine::kRelease) {
      ctx.event("release",
                {{"object", object}, {"epsilon", n.epsilon()}, {"opened", n.opened() ? 1.0 : 0.0}});
      ++m.releases;
    }
  }
}

std::vector<std::string> Classifier::report() const {
  std::vector<std::string> lines;
  for (size_t i = 0; i < objects_.size(); ++i) {
    const ObjectMemory& t = memory_.get()[i];
    if (t.grasps == 0) continue;
    char text[160];
    std::snprintf(text, sizeof text, "%s grasped %lld time%s (best epsilon %.4f), released %lld",
                  scene_.bodies[static_cast<size_t>(objects_[i].body)].name.c_str(),
                  static_cast<long long>(t.grasps), t.grasps == 1 ? "" : "s", t.best_epsilon,
                  static_cast<long long>(t.releases));
    lines.push_back(text);
  }
  if (lines.empty()) lines.push_back("no grasp");
  return lines;
}

}  // namespace tactus::grasp
