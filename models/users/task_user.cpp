#include "models/users/task_user.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdio>
#include <limits>

#include "components/grasp/state_machine.h"
#include "models/devices/postures.h"
#include "models/devices/virtual_user.h"
#include "models/users/pinch.h"
#include "models/users/throw.h"

namespace tactus::users {
namespace {

constexpr double kPi = 3.14159265358979323846;

int64_t ns_of(double s) {
  return static_cast<int64_t>(std::llround(s * 1e9));
}

Eigen::Vector3d eig(const Vec3& v) {
  return to_eigen(v);
}

Population population_of(Config& cfg) {
  const std::string name =
      cfg.text("population", "default", "the population the user is drawn from");
  const std::vector<std::string> names = Population::names();
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    cfg.fail("population", "unknown population '" + name + "'; known: " + list);
  }
  Population pop = Population::named(name);
  if (const YAML::Node* n =
          cfg.tree("population_params", "map", "{field: number} overrides of the population"))
    pop.apply(*n, cfg.file());
  return pop;
}

physics::HandSpec hand_of_scene(Config& cfg, const physics::Scene& scene) {
  const std::string name = cfg.text("hand", "", "the scene's hand (\"\": its only one)");
  for (const physics::HandSpec& h : scene.hands)
    if (h.name == name || (name.empty() && scene.hands.size() == 1)) return h;
  std::string list;
  for (const physics::HandSpec& h : scene.hands) list += (list.empty() ? "" : ", ") + h.name;
  cfg.fail("hand", (name.empty() ? std::string("the scene has ") +
                                       std::to_string(scene.hands.size()) + " hands; name one"
                                 : "no hand '" + name + "' in the scene") +
                       " (hands: " + (list.empty() ? "none" : list) + ")");
}

// A move with a load resting on the held object keeps the load's acceleration within
// kLoadShare of what its friction holds (μ g); a minimum-jerk move's peak acceleration is
// kMinJerkPeak · D / T² (at τ = (3 − √3)/6).
constexpr double kLoadShare = 0.5;
constexpr double kMinJerkPeak = 5.7735;

// A thrown object has landed once it has fallen this far below where it left the hand and no
// longer falls; one that has not landed this long after the release timed out.
constexpr double kFallBeforeLanding_m = 0.05;
constexpr double kFlightLimit_s = 3;
// Before a regrasp the user waits for the object to come to rest (slower than kStill_m_s), but
// no longer than kSettleLimit_s after the failed try: a rolling ball is caught where it stops.
constexpr double kStill_m_s = 0.01;
constexpr double kSettleLimit_s = 2;
// A reach's correction for a moved object starts this long after the user could see the move
// (correct_reach): the hand's path follows a displaced target after about 110 ms (Brenner &
// Smeets 1997); 145-174 ms, 40 ms less at the effective onset, in Prablanc & Martin 1992.
constexpr double kCorrectionDelay_s = 0.1;
// A placed object is let go with its lowest point at most this far above the surface, and must
// come to rest on it (as close) within kSettleLimit_s; else it was dropped.
constexpr double kPlaceGap_m = 0.01;
// A roll is planned for this many times the angle asked and stopped where the object has turned
// by it (the tips slip and the simulated fingers lag the tracked ones: the 90° planned from
// θ·d turned a lying cylinder by about 60°, docs/experiments.md "Dextrous roll").
constexpr double kRollOn = 2;
// user.task runs a roll's plan over this many times its duration (roll.h), a third of the
// closing speed per joint: set with the spool's first runs (issue 18's sixth session), its
// effect alone not measured.
constexpr double kRollSlowdown = 3;
// The hold after a roll squeezes by this many times the pinch's squeeze at the roll's start (its
// joints' offset from the drawn digits'): 1 and 2 chosen between on development users
// 10001-10200 (188 and 190 of 200), docs/experiments.md "The roll's hold"; an assumption, as a
// grip raised after a manipulation.
constexpr double kHoldSqueeze = 2;

// Whether p is over `body`'s top: within its support along the body's own x and y axes.
bool over_body(const physics::Body& body, const Eigen::Vector3d& p) {
  const ObjectShape shape(body);
  const Eigen::Quaterniond R = to_eigen(body.pose.q);
  const Eigen::Vector3d d = p - to_eigen(body.pose.p_m);
  for (const Eigen::Vector3d axis : {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()}) {
    const Eigen::Vector3d u = R * axis;
    if (d.dot(u) > shape.support_m(body.pose.q, u) || -d.dot(u) > shape.support_m(body.pose.q, -u))
      return false;
  }
  return true;
}

// The radius of the widest thumb or index link of the scene's hand (grip_site.h).
double digit_radius_m(const physics::HandSpec& h) {
  const hand::HandModel model(
      {h.length_m, h.breadth_m, h.left ? devices::Hand::kLeft : devices::Hand::kRight});
  double r = 0;
  for (const hand::HandModel::Proxy& p : model.proxies())
    if (p.shape == hand::HandModel::Proxy::kCapsule && p.region <= 1) r = std::max(r, p.size[0]);
  return r;
}

}  // namespace

const char* outcome_name(int32_t outcome) {
  static constexpr const char* kNames[] = {"success",   "no_contact",   "pushed_away",
                                           "slipped",   "dropped",      "released_early",
                                           "timed_out", "out_of_reach", "missed"};
  return outcome >= 0 && outcome <= kMissed ? kNames[outcome] : "not_reached";
}

