#include "components/grasp/coupling.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "components/grasp/compound.h"
#include "components/grasp/hand_velocity.h"
#include "components/kernel/suggest.h"
#include "components/kernel/value.h"
#include "components/physics/ode_world.h"

namespace tactus::grasp {
namespace {

// The scene's dynamic bodies (those with a `<name>_wrench` input on physics.ode).
std::vector<std::string_view> dynamic_bodies(const physics::Scene& s) {
  std::vector<std::string_view> names;
  for (const physics::Body& b : s.bodies)
    if (!b.kinematic && !b.is_static) names.push_back(b.name);
  return names;
}

std::string joined(const std::vector<std::string_view>& names) {
  std::string out;
  for (std::string_view n : names) out += (out.empty() ? "" : ", ") + std::string(n);
  return out.empty() ? "none" : out;
}

const physics::Body& find_object(Config& cfg, const physics::Scene& s, const std::string& name) {
  const std::vector<std::string_view> dynamic = dynamic_bodies(s);
  const int i = s.find_body(name);
  if (i >= 0 && !s.bodies[i].kinematic && !s.bodies[i].is_static) return s.bodies[i];
  std::string what = "'" + name + "' ";
  if (i < 0) {
    what += "is not a body of " + s.file;
    const std::string best = closest_name(name, dynamic);
    if (!best.empty()) what += "; did you mean '" + best + "'?";
  } else {
    what += std::string("is ") + (s.bodies[i].is_static ? "static geometry" : "a kinematic body") +
            " in " + s.file + ", which no wrench moves";
  }
  cfg.fail("object", what + " (dynamic bodies: " + joined(dynamic) + ")");
}

Gains gains_of(Config& cfg) {
  Gains g;
  g.k_T_N_m = cfg.number("k_T_N_m", 1000.0, "N/m", "translational stiffness", at_least(0));
  g.c_T_N_s_m = cfg.number("c_T_N_s_m", 25.0, "N s/m", "translational damping", at_least(0));
  g.k_R_N_m_rad = cfg.number("k_R_N_m_rad", 0.6, "N m/rad", "rotational stiffness", at_least(0));
  g.c_R_N_m_s_rad =
      cfg.number("c_R_N_m_s_rad", 0.015, "N m s/rad", "rotational damping", at_least(0));
  return g;
}

// Four significant digits, for messages; `down` rounds toward zero so that a bound printed
// this way is itself inside the bound.
std::string brief(double v, bool down = false) {
  if (down && v > 0) {
    const double unit = std::pow(10.0, std::floor(std::log10(v)) - 3);
    v = std::floor(v / unit) * unit;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return format_number(std::strtod(buf, nullptr));
}

// The explicit form's stability rule for one of the two springs.
struct Axis {
  const char *k_name, *c_name;  // the parameters
  double k, c;                  // their values
  const char *k_unit, *c_unit;
  double m;            // the mass, or the smallest principal moment
  std::string m_text;  // what m is, for the message: "m = 0.2 kg"
  const char* m_symbol;
};

void check_stable(Config& cfg, const std::string& object, const Axis& a, Duration step) {
  const double h = step.to_seconds();
  const double n = stability_number(a.k, a.c, a.m, h);
  if (n < 4) return;
  const std::string m = a.m_symbol;
  const std::string why = "explicit integration is unstable for '" + object + "' (" + a.m_text +
                          ") at step " + format_duration(step) + ": h²k/" + m + " + 2hc/" + m +
                          " = " + brief(n) + " must be below 4";
  const std::string fix = "; or use `integration: implicit`, stable for any gains";
  const double k_max = largest_stable_stiffness(a.c, a.m, h);
  if (k_max > 0)
    cfg.fail(a.k_name, why + "; with " + a.c_name + " " + format_number(a.c) + ", " + a.k_name +
                           " must be below " + brief(k_max, true) + " " + a.k_unit + fix);
  cfg.fail(a.c_name, why + "; " + a.c_name + " alone must be below 2" + m +
                         "/h = " + brief(2 * a.m / h, true) + " " + a.c_unit + fix);
}

}  // namespace

Coupling::Coupling(Config& cfg, const physics::SceneLoaders& loaders)
    : Component(cfg),
      grasp_(this, {"grasp", "", "", "the classifier's grasp of the object (held)"}),
      object_(this, {"object", "", "W", "the object's COM pose and velocity (physics.ode)"}),
      palm_(this, {"palm", "", "W", "the palm frame (hand.kinematics' palm_frame)"}),
      wrist_(this, {"wrist", "", "W", "the wrist frame (hand.kinematics' wrist)"}),
      v_m_s_(this, {"v_m_s", "m/s", "W", "the wrist frame's linear velocity"}),
      w_rad_s_(this, {"w_rad_s", "rad/s", "W", "the hand's angular velocity"}),
      wrench_(this, {"wrench", "", "W", "force at the object's COM and torque"}),
      target_(this, {"target", "", "W", "the held pose and velocity the spring pulls toward"}),
      error_(this, {"error", "m, rad", "", "[|d| m, |theta| rad] from the target while held"}) {
  const std::string file =
      cfg.path("scene", "", "the physics scene file, the one physics.ode reads");
  const std::string object =
      cfg.text("object", "", "the held body: a dynamic body of the scene (required)");
  object_name_ = object;
  step_ = cfg.duration("step", Duration::millis(5), "physics.ode's step; the instance's period",
                       above(0));
  implicit_ =
      cfg.choice("integration", {"explicit", "implicit"}, "explicit",
                 "explicit (equation 7) or implicit (backward Euler, any gains)") == "implicit";
  gains_ = gains_of(cfg);
  gravity_compensation_ =
      cfg.flag("gravity_compensation", false,
               "while held, add the weight's feed-forward -M g (no sag of M g/k_T)");
  const bool compound =
      cfg.flag("compound", false,
               "count the dynamic bodies jointed to the held one in its mass and inertia");
  const Duration window = cfg.duration(
      "velocity_window", Duration::millis(0),
      "0: the v_m_s, w_rad_s inputs; else least-squares slopes of the wrist pose over this window",
      at_least(0));
  if (file.empty()) cfg.fail("scene", "required: the scene file physics.ode reads");
  if (object.empty()) cfg.fail("object", "required: the name of the body this instance holds");
  const physics::Scene scene = physics::load_scene(file, loaders);
  const physics::Body& body = find_object(cfg, scene, object);
  const int index = static_cast<int>(&body - scene.bodies.data());
  const CompoundInertia mi = compound_inertia(scene, index, compound);
  mass_kg_ = mi.mass_kg;
  I_kg_m2_ = mi.I_kg_m2;
  parts_ = mi.parts;
  for (size_t i = 1; i < parts_.size(); ++i) {
    const std::string& name = scene.bodies[static_cast<size_t>(parts_[i].body)].name;
    part_wrenches_.push_back(std::make_unique<Output<physics::Wrench>>(
        this, PortSpec{name + "_wrench", "", "W",
                       "compound: " + name + "'s own weight and release wrench (to physics.ode's " +
                           name + "_wrench)"}));
  }
  gravity_m_s2_ = scene.gravity_m_s2;
  if (!implicit_) {
    const Gains& g = gains_;
    check_stable(cfg, object,
                 {"k_T_N_m", "c_T_N_s_m", g.k_T_N_m, g.c_T_N_s_m, "N/m", "N s/m", mass_kg_,
                  "m = " + brief(mass_kg_) + " kg", "m"},
                 step_);
    const double I_min = smallest_eigenvalue(I_kg_m2_);
    check_stable(
        cfg, object,
        {"k_R_N_m_rad", "c_R_N_m_s_rad", g.k_R_N_m_rad, g.c_R_N_m_s_rad, "N m/rad", "N m s/rad",
         I_min, "smallest principal moment I = " + brief(I_min) + " kg m^2", "I"},
        step_);
  }
  set_fixed_step(step_, "step");
  if (window.ns > 0) {
    window_ = std::max<size_t>(2, static_cast<size_t>(window.ns / step_.ns) + 1);
    wrist_poses_ = std::make_unique<State<WristPoses>>(
        this, "wrist_poses", "the wrist poses of the velocity window, oldest first");
  }
}

void Coupling::evaluate(Context&) {
  const bool held = grasp_.get().held != 0;
  const physics::BodyState& O = object_.get();
  const devices::Pose& X_WP = palm_.get();
  const Vec3& p_wrist = wrist_.get().p_m;
  HandVelocity hand{v_m_s_.get(), w_rad_s_.get()};
  if (wrist_poses_) {
    std::vector<devices::Pose>& poses = wrist_poses_->next().poses;
    poses = wrist_poses_->get().poses;
    if (poses.size() == window_) poses.erase(poses.begin());
    poses.push_back(wrist_.get());
    if (poses.size() >= 2) hand = least_squares_velocity(poses, step_.to_seconds());
  }
  const Vec3& v_wrist = hand.v_m_s;
  const Vec3& w = hand.w_rad_s;
  const Memory& was = memory_.get();
  Memory& next = memory_.next();
  next.held = held;
  if (held && !was.held) next.X_PO = relative(X_WP, {O.p_m, O.q});
  const double h = step_.to_seconds();
  std::vector<physics::Wrench> F(parts_.size());  // per part, the held body's first
  physics::BodyState T = O;
  std::array<double, 2> error{0, 0};
  if (held) {
    const devices::Pose X_WT = compose(X_WP, next.X_PO);
    T.p_m = X_WT.p_m;
    T.q = X_WT.q;
    T.v_m_s = point_velocity(v_wrist, w, p_wrist, T.p_m);
    T.w_rad_s = w;
    const Deviation e = deviation(T, O);
    // With the weights carried by the feed-forward, the implicit step sees no gravity.
    const Vec3 g = gravity_compensation_ ? Vec3{0, 0, 0} : gravity_m_s2_;
    F[0] = implicit_ ? implicit_wrench(gains_, e, mass_kg_, world_inertia(I_kg_m2_, O.q), g, h)
                     : explicit_wrench(gains_, e);
    if (gravity_compensation_)  // each part's weight at its own centre of mass
      for (size_t i = 0; i < parts_.size(); ++i)
        for (int k = 0; k < 3; ++k) F[i].f_N[k] -= parts_[i].mass_kg * gravity_m_s2_[k];
    error = {norm(e.d_m), norm(e.theta_rad)};
  } else if (was.held) {
    T.v_m_s = point_velocity(v_wrist, w, p_wrist, O.p_m);
    T.w_rad_s = w;
    // Each part lands on the hand's rigid motion at its own centre of mass: no joint has to
    // pass an impulse on (ODE's QuickStep would only approximately).
    const Eigen::Quaterniond q = to_eigen(O.q).normalized();
    for (size_t i = 0; i < parts_.size(); ++i) {
      const Eigen::Vector3d r = q * to_eigen(parts_[i].d_m);
      physics::BodyState P = O;
      P.p_m = to_vec3(Eigen::Vector3d(to_eigen(O.p_m) + r));
      P.v_m_s = to_vec3(Eigen::Vector3d(to_eigen(O.v_m_s) + to_eigen(O.w_rad_s).cross(r)));
      F[i] = release_wrench(P, point_velocity(v_wrist, w, p_wrist, P.p_m), w, parts_[i].mass_kg,
                            world_inertia(parts_[i].I_kg_m2, O.q), gravity_m_s2_, h);
    }
  }
  wrench_.set(F[0]);
  for (size_t i = 1; i < parts_.size(); ++i) part_wrenches_[i - 1]->set(F[i]);
  target_.set(T);
  error_.set(error);
}

void Coupling::update(Context& ctx) {
  const Memory& was = memory_.get();
  Memory& next = memory_.next();
  if (was.held && !next.held) next.releases.push_back({ctx.now().ns, norm(target_.value().v_m_s)});
}

std::vector<std::string> Coupling::report() const {
  std::vector<std::string> lines;
  for (const Release& x : memory_.get().releases) {
    char text[120];
    std::snprintf(text, sizeof text, "released %s at %s, leaving at %.3f m/s", object_name_.c_str(),
                  format_time(Time{x.t_ns}).c_str(), x.speed_m_s);
    lines.push_back(text);
  }
  return lines;
}

}  // namespace tactus::grasp
