#include "components/grasp/coupling.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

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
  g.k_T_N_m = cfg.number("k_T_N_m", 1000.0, "N/m", "translational stiffness");
  g.c_T_N_s_m = cfg.number("c_T_N_s_m", 25.0, "N s/m", "translational damping");
  g.k_R_N_m_rad = cfg.number("k_R_N_m_rad", 0.6, "N m/rad", "rotational stiffness");
  g.c_R_N_m_s_rad = cfg.number("c_R_N_m_s_rad", 0.015, "N m s/rad", "rotational damping");
  return g;
}

void check_gains(Config& cfg, const Gains& g) {
  const std::pair<const char*, double> gains[] = {{"k_T_N_m", g.k_T_N_m},
                                                  {"c_T_N_s_m", g.c_T_N_s_m},
                                                  {"k_R_N_m_rad", g.k_R_N_m_rad},
                                                  {"c_R_N_m_s_rad", g.c_R_N_m_s_rad}};
  for (const auto& [name, v] : gains)
    if (!(v >= 0)) cfg.fail(name, "must not be negative, got " + format_number(v));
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
  step_ = cfg.duration("step", Duration::millis(5), "physics.ode's step; the instance's period");
  const std::string integration = cfg.text(
      "integration", "explicit", "explicit (equation 7) or implicit (backward Euler, any gains)");
  gains_ = gains_of(cfg);
  if (file.empty()) cfg.fail("scene", "required: the scene file physics.ode reads");
  if (object.empty()) cfg.fail("object", "required: the name of the body this instance holds");
  if (step_.ns <= 0) cfg.fail("step", "must be positive");
  if (integration != "explicit" && integration != "implicit")
    cfg.fail("integration", "expected explicit or implicit, got '" + integration + "'");
  implicit_ = integration == "implicit";
  check_gains(cfg, gains_);
  const physics::Scene scene = physics::load_scene(file, loaders);
  const physics::Body& body = find_object(cfg, scene, object);
  const physics::MassInertia mi = physics::mass_inertia(body);
  mass_kg_ = mi.mass_kg;
  I_kg_m2_ = mi.I_kg_m2;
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
  set_default_rate(Rate(1'000'000'000, step_.ns));
}

void Coupling::evaluate(Context&) {
  const bool held = grasp_.get().held != 0;
  const physics::BodyState& O = object_.get();
  const devices::Pose& X_WP = palm_.get();
  const Vec3& p_wrist = wrist_.get().p_m;
  const Vec3& v_wrist = v_m_s_.get();
  const Vec3& w = w_rad_s_.get();
  held_next_ = held;
  X_PO_next_ = held && !held_ ? relative_pose(X_WP, {O.p_m, O.q}) : X_PO_;
  const double h = step_.to_seconds();
  physics::Wrench F;
  physics::BodyState T = O;
  std::array<double, 2> error{0, 0};
  if (held) {
    const devices::Pose X_WT = compose(X_WP, X_PO_next_);
    T.p_m = X_WT.p_m;
    T.q = X_WT.q;
    T.v_m_s = point_velocity(v_wrist, w, p_wrist, T.p_m);
    T.w_rad_s = w;
    const Deviation e = deviation(T, O);
    F = implicit_
            ? implicit_wrench(gains_, e, mass_kg_, world_inertia(I_kg_m2_, O.q), gravity_m_s2_, h)
            : explicit_wrench(gains_, e);
    error = {norm(e.d_m), norm(e.theta_rad)};
  } else if (held_) {
    T.v_m_s = point_velocity(v_wrist, w, p_wrist, O.p_m);
    T.w_rad_s = w;
    F = release_wrench(O, T.v_m_s, T.w_rad_s, mass_kg_, world_inertia(I_kg_m2_, O.q), gravity_m_s2_,
                       h);
  }
  wrench_.set(F);
  target_.set(T);
  error_.set(error);
}

void Coupling::update(Context& ctx) {
  if (stepped_ && ctx.now() - last_ != step_)
    throw RunError("grasp.coupling '" + name() + "': activations are " +
                   format_duration(ctx.now() - last_) + " apart but the step is " +
                   format_duration(step_) + "; leave `rate:` out (it follows `step`, which " +
                   "must be physics.ode's)");
  if (held_ && !held_next_) releases_.push_back({ctx.now(), norm(target_.value().v_m_s)});
  held_ = held_next_;
  X_PO_ = X_PO_next_;
  stepped_ = true;
  last_ = ctx.now();
}

void Coupling::save(ByteWriter& w) const {
  w.u8(held_);
  encode(w, X_PO_);
  w.u8(stepped_);
  w.i64(last_.ns);
  w.u64(releases_.size());
  for (const Release& r : releases_) {
    w.i64(r.t.ns);
    w.f64(r.speed_m_s);
  }
}

void Coupling::load(ByteReader& r) {
  held_ = r.u8();
  decode(r, X_PO_);
  stepped_ = r.u8();
  last_ = Time{r.i64()};
  releases_.resize(r.u64());
  for (Release& x : releases_) {
    x.t = Time{r.i64()};
    x.speed_m_s = r.f64();
  }
}

std::vector<std::string> Coupling::report() const {
  std::vector<std::string> lines;
  for (const Release& x : releases_) {
    char text[120];
    std::snprintf(text, sizeof text, "released %s at %s, leaving at %.3f m/s", object_name_.c_str(),
                  format_time(x.t).c_str(), x.speed_m_s);
    lines.push_back(text);
  }
  return lines;
}

}  // namespace tactus::grasp