TaskUser::TaskUser(Config& cfg, const physics::SceneLoaders& loaders)
    : Component(cfg),
      wrist_(this, {"wrist", "", "T", "the wrist in the transmitter frame"}),
      hand_rad_(this, {"hand_rad", "rad", "", "the 22 joint angles (kGloveJointNames order)"}),
      amplitude_(this, {"amplitude", "1", "", "the actuator amplitudes (kActuatorNames order)"}),
      seen_hand_(this,
                 {"hand_seen", "", "W",
                  "the drawn (simulated) hand's proxies, for the hold after a roll (roll.h)"},
                 physics::HandProxies{}),
      memory_(this, "memory", "the task, its phase and plan, the digits, the outcomes") {
  const std::string file = cfg.path("scene", "", "the physics.ode instance's scene file");
  if (file.empty()) cfg.fail("scene", "required: the scene file the physics.ode instance reads");
  scene_ = physics::load_scene(file, loaders);
  hand_ = hand_of_scene(cfg, scene_);
  const YAML::Node* list = cfg.tree("tasks", "list", "the task lines (models/users/tasks.h)");
  if (!list) cfg.fail("tasks", "required: a list of task lines such as 'grasp cube power above'");
  tasks_ = parse_tasks(*list, cfg.file(), scene_);
  population_ = population_of(cfg);
  seed_ = cfg.seed();
  traits_ = draw_user(population_, seed_, name());
  auto length = [&](const char* key, double def, const char* help, Range r) {
    return cfg.number(key, def, "m", help, r);
  };
  reach_m_ = length("reach_m", 0.6, "the farthest the wrist goes from its start", above(0));
  approach_m_ =
      length("approach_m", 0.05, "the last part of a reach, along the approach axis", at_least(0));
  margin_m_ = length("preshape_margin_m", 0.01,
                     "the aperture at the end of the reach beyond the object's width", at_least(0));
  correct_m_ = length("correct_m", 0.005,
                      "a reach corrects for an object whose grip site moved this far", above(0));
  pushed_m_ =
      length("pushed_m", 0.02, "an object the reach moved this far was pushed away", above(0));
  carry_tol_m_ = length("carry_tolerance_m", 0.03,
                        "a carried object this close to its goal arrived", above(0));
  stroke_m_ = length("stroke_m", 0.3, "the throwing stroke", above(0));
  palm_power_ = cfg.choice("palm_contact", {"never", "power"}, "never",
                           "power: a power grasp puts the palm's face on the object; never: the "
                           "palm only backs off an object it would be inside") == "power";
  regrasps_ = static_cast<int32_t>(cfg.integer(
      "regrasps", 1, "", "how many times a grasp is tried again after the closed hand held nothing",
      between(0, 10)));
  hold_timeout_ = cfg.duration("hold_timeout", Duration::millis(500),
                               "how long a closed hand waits for the classifier to hold", above(0));
  open_time_ = cfg.duration("open_time", Duration::millis(300),
                            "opening the hand (times the user's time scale)", above(0));
  mount_ = hand::tracker_mounting(cfg);
  const hand::HandDimensions dims{hand_.length_m, hand_.breadth_m,
                                  hand_.left ? devices::Hand::kLeft : devices::Hand::kRight};
  for (const Task& t : tasks_) {
    grips_.emplace_back();
    if (t.kind != Task::kGrasp) continue;
    grips_.back().emplace(dims, t.grasp);
    const bool seen = std::any_of(objects_.begin(), objects_.end(),
                                  [&](const Object& o) { return o.body == t.object; });
    if (seen) continue;
    const std::string& n = scene_.bodies[static_cast<size_t>(t.object)].name;
    objects_.push_back(
        {t.object, ObjectShape(scene_.bodies[static_cast<size_t>(t.object)]),
         std::make_unique<Input<physics::BodyState>>(
             this, PortSpec{n + "_state", "", "W", "the state of " + n}),
         std::make_unique<Input<grasp::ObjectGrasp>>(
             this, PortSpec{n + "_grasp", "", "", "whether the classifier holds " + n})});
  }
  // The bodies grips keep clear of (grip_site.h): a dynamic one's state as an input, a static
  // one where the scene puts it.
  for (const Task& t : tasks_)
    for (const int b : t.clear_of) {
      if (std::any_of(objects_.begin(), objects_.end(),
                      [&](const Object& o) { return o.body == b; }))
        continue;
      const physics::Body& body = scene_.bodies[static_cast<size_t>(b)];
      objects_.push_back({b, ObjectShape(body),
                          body.is_static ? nullptr
                                         : std::make_unique<Input<physics::BodyState>>(
                                               this, PortSpec{body.name + "_state", "", "W",
                                                              "the state of " + body.name}),
                          nullptr});
    }
  if (std::any_of(tasks_.begin(), tasks_.end(),
                  [](const Task& t) { return t.kind == Task::kRoll; }))
    model_ = std::make_unique<hand::HandModel>(dims);
  rest_ = *find_grasp_type("relaxed");
  set_no_feedthrough();
  Memory m;
  m.wrist = {hand_.wrist, hand_.wrist, 0, 0};
  m.q_from = devices::find_posture("relaxed")->rad;
  m.q_from[20] = m.q_from[21] = 0;
  m.blend_t0_ns = INT64_MAX;
  m.outcomes.assign(tasks_.size(), -1);
  m.roll_q0 = {1, 0, 0, 0};
  memory_.reset(m);
  wrist_.value() = compose(compose(inverse(mount_.X_TW), hand_.wrist), mount_.X_HR);
  hand_rad_.value() = m.q_from;
}

const TaskUser::Object& TaskUser::object_of(int body) const {
  for (const Object& o : objects_)
    if (o.body == body) return o;
  return objects_.front();  // parse_tasks gives every line that moves an object a grasped one
}

