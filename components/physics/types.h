// Port value types of the contact solver, expressed in the world frame W. Ports of these record
// types have unit "" (docs/architecture.md): each field's unit is in its name and below —
// p_m, depth_m, length_m, breadth_m in m; v_m_s in m/s; w_rad_s in rad/s; f_N in N; tau_N_m in
// N m; kinetic_energy_J in J; max_speed_m_s in m/s; q a unit quaternion and n a unit vector
// (1); indices, counts and flags none.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

namespace tactus::physics {

// A rigid body's frame (at its centre of mass) and velocity.
struct BodyState {
  static constexpr std::string_view type_name = "physics.BodyState";
  std::array<double, 3> p_m{};          // position of the centre of mass in W
  std::array<double, 4> q{1, 0, 0, 0};  // orientation, unit quaternion (w, x, y, z)
  std::array<double, 3> v_m_s{};        // linear velocity of the centre of mass in W
  std::array<double, 3> w_rad_s{};      // angular velocity in W
  template <class V>
  void visit(V& v) {
    v("p_m", p_m);
    v("q", q);
    v("v_m_s", v_m_s);
    v("w_rad_s", w_rad_s);
  }
};

// The collision proxies of one hand, as the hand model places them: the kinematic targets of
// the bodies a scene's `hands:` entry creates (physics/scene.h), in the hand model's proxy
// order. The hand's side and size come along so that the contact solver can refuse proxies
// from a hand other than the one its scene was built for.
struct HandProxies {
  static constexpr std::string_view type_name = "physics.HandProxies";
  int32_t left = 0;  // 0 right hand, 1 left
  double length_m = 0, breadth_m = 0;
  std::vector<BodyState> bodies;  // empty: no targets yet (the bodies keep their pose)
  template <class V>
  void visit(V& v) {
    v("left", left);
    v("length_m", length_m);
    v("breadth_m", breadth_m);
    v("bodies", bodies);
  }
};

// A force at the centre of mass and a torque, in W.
struct Wrench {
  static constexpr std::string_view type_name = "physics.Wrench";
  std::array<double, 3> f_N{};
  std::array<double, 3> tau_N_m{};
  template <class V>
  void visit(V& v) {
    v("f_N", f_N);
    v("tau_N_m", tau_N_m);
  }
};

// One contact point between two bodies (indices in the scene's body order, static geometry
// after the bodies). The normal points from body2 into body1; depth is the penetration.
struct Contact {
  static constexpr std::string_view type_name = "physics.Contact";
  int32_t body1 = -1, body2 = -1;
  int32_t region = -1;  // hand region of either body (0 thumb .. 5 palm), -1 none
  std::array<double, 3> p_m{};
  std::array<double, 3> n{};
  double depth_m = 0;
  template <class V>
  void visit(V& v) {
    v("body1", body1);
    v("body2", body2);
    v("region", region);
    v("p_m", p_m);
    v("n", n);
    v("depth_m", depth_m);
  }
};

struct ContactList {
  static constexpr std::string_view type_name = "physics.ContactList";
  std::vector<Contact> contacts;  // canonical order: (body1, body2, position)
  template <class V>
  void visit(V& v) {
    v("contacts", contacts);
  }
};

// Pairs of bodies (scene indices) whose collisions are ignored, e.g. a held object and the
// hand that holds it.
struct BodyPairs {
  static constexpr std::string_view type_name = "physics.BodyPairs";
  std::vector<std::array<int32_t, 2>> pairs;
  template <class V>
  void visit(V& v) {
    v("pairs", pairs);
  }
};

struct Diagnostics {
  static constexpr std::string_view type_name = "physics.Diagnostics";
  int64_t contacts = 0;
  double kinetic_energy_J = 0;
  double max_speed_m_s = 0;
  int64_t sleeping = 0;  // bodies asleep (disabled until touched or pushed)
  template <class V>
  void visit(V& v) {
    v("contacts", contacts);
    v("kinetic_energy_J", kinetic_energy_J);
    v("max_speed_m_s", max_speed_m_s);
    v("sleeping", sleeping);
  }
};

// The hand regions a body may be tagged with; Contact::region is an index into this list.
inline constexpr std::array<std::string_view, 6> kRegions = {"thumb", "index",  "middle",
                                                             "ring",  "little", "palm"};

}  // namespace tactus::physics