Pose TaskUser::wrist_W(const Memory& m, int64_t t) const {
  if (m.stroke_t0_ns >= 0 && t >= m.stroke_t0_ns) {
    const ThrowStroke stroke{m.stroke_accel_m, m.stroke_speed_m_s, m.stroke_cruise_s};
    Pose p = m.stroke_from;
    const double d = stroke.distance_m(1e-9 * static_cast<double>(t - m.stroke_t0_ns));
    p.p_m = to_vec3(eig(p.p_m) + d * eig(m.stroke_u));
    return p;
  }
  const bool next = m.wrist_next.duration_ns > 0 && t >= m.wrist_next.t0_ns;
  Pose p = next ? m.wrist_next.at(t) : m.wrist.at(t);
  p.p_m = to_vec3(eig(p.p_m) + eig(m.correction.at(t).p_m));
  return p;
}

devices::JointAngles TaskUser::hand_of(const Memory& m, int64_t t) const {
  const GraspType& type = m.grip_task >= 0 ? tasks_[static_cast<size_t>(m.grip_task)].grasp : rest_;
  devices::JointAngles target = path_posture(type, m.s);
  if (!m.roll_path.empty()) {
    const devices::JointAngles roll = roll_offset(m, t);
    for (int j = 0; j < devices::kHandJoints; ++j) {
      const double r = roll[j] + m.roll_open_m * m.roll_open_per_m[j];
      if (r != 0) target[j] += r;
    }
  }
  double b = t >= m.blend_t0_ns ? 1 : 0;
  if (m.blend_ns > 0 && t >= m.blend_t0_ns)
    b = devices::min_jerk(static_cast<double>(t - m.blend_t0_ns) / static_cast<double>(m.blend_ns));
  devices::JointAngles q{};
  for (int j = 0; j < devices::kHandJoints; ++j) q[j] = m.q_from[j] + b * (target[j] - m.q_from[j]);
  return q;
}

void TaskUser::evaluate(Context& ctx) {
  const Memory& m = memory_.get();
  const int64_t t = ctx.now().ns;
  Pose X_WH = wrist_W(m, t);
  const double phase = 2 * kPi * traits_.tremor_freq_Hz * ctx.now().to_seconds();
  for (int i = 0; i < 3; ++i)
    X_WH.p_m[i] += traits_.tremor_amp_m * std::sin(phase + traits_.tremor_phase_rad[i]);
  wrist_.set(compose(compose(inverse(mount_.X_TW), X_WH), mount_.X_HR));
  hand_rad_.set(hand_of(m, t));
}

bool TaskUser::held(const Memory& m) const {
  const Task& t = tasks_[static_cast<size_t>(m.task)];
  return t.object >= 0 && object_of(t.object).grasp->get().held != 0;
}

Vec3 TaskUser::object_p(const Memory& m) const {
  const Task& t = tasks_[static_cast<size_t>(m.task)];
  return t.object >= 0 ? object_of(t.object).state->get().p_m : Vec3{0, 0, 0};
}

void TaskUser::move(Memory& m, int64_t t, const Pose& to, double width_m, bool loaded) {
  const Pose from = wrist_W(m, t);
  const double d = (eig(to.p_m) - eig(from.p_m)).norm();
  double mt = movement_s(d, width_m);
  if (loaded) mt = std::max(mt, std::sqrt(kMinJerkPeak * d / load_acceleration_m_s2(m)));
  m.wrist = {from, to, t, ns_of(mt)};
  m.wrist_next = {};
  m.correction = {};
  m.seen_ns = -1;
}

void TaskUser::correct_reach(Memory& m, int64_t t) const {
  const physics::BodyState& s = object_of(tasks_[static_cast<size_t>(m.task)].object).state->get();
  const Eigen::Vector3d site_O = eig(m.site_O);
  const Eigen::Vector3d moved =
      eig(s.p_m) + to_eigen(s.q) * site_O - (eig(m.ref_m) + to_eigen(m.ref_q) * site_O);
  const Eigen::Vector3d aim = eig(m.correction.to.p_m);
  if ((moved - aim).norm() < correct_m_) {
    m.seen_ns = -1;
    return;
  }
  if (m.seen_ns < 0) m.seen_ns = t;
  if (t < m.seen_ns + ns_of(kCorrectionDelay_s)) return;
  // An object gone out of the arm's reach is not followed (the plan's out_of_reach rule).
  if ((eig(m.wrist_next.to.p_m) + moved - eig(hand_.wrist.p_m)).norm() > reach_m_) return;
  const Pose now = m.correction.at(t);
  Pose to;
  to.p_m = to_vec3(moved);
  m.correction = {now, to, t, ns_of(movement_s((moved - eig(now.p_m)).norm(), m.grip_width_m))};
  m.seen_ns = -1;
}

double TaskUser::movement_s(double distance_m, double width_m) const {
  return traits_.time_scale *
         fitts_duration_s(traits_.fitts_a_s, traits_.fitts_b_s, distance_m, width_m);
}

bool TaskUser::at_rest(int body) const {
  return eig(object_of(body).state->get().v_m_s).norm() < kStill_m_s;
}

Pose TaskUser::drawn_back(const Pose& X_WH) const {
  Pose back = X_WH;
  back.p_m = to_vec3(eig(X_WH.p_m) + approach_m_ * (to_eigen(X_WH.q) * Eigen::Vector3d::UnitY()));
  return back;
}

Pose TaskUser::withdrawn(const Memory& m, const Pose& X_WH) const {
  const Task& task = tasks_[static_cast<size_t>(m.task)];
  const Object& o = object_of(task.object);
  const physics::BodyState& s = o.state->get();
  const double top = s.p_m[2] + o.shape.support_m(s.q, Eigen::Vector3d::UnitZ());
  return clear_above(drawn_back(X_WH), *grips_[static_cast<size_t>(m.task)],
                     top + digit_radius_m(hand_));
}

double TaskUser::top_m(const physics::Body& surface) {
  return surface.pose.p_m[2] +
         ObjectShape(surface).support_m(surface.pose.q, Eigen::Vector3d::UnitZ());
}

double TaskUser::gap_m(const Task& place) const {
  const Object& o = object_of(place.object);
  const physics::BodyState& s = o.state->get();
  return s.p_m[2] - o.shape.support_m(s.q, -Eigen::Vector3d::UnitZ()) -
         top_m(scene_.bodies[static_cast<size_t>(place.target)]);
}

double TaskUser::load_acceleration_m_s2(const Memory& m) const {
  double a = std::numeric_limits<double>::infinity();
  if (m.grip_task < 0) return a;
  const Task& grasp = tasks_[static_cast<size_t>(m.grip_task)];
  const double g = eig(scene_.gravity_m_s2).norm();
  for (const int b : grasp.clear_of) {
    const physics::Body& load = scene_.bodies[static_cast<size_t>(b)];
    if (load.is_static) continue;
    const double mu =
        scene_.combine(load.material, scene_.bodies[static_cast<size_t>(grasp.object)].material).mu;
    a = std::min(a, kLoadShare * mu * g);
  }
  return a;
}

void TaskUser::open_hand(Memory& m, int64_t t) {
  m.q_from = hand_of(m, t);
  m.roll_base = {};
  m.roll_path.clear();
  m.s = {};
  m.mode = {};
  m.blend_t0_ns = t;
  m.blend_ns = ns_of(traits_.time_scale * open_time_.to_seconds());
}

void TaskUser::finish_task(Context& ctx, Memory& m, const char* event, int32_t outcome,
                           std::vector<Field> extra) {
  const double number = m.task + 1;
  extra.insert(extra.begin(), {{"task", number}, {"outcome", static_cast<double>(outcome)}});
  ctx.event(event, std::move(extra));
  m.outcomes[static_cast<size_t>(m.task)] = outcome;
  m.t0_ns = ctx.now().ns;
  m.attempt = 0;
  if (outcome != kSuccess) {
    ctx.event(outcome_name(outcome), {{"task", number}});
    open_hand(m, ctx.now().ns);
    m.phase = kFailed;
    return;
  }
  if (++m.task == static_cast<int32_t>(tasks_.size())) {
    ctx.event("done", {{"tasks", static_cast<double>(tasks_.size())}});
    m.phase = kDone;
    return;
  }
  m.phase = kReact;
}

void TaskUser::begin(Context& ctx, Memory& m) {
  const Task& task = tasks_[static_cast<size_t>(m.task)];
  const int64_t t = ctx.now().ns;
  const Pose here = wrist_W(m, t);
  m.t0_ns = t;
  m.ref_m = object_p(m);
  const Eigen::Vector3d obj = eig(m.ref_m);
  auto body = [&](int b) -> const physics::Body& { return scene_.bodies[static_cast<size_t>(b)]; };
  // The held object's extent along d, the width Fitts' law sees for a move along d.
  auto width = [&](const Eigen::Vector3d& d) {
    const Object& o = object_of(task.object);
    return o.shape.extent_m(o.state->get().q,
                            d.norm() > 1e-9 ? d.normalized() : Eigen::Vector3d::UnitZ());
  };
  auto goal = [&]() -> Eigen::Vector3d {
    if (task.target < 0) return eig(task.point_m);
    const Eigen::Vector3d p = eig(body(task.target).pose.p_m);
    return task.kind == Task::kCarry ? Eigen::Vector3d(p.x(), p.y(), obj.z()) : p;
  };
  auto shifted = [&](const Eigen::Vector3d& by) {
    Pose p = here;
    p.p_m = to_vec3(eig(here.p_m) + by);
    return p;
  };
  switch (task.kind) {
    case Task::kGrasp: {
      const Object& o = object_of(task.object);
      const Pose X_WO{o.state->get().p_m, o.state->get().q};
      const Eigen::Vector3d r = obj - eig(here.p_m);
      const GripGeometry& grip = *grips_[static_cast<size_t>(m.task)];
      const ReachErrors e = m.attempt == 0
                                ? ReachErrors{traits_.reach_error_m, traits_.wrist_error_rad}
                                : draw_regrasp_errors(population_, seed_, name(), m.regrasps);
      SiteContext site{{},
                       digit_radius_m(hand_),
                       0.5 * hand_.breadth_m,
                       scene_.combine(hand_.material, body(task.object).material).mu};
      for (const int b : task.clear_of) {
        const Object& n = object_of(b);
        site.clear_of.push_back(
            {&n.shape, n.state ? Pose{n.state->get().p_m, n.state->get().q} : body(b).pose});
      }
      // A pinch of a box opposes the pads across two side faces, of a cylinder or a capsule
      // across its axis (pinch.h: the roll's grip).
      const bool pinch = task.grasp.name == "pinch" && pinch_placed(o.shape.kind());
      GraspTarget g =
          pinch
              ? pinch_target(PinchPads({hand_.length_m, hand_.breadth_m,
                                        hand_.left ? devices::Hand::kLeft : devices::Hand::kRight}),
                             grip, o.shape, X_WO, task.approach, r, hand_.left, e.wrist_error_rad,
                             margin_m_)
              : grasp_target(grip, o.shape, X_WO, task.approach, r, hand_.left,
                             palm_power_ && task.grasp.name == "power", e.wrist_error_rad,
                             margin_m_, site);
      // A pinch's endpoint error is corrected by a submovement before the digits close (pinch.h:
      // the pads must meet a small body at its middle); it takes its own Fitts time.
      const Eigen::Vector3d error =
          pinch ? corrected_error_m(eig(e.reach_error_m), approach_m_) : eig(e.reach_error_m);
      const double correct_s = pinch && error != eig(e.reach_error_m)
                                   ? movement_s((eig(e.reach_error_m) - error).norm(), g.width_m)
                                   : 0;
      m.site_O = to_vec3(to_eigen(X_WO.q).conjugate() *
                         (eig(g.X_WH.p_m) + to_eigen(g.X_WH.q) * grip.centre_H(g.s_pre) - obj));
      m.ref_q = X_WO.q;
      m.grip_width_m = g.width_m;
      g.X_WH.p_m = to_vec3(eig(g.X_WH.p_m) + error);
      if ((eig(g.X_WH.p_m) - eig(hand_.wrist.p_m)).norm() > reach_m_) {
        finish_task(ctx, m, "reach", kOutOfReach);
        return;
      }
      // The approach: along the palm normal, but a pinch comes straight down from above (its
      // hand is pitched: along the palm normal the thumb would come down onto the box's top).
      const Eigen::Vector3d n =
          pinch && task.approach == Approach::kAbove
              ? Eigen::Vector3d(0, 0, -1)
              : Eigen::Vector3d(to_eigen(g.X_WH.q) * Eigen::Vector3d(0, -1, 0));
      Pose pre = g.X_WH;
      pre.p_m = to_vec3(eig(g.X_WH.p_m) - approach_m_ * n);
      move(m, t, pre, o.shape.extent_m(X_WO.q, Eigen::Vector3d(r.x(), r.y(), 0).normalized()));
      m.wrist_next = {pre, g.X_WH, m.wrist.end_ns(),
                      ns_of(movement_s(approach_m_, g.width_m) + correct_s)};
      m.q_from = hand_of(m, t);
      m.roll_base = {};
      m.roll_path.clear();
      m.grip_task = m.task;
      m.s_mga = g.s_mga;
      m.s_pre = g.s_pre;
      m.s.fill(g.s_mga);
      m.mode = {};
      const int64_t total = m.wrist_next.end_ns() - t;
      m.blend_t0_ns = t;
      m.blend_ns = static_cast<int64_t>(kMgaFraction * static_cast<double>(total));
      m.pre_t0_ns = t + m.blend_ns;
      m.pre_t1_ns = t + total;
      m.phase = kReach;
      return;
    }
    case Task::kLift:
      m.goal_m = to_vec3(obj + Eigen::Vector3d(0, 0, task.height_m));
      move(m, t, shifted({0, 0, task.height_m}), width(Eigen::Vector3d::UnitZ()), true);
      m.phase = kMove;
      return;
    case Task::kCarry:
      m.goal_m = to_vec3(goal());
      move(m, t, shifted(goal() - obj), width(goal() - obj), true);
      m.phase = kMove;
      return;
    case Task::kPlace: {
      const Object& o = object_of(task.object);
      const double z =
          top_m(body(task.target)) + o.shape.support_m(o.state->get().q, -Eigen::Vector3d::UnitZ());
      m.goal_m = {obj.x(), obj.y(), z};
      move(m, t, shifted({0, 0, z - obj.z()}), width(Eigen::Vector3d::UnitZ()), true);
      m.phase = kLower;
      return;
    }
    case Task::kThrow: {
      // The plan (throw.h): the stroke starts level with the object, aimed so that its lowest
      // point meets the target's top (or the target point); the wrist moves with the held
      // object.
      const Object& o = object_of(task.object);
      Eigen::Vector3d aim = goal();
      if (task.target >= 0)
        aim.z() += ObjectShape(body(task.target))
                       .support_m(body(task.target).pose.q, Eigen::Vector3d::UnitZ());
      aim.z() += o.shape.support_m(o.state->get().q, -Eigen::Vector3d::UnitZ());
      const double g = std::max(1e-6, eig(scene_.gravity_m_s2).norm());
      const ThrowPlan plan = plan_throw(obj, aim, task.speed_m_s, g, 0.5 * stroke_m_);
      move(m, t, shifted(plan.start_m() - obj), width(plan.direction));
      m.stroke_t0_ns = m.wrist.end_ns();
      m.stroke_from = m.wrist.to;
      m.stroke_u = to_vec3(plan.direction);
      m.stroke_accel_m = plan.stroke.accel_m;
      m.stroke_speed_m_s = plan.stroke.speed_m_s;
      m.stroke_cruise_s = plan.stroke.cruise_s;
      // The hand opens from its posture now to its grip's open one (open_hand).
      const GraspType& type = tasks_[static_cast<size_t>(m.grip_task)].grasp;
      std::array<double, kDigits> pre{};
      pre.fill(m.s_pre);
      const ThrowOpening open = plan_opening(
          plan.release_s, kThrowSettle_s, grasp::mean_finger_flexion_rad(hand_of(m, t)),
          grasp::mean_finger_flexion_rad(path_posture(type, {})),
          grasp::mean_finger_flexion_rad(path_posture(type, pre)),
          grasp::GraspRule{}.open_release_rad);
      m.mark_ns = std::max(t, m.stroke_t0_ns + ns_of(open.start_s));
      m.open_end_ns = m.stroke_t0_ns + ns_of(open.start_s + open.duration_s);
      m.goal_m = to_vec3(aim);
      m.phase = kBack;
      return;
    }
    case Task::kRelease:
      open_hand(m, t);
      m.phase = kOpen;
      return;
    case Task::kWait:
      m.phase = kWait;
      return;
    case Task::kRoll:
      begin_roll(m, t, task);
      return;
  }
}

devices::JointAngles TaskUser::roll_offset(const Memory& m, int64_t t) const {
  double r = t >= m.roll_t0_ns ? 1 : 0;
  if (m.roll_ns > 0 && t >= m.roll_t0_ns)
    r = devices::min_jerk(static_cast<double>(t - m.roll_t0_ns) / static_cast<double>(m.roll_ns));
  const size_t samples = m.roll_path.size() / devices::kHandJoints;
  const double x = r * static_cast<double>(samples - 1);
  const size_t i = std::min(static_cast<size_t>(x), samples > 1 ? samples - 2 : 0);
  const double f = samples > 1 ? x - static_cast<double>(i) : 0;
  devices::JointAngles q = m.roll_base;
  for (int j = 0; j < devices::kHandJoints; ++j) {
    const double a = m.roll_path[i * devices::kHandJoints + j];
    const double b = samples > 1 ? m.roll_path[(i + 1) * devices::kHandJoints + j] : a;
    q[j] += a + f * (b - a);
  }
  return q;
}

void TaskUser::begin_roll(Memory& m, int64_t t, const Task& task) {
  const Object& o = object_of(task.object);
  const devices::JointAngles q = hand_of(m, t);
  if (!m.roll_path.empty()) {  // an earlier roll's offset and opening stay in the base
    m.roll_base = roll_offset(m, INT64_MAX);
    for (int j = 0; j < devices::kHandJoints; ++j)
      m.roll_base[j] += m.roll_open_m * m.roll_open_per_m[j];
  }
  const Eigen::Quaterniond R_WH = to_eigen(wrist_W(m, t).q);
  // The object's width across the pads (pinch.h): its extent along the pad axis in W; for a
  // cylinder or a capsule along the pad axis's part across its own axis c, which is then also
  // the roll's o (roll.h) and the axis its turn is measured about (signed as the roll's a).
  Eigen::Vector3d pads = R_WH * pads_H(*model_, q).axis, across = Eigen::Vector3d::Zero();
  const bool round =
      o.shape.kind() == physics::Shape::kCylinder || o.shape.kind() == physics::Shape::kCapsule;
  const Eigen::Vector3d c = to_eigen(o.state->get().q) * Eigen::Vector3d::UnitZ();
  if (round && (pads - pads.dot(c) * c).norm() > 1e-6) {
    pads = (pads - pads.dot(c) * c).normalized();
    across = R_WH.conjugate() * pads;
  }
  m.roll_pads_W = to_vec3(pads);
  m.roll_width_m = o.shape.extent_m(o.state->get().q, pads);
  const RollPlan plan = plan_roll(*model_, q, m.roll_width_m, kRollOn * task.angle_rad,
                                  traits_.close_speed_rad_s, across);
  m.roll_open_m = 0;
  m.roll_open_per_m = plan.open_per_m;
  m.roll_path.clear();
  for (const devices::JointAngles& p : plan.path)
    m.roll_path.insert(m.roll_path.end(), p.begin(), p.end());
  m.roll_t0_ns = t;
  m.roll_ns = ns_of(kRollSlowdown * plan.duration_s);
  m.roll_q0 = o.state->get().q;
  // The pinch's squeeze the hold after the roll keeps (begin_hold).
  m.roll_squeeze = {};
  if (const std::vector<Eigen::Vector3d> drawn = drawn_centres_H(m, t); !drawn.empty()) {
    const devices::JointAngles fit = fit_digits(*model_, q, drawn);
    for (int j = 0; j < devices::kHandJoints; ++j) m.roll_squeeze[j] = q[j] - fit[j];
  }
  const Eigen::Vector3d a = R_WH * plan.axis_H;
  m.roll_axis_W = to_vec3(!round ? a : c.dot(a) < 0 ? Eigen::Vector3d(-c) : c);
  m.phase = kRoll;
}

std::vector<Eigen::Vector3d> TaskUser::drawn_centres_H(const Memory& m, int64_t t) const {
  const std::vector<physics::BodyState>& drawn = seen_hand_.get().bodies;
  std::vector<Eigen::Vector3d> out;
  if (drawn.size() != model_->proxies().size()) return out;
  const Pose X_WH = wrist_W(m, t);
  const Eigen::Quaterniond R_HW = to_eigen(X_WH.q).conjugate();
  for (const physics::BodyState& b : drawn) out.push_back(R_HW * (eig(b.p_m) - eig(X_WH.p_m)));
  return out;
}

void TaskUser::begin_hold(Memory& m, int64_t t) {
  const devices::JointAngles q = hand_of(m, t);
  m.roll_base = roll_offset(m, t);
  m.roll_path.assign(devices::kHandJoints, 0.0);
  const std::vector<Eigen::Vector3d> drawn = drawn_centres_H(m, t);
  const devices::JointAngles fit = drawn.empty() ? q : fit_digits(*model_, q, drawn);
  double most = 0;
  for (int j = 0; j < devices::kHandJoints; ++j) {
    const double d = fit[j] + kHoldSqueeze * m.roll_squeeze[j] - q[j];  // 0: not a roll's joint
    m.roll_path.push_back(d);
    most = std::max(most, std::abs(d));
  }
  m.roll_t0_ns = t;
  m.roll_ns = ns_of(most / traits_.close_speed_rad_s);
}

void TaskUser::step_digits(Context& ctx, Memory& m, double dt_s) {
  if (m.phase != kReach && m.phase != kClose) return;
  const GraspType& type = tasks_[static_cast<size_t>(m.grip_task)].grasp;
  const devices::Amplitudes& a = amplitude_.get();
  const int64_t t = ctx.now().ns;
  for (int f = 0; f < kDigits; ++f) {
    const bool felt = type.active[f] && a[f] > traits_.feel_threshold;
    int32_t& mode = m.mode[f];
    double& s = m.s[f];
    const bool closing = mode == kClosing || (mode == kPlan && t >= m.pre_t0_ns);
    if (closing && felt) {
      ctx.event("contact", {{"task", m.task + 1.0}, {"outcome", 0}, {"digit", f * 1.0}, {"s", s}});
      mode = kGripping;
      m.s_goal[f] = std::min(1.0, s + path_step(type, f, traits_.grip_rad));
    }
    if (mode == kPlan && t >= m.pre_t0_ns) {
      const double tau = static_cast<double>(t - m.pre_t0_ns) /
                         static_cast<double>(std::max<int64_t>(1, m.pre_t1_ns - m.pre_t0_ns));
      s = m.s_mga + (m.s_pre - m.s_mga) * devices::min_jerk(tau);
    } else if (mode == kClosing) {
      s += path_step(type, f, traits_.close_speed_rad_s * dt_s);
      if (s >= 1) s = 1, mode = kLimit;
    } else if (mode == kGripping) {
      s = std::min(m.s_goal[f], s + path_step(type, f, traits_.close_speed_rad_s * dt_s));
      if (s >= m.s_goal[f]) mode = kHolding;
    }
  }
}

void TaskUser::update(Context& ctx) {
  Memory& m = memory_.next();
  if (m.phase == kDone || m.phase == kFailed) return;
  const int64_t t = ctx.now().ns;
  const double dt = ctx.previous() ? (ctx.now() - *ctx.previous()).to_seconds() : 0;
  step_digits(ctx, m, dt);
  const Task& task = tasks_[static_cast<size_t>(m.task)];
  const double since = static_cast<double>(t - m.t0_ns) * 1e-9;
  const Eigen::Vector3d obj = eig(object_p(m));
  switch (m.phase) {
    case kReact:
      if (since >= traits_.reaction_s) begin(ctx, m);
      return;
    case kReach:
      correct_reach(m, t);
      if (t < m.wrist_next.end_ns()) return;
      ctx.event("reach", {{"task", m.task + 1.0}, {"outcome", 0}});
      for (int32_t& mode : m.mode)
        if (mode == kPlan) mode = kClosing;
      m.phase = kClose;
      return;
    case kClose:
      if (std::all_of(m.mode.begin(), m.mode.end(),
                      [](int32_t x) { return x == kHolding || x == kLimit; })) {
        m.phase = kHold;
        m.t0_ns = t;
      }
      return;
    case kHold: {
      if (held(m)) return finish_task(ctx, m, "close", kSuccess);
      if (since < hold_timeout_.to_seconds()) return;
      const bool felt =
          std::any_of(m.mode.begin(), m.mode.end(), [](int32_t x) { return x == kHolding; });
      const bool pushed = (obj - eig(m.ref_m)).norm() > pushed_m_;
      const int32_t outcome = !felt ? kNoContact : pushed ? kPushedAway : kTimedOut;
      if (m.attempt == regrasps_) return finish_task(ctx, m, "close", outcome);
      ++m.attempt, ++m.regrasps;
      ctx.event("regrasp", {{"task", m.task + 1.0},
                            {"outcome", static_cast<double>(outcome)},
                            {"attempt", static_cast<double>(m.attempt)}});
      // Open while drawing back.
      open_hand(m, t);
      move(m, t, withdrawn(m, wrist_W(m, t)), approach_m_);
      m.phase = kRetreat;
      m.t0_ns = t;
      return;
    }
    case kRetreat: {
      if (t < std::max(m.wrist.end_ns(), m.blend_t0_ns + m.blend_ns)) return;
      if (!at_rest(task.object) && since < kSettleLimit_s) return;
      m.phase = kReact;
      m.t0_ns = t;
      return;
    }
    case kMove: {
      const char* what = task_kind_name(task.kind);
      if (!held(m)) return finish_task(ctx, m, what, kDropped);
      if (t < m.wrist.end_ns()) return;
      const bool there = task.kind == Task::kLift ? obj.z() - m.ref_m[2] >= 0.5 * task.height_m
                                                  : (obj - eig(m.goal_m)).norm() <= carry_tol_m_;
      return finish_task(ctx, m, what, there ? kSuccess : kSlipped);
    }
    case kLower: {
      if (!held(m)) return finish_task(ctx, m, "place", kReleasedEarly);
      if (t < m.wrist.end_ns()) return;
      open_hand(m, t);
      // Opened, the hand draws back off the placed object.
      const Pose here = wrist_W(m, t);
      m.wrist_next = {here, drawn_back(here), m.blend_t0_ns + m.blend_ns,
                      ns_of(movement_s(approach_m_, approach_m_))};
      m.phase = kOpen;
      m.t0_ns = t;
      return;
    }
    case kOpen: {
      // The classifier has hold_timeout from when the hand is open (and drawn back) to let go.
      const bool still = held(m);
      const int64_t open_ns = std::max(m.blend_t0_ns + m.blend_ns, m.wrist_next.end_ns());
      if (still && t < open_ns + hold_timeout_.ns) return;
      const char* what = task.kind == Task::kPlace ? "place" : "release";
      if (still) return finish_task(ctx, m, what, kTimedOut);
      if (task.kind == Task::kRelease) return finish_task(ctx, m, what, kSuccess);
      if (gap_m(task) > kPlaceGap_m) return finish_task(ctx, m, what, kDropped);
      ctx.event("release", {{"task", m.task + 1.0}, {"outcome", 0}});
      m.phase = kSettle;
      m.t0_ns = t;
      return;
    }
    case kSettle: {  // a placed object let go: it must come to rest on the surface
      const bool rest = at_rest(task.object);
      if (!rest && since < kSettleLimit_s) return;
      return finish_task(ctx, m, "place", rest && gap_m(task) <= kPlaceGap_m ? kSuccess : kDropped);
    }
    case kBack:
      if (!held(m)) return finish_task(ctx, m, "throw", kReleasedEarly);
      if (t < m.mark_ns) return;
      open_hand(m, t);
      m.blend_t0_ns = m.mark_ns;  // as planned (the user's activation may come up to a period late)
      m.blend_ns = m.open_end_ns - m.mark_ns;
      m.phase = kStroke;
      return;
    case kStroke: {
      if (held(m)) {
        if (t >= m.open_end_ns + hold_timeout_.ns) finish_task(ctx, m, "throw", kTimedOut);
        return;
      }
      ctx.event("release", {{"task", m.task + 1.0}, {"outcome", 0}});
      m.speed_m_s = -1;  // measured at the next activation, after the coupling's release wrench
      m.ref_m = object_of(task.object).state->get().p_m;  // where it left the hand
      m.t0_ns = t;
      m.phase = kFlight;
      return;
    }
    case kFlight: {
      // Landed: below the release point and no longer falling (a bounce or a stop).
      const physics::BodyState& s = object_of(task.object).state->get();
      if (m.speed_m_s < 0) m.speed_m_s = eig(s.v_m_s).norm();
      const bool landed = s.v_m_s[2] >= 0 && s.p_m[2] < m.ref_m[2] - kFallBeforeLanding_m;
      if (!landed && since < kFlightLimit_s) return;
      // The stroke is over (it ends within a fraction of a second of the release): the wrist
      // stays where it ended for the next task.
      const Pose end = wrist_W(m, t);
      m.wrist = {end, end, t, 0};
      m.wrist_next = {};
      m.stroke_t0_ns = -1;
      if (!landed) return finish_task(ctx, m, "throw", kTimedOut);
      const bool hit =
          task.target >= 0
              ? over_body(scene_.bodies[static_cast<size_t>(task.target)], eig(s.p_m))
              : std::hypot(s.p_m[0] - task.point_m[0], s.p_m[1] - task.point_m[1]) <= carry_tol_m_;
      return finish_task(ctx, m, "throw", hit ? kSuccess : kMissed,
                         {{"speed_m_s", m.speed_m_s}, {"x_m", s.p_m[0]}, {"y_m", s.p_m[1]}});
    }
    case kRoll: {
      // The object's turn about the roll axis since the roll began (its twist, in (−π, π]).
      const Eigen::Quaterniond d =
          to_eigen(object_of(task.object).state->get().q) * to_eigen(m.roll_q0).conjugate();
      double turned = 2 * std::atan2(d.vec().dot(eig(m.roll_axis_W)), d.w());
      if (turned > kPi) turned -= 2 * kPi;
      if (turned <= -kPi) turned += 2 * kPi;
      if (!held(m)) return finish_task(ctx, m, "roll", kDropped, {{"angle_rad", turned}});
      // The tips open by how much wider the object has become across the pads (roll.h) by its
      // turn about the roll axis (a tilt of the axis is not the roll's: a lying cylinder tilted
      // toward the pads is its length across them), so that they keep their squeeze as it turns.
      {
        const Eigen::Quaterniond twist(Eigen::AngleAxisd(turned, eig(m.roll_axis_W)));
        m.roll_open_m = std::max(
            0.0, object_of(task.object)
                         .shape.extent_m(to_quat(twist * to_eigen(m.roll_q0)), eig(m.roll_pads_W)) -
                     m.roll_width_m);
      }
      // The user watches the object and stops the digits where it has turned by the angle
      // asked (success; the offset so far stays); at the plan's end (kRollOn times the angle)
      // short of it, the tips slipped.
      if (turned * std::copysign(1.0, task.angle_rad) >= std::abs(task.angle_rad)) {
        begin_hold(m, t);
        return finish_task(ctx, m, "roll", kSuccess, {{"angle_rad", turned}});
      }
      if (t < m.roll_t0_ns + m.roll_ns) return;
      return finish_task(ctx, m, "roll", kSlipped, {{"angle_rad", turned}});
    }
    case kWait:
      if (task.object >= 0 && !held(m)) return finish_task(ctx, m, "wait", kDropped);
      if (since >= task.wait.to_seconds()) finish_task(ctx, m, "wait", kSuccess);
      return;
    default:
      return;
  }
}

std::vector<std::string> TaskUser::report() const {
  std::vector<std::string> lines;
  const Memory& m = memory_.get();
  char head[200];
  std::snprintf(head, sizeof head,
                "time scale %.2f, close %.2f rad/s, grip %.3f rad, feel %.3f, reaction %.2f s",
                traits_.time_scale, traits_.close_speed_rad_s, traits_.grip_rad,
                traits_.feel_threshold, traits_.reaction_s);
  lines.push_back(head);
  for (size_t i = 0; i < tasks_.size(); ++i)
    lines.push_back("task " + std::to_string(i + 1) + " '" + tasks_[i].text +
                    "': " + outcome_name(m.outcomes[i]));
  return lines;
}

}  // namespace tactus::users
