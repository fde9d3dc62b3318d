// user.task — a virtual user who does tasks (tasks.h) with the scene's objects: reaches with a
// Fitts'-law duration on a minimum-jerk path (reach.h), opens the hand to an aperture that
// scales with the object's width and closes each digit on feedback: it flexes at the user's
// closing speed until its haptic region's actuator amplitude (the CyberTouch's command, the
// `amplitude` input) rises above the user's feel threshold, squeezes on by the grip amount and
// holds; a digit that feels nothing stops at the end of its path (grip.h). The user is one
// draw of a population (population.h: draw_user(population, run seed, instance name)).
// docs/users.md gives every rule.
//
// Drives the glove and tracker contracts as user.scripted does: the wrist in the tracker's
// transmitter frame T (through the same transmitter_*/mount_* parameters as hand.kinematics,
// hand/kinematics.h tracker_mounting) and the 22 joint angles. It starts where the scene's
// hand is (its `hands:` entry: wrist pose, side, length and breadth) with the `relaxed`
// posture's fingers (wrist joints 0), and every reach is planned from the objects' states at
// the moment it starts, so no coordinate in a schedule is fitted. During a reach the user
// watches the object: one moved since the plan gets a corrective submovement (correct_reach).
//
// A grasp whose closed hand does not hold the object when hold_timeout runs out (outcome
// no_contact, pushed_away or timed_out) is tried again, up to `regrasps` times: the user opens
// the hand while drawing it back by approach_m against the approach (from above, on until the
// open hand is clear of the object's top: reach.h clear_above), waits for the object to
// come to rest (below 1 cm/s, at most 2 s after the try), waits the reaction time and reaches
// anew, planned from where the object is then, with the new reach's own errors
// (population.h draw_regrasp_errors); event `regrasp` (`task`, `outcome` the reason, `attempt`
// from 1). Only when the last try fails does the task fail.
//
// Tasks run in order, each after the user's reaction time. Events (fields `task`, the task's
// number from 1, and `outcome`: 0 success, 1 no_contact, 2 pushed_away, 3 slipped, 4 dropped,
// 5 released_early, 6 timed_out, 7 out_of_reach, 8 missed): reach, close, contact (one per digit
// at its first felt contact, with `digit` 0..4 and `s` its path value), lift, carry, place,
// throw (when the thrown object first lands — its downward speed stops or turns — with
// `speed_m_s`, its speed at the release (the user's first activation after it), and `x_m`,
// `y_m` where it landed; the throw is planned by throw.h: success if over the
// target body's top face (its support along the body's own x and y axes), or within
// carry_tolerance_m of a target point horizontally, else missed; timed_out if it has not
// landed within kFlightLimit of the release), release, wait, roll (with `angle_rad`,
// the object's turn about the roll axis, roll.h: success once it has turned by the angle asked,
// else slipped; dropped if the classifier lets go during it). A failure also emits
// an event named by its outcome (`no_contact`, ..., `out_of_reach`, with `task`) and ends the
// task list: the user opens the hand and stays. After the last task succeeds: event `done`
// with `tasks`. Expectations check these (docs/users.md "Events").
//
// Rate: from the schedule (typically the glove's, 100 Hz). No feedthrough: the outputs come
// from the state (the planned motion and the digits' path values), so the loop through the
// glove, hand, contact solver and haptics needs no delay. State: the task, its phase and plan,
// each digit's path value and mode, the outcome of every task (for report()).
// Ports:
//   out wrist           devices.Pose        unit ""     frame T  the wrist (the tracker receiver)
//                                                               in the transmitter frame
//   out hand_rad        f64[22]             unit "rad"  frame -  the 22 joint angles
//                                                               (kGloveJointNames order)
//   in  amplitude       f64[6]              unit "1"    frame -  the actuator amplitudes
//                                                               (haptics.penetration's output,
//                                                               kActuatorNames order)
//   in  <object>_state  physics.BodyState   unit ""     frame W  per object a grasp line names,
//                                                               and per dynamic body its `clear
//                                                               of` names: its state
//                                                               (physics.ode's output)
//   in  <object>_grasp  grasp.ObjectGrasp   unit ""     frame -  per such object: whether the
//                                                               classifier holds it
//   in  hand_seen       physics.HandProxies  unit ""    frame W  the drawn (simulated) hand's
//                                                               proxies
//                                                               (physics.ode's <hand>_proxies)
//                                                               for the hold after the roll;
//                                                               unconnected: none
// Parameters:
//   scene               default ""         unit ""   range -       the physics.ode instance's
//                                                                  scene file (required)
//   hand                default ""         unit ""   range -       the scene's hand ("": its
//                                                                  only one)
//   tasks               default none       unit ""   range -       the task lines (tasks.h)
//   population          default "default"  unit ""   range names   default, expert or novice
//   population_params   default none       unit ""   range -       {field: number} overrides
//                                                                  of the population's fields
//   reach_m             default 0.6        unit "m"  range (0,inf) the farthest the wrist goes
//                                                                  from its start (upper arm +
//                                                                  forearm, ANSUR II men)
//   approach_m          default 0.05       unit "m"  range [0,inf) the last part of a reach,
//                                                                  along the approach axis
//   preshape_margin_m   default 0.01       unit "m"  range [0,inf) the aperture at the end of
//                                                                  the reach beyond the width
//   regrasps            default 1          unit ""   range [0,10]  grasps tried again after a
//                                                                  closed hand held nothing
//   hold_timeout        default 0.5 s      unit ""  range (0,inf) how long a closed hand
//                                                                  waits for the classifier
//   open_time           default 0.3 s      unit ""  range (0,inf) opening the hand (times the
//                                                                  user's time scale)
//   palm_contact        default "never" unit ""  range {never, power}  power: a power
//                                                                  grasp's palm goes onto the
//                                                                  object's surface (reach.h);
//                                                                  never: it only backs off one
//                                                                  it would be inside
//   correct_m           default 0.005      unit "m"  range (0,inf) a reach corrects for an
//                                                                  object whose grip site moved
//                                                                  this far (correct_reach)
//   pushed_m            default 0.02       unit "m"  range (0,inf) an object moved this far
//                                                                  by the reach was pushed away
//   carry_tolerance_m   default 0.03       unit "m"  range (0,inf) a carried object this close
//                                                                  to its goal arrived
//   stroke_m            default 0.3        unit "m"  range (0,inf) the throwing stroke's
//                                                                  acceleration and deceleration
//                                                                  (throw.h: a cruise at the
//                                                                  speed lies between)
//   transmitter_p_m     default [0, 0, 0]  unit "m"  range 3 numbers  the transmitter T in W
//   transmitter_rpy_rad default [0, 0, 0]  unit "rad" range 3 numbers ... its orientation
//   mount_p_m           default [0, 0, 0]  unit "m"  range 3 numbers  the receiver in H
//   mount_rpy_rad       default [0, 0, 0]  unit "rad" range 3 numbers ... its orientation
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "components/devices/types.h"
#include "components/grasp/types.h"
#include "components/hand/kinematics.h"
#include "components/kernel/component.h"
#include "components/physics/scene.h"
#include "models/users/grip.h"
#include "models/users/population.h"
#include "models/users/reach.h"
#include "models/users/roll.h"
#include "models/users/tasks.h"

namespace tactus::users {

// The outcomes, in the order of their codes.
enum Outcome : int32_t {
  kSuccess,
  kNoContact,
  kPushedAway,
  kSlipped,
  kDropped,
  kReleasedEarly,
  kTimedOut,
  kOutOfReach,
  kMissed
};
const char* outcome_name(int32_t outcome);

class TaskUser final : public Component {
 public:
  TaskUser(Config& cfg, const physics::SceneLoaders& loaders);
  void evaluate(Context& ctx) override;
  void update(Context& ctx) override;
  std::vector<std::string> report() const override;
  const UserTraits& traits() const { return traits_; }

  enum Phase : int32_t {
    kReact,
    kReach,
    kClose,
    kHold,
    kMove,
    kLower,
    kOpen,
    kBack,
    kStroke,
    kWait,
    kDone,
    kFailed,
    kRoll,
    kFlight,
    kRetreat,
    kSettle
  };
  enum Mode : int32_t { kPlan, kClosing, kGripping, kHolding, kLimit };
  struct Memory {
    static constexpr std::string_view type_name = "tactus.users.TaskMemory";
    int32_t task = 0, phase = kReact;
    int64_t t0_ns = 0;              // when the phase began
    Transport wrist, wrist_next;    // in W; wrist_next follows wrist when it has a duration
    devices::JointAngles q_from{};  // the hand the blend starts from
    int64_t blend_t0_ns = 0, blend_ns = 0;
    int32_t grip_task = -1;  // the grasp line whose grip the digits follow
    std::array<double, kDigits> s{}, s_goal{};
    std::array<int32_t, kDigits> mode{};
    double s_mga = 0, s_pre = 0;  // the preshape: s_mga to s_pre over [pre_t0, pre_t1]
    int64_t pre_t0_ns = 0, pre_t1_ns = 0;
    int64_t mark_ns = 0;            // throw: when the hand starts to open
    Vec3 ref_m{};                   // the object's position when the task began
    Vec3 goal_m{};                  // where the object should end
    double speed_m_s = 0;           // a thrown object's speed at the release
    std::vector<int32_t> outcomes;  // per task, -1 not reached
    // Rolls (roll.h): the finished ones' joint change; the current one's path (its samples'
    // joint changes, kHandJoints each, flattened) followed on a minimum-jerk profile over
    // [roll_t0_ns, +roll_ns]; the object's orientation at its start and the axis it should turn
    // about (W). Cleared when the hand opens or grasps anew.
    devices::JointAngles roll_base{};
    std::vector<double> roll_path;
    int64_t roll_t0_ns = 0, roll_ns = 0;
    Quat roll_q0{};
    Vec3 roll_axis_W{};
    // The roll's opening (roll.h, open_per_m): the object's width across the pads at the roll's
    // start, the pad axis in W, the joint change per metre of opening and the opening now.
    double roll_width_m = 0, roll_open_m = 0;
    Vec3 roll_pads_W{};
    devices::JointAngles roll_open_per_m{};
    // The reach's online correction (docs/users.md "Reach"): the grip site in the object's frame
    // and the object's orientation when the reach was planned (its position is ref_m), the grip's
    // width; the wrist's offset (its position part) from the planned path, a minimum-jerk move
    // toward where the site has gone; seen_ns: when the site was first seen away from the
    // offset's aim (−1: it is not).
    Vec3 site_O{};
    Quat ref_q{};
    double grip_width_m = 0;
    Transport correction{};
    int64_t seen_ns = -1;
    // The pinch's squeeze at the roll's start: the tracked digits' joints less the drawn ones'
    // (fit_digits; zero when the drawn hand is not seen), kept in the hold after the roll.
    devices::JointAngles roll_squeeze{};
    int32_t attempt = 0;   // the current task's regrasps so far
    int32_t regrasps = 0;  // the run's regrasps so far (numbers their reach errors)
    // Throws (throw.h): from stroke_t0_ns on (< 0: no stroke) the wrist is stroke_from moved
    // along stroke_u by the stroke's distance; the hand opens from mark_ns to open_end_ns.
    int64_t stroke_t0_ns = -1, open_end_ns = 0;
    Pose stroke_from{};
    Vec3 stroke_u{};
    double stroke_accel_m = 0, stroke_speed_m_s = 0, stroke_cruise_s = 0;
    template <class V>
    void visit(V& v) {
      v("task", task), v("phase", phase), v("t0_ns", t0_ns), v("wrist", wrist);
      v("wrist_next", wrist_next), v("q_from", q_from), v("blend_t0_ns", blend_t0_ns);
      v("blend_ns", blend_ns), v("grip_task", grip_task), v("s", s), v("s_goal", s_goal);
      v("mode", mode), v("s_mga", s_mga), v("s_pre", s_pre), v("pre_t0_ns", pre_t0_ns);
      v("pre_t1_ns", pre_t1_ns), v("mark_ns", mark_ns), v("ref_m", ref_m), v("goal_m", goal_m);
      v("speed_m_s", speed_m_s), v("outcomes", outcomes), v("roll_base", roll_base),
          v("roll_path", roll_path);
      v("roll_t0_ns", roll_t0_ns), v("roll_ns", roll_ns), v("roll_q0", roll_q0);
      v("roll_axis_W", roll_axis_W), v("attempt", attempt), v("regrasps", regrasps);
      v("roll_width_m", roll_width_m), v("roll_open_m", roll_open_m), v("roll_pads_W", roll_pads_W);
      v("roll_open_per_m", roll_open_per_m), v("roll_squeeze", roll_squeeze);
      v("stroke_t0_ns", stroke_t0_ns), v("open_end_ns", open_end_ns);
      v("stroke_from", stroke_from), v("stroke_u", stroke_u);
      v("stroke_accel_m", stroke_accel_m), v("stroke_speed_m_s", stroke_speed_m_s);
      v("stroke_cruise_s", stroke_cruise_s);
      v("site_O", site_O), v("ref_q", ref_q), v("grip_width_m", grip_width_m);
      v("correction", correction), v("seen_ns", seen_ns);
    }
  };

 private:
  struct Object {
    int body = 0;
    ObjectShape shape;
    std::unique_ptr<Input<physics::BodyState>> state;
    std::unique_ptr<Input<grasp::ObjectGrasp>> grasp;
  };
  const Object& object_of(int body) const;
  Pose wrist_W(const Memory& m, int64_t t_ns) const;
  devices::JointAngles hand_of(const Memory& m, int64_t t_ns) const;
  void begin(Context& ctx, Memory& m);
  void step_digits(Context& ctx, Memory& m, double dt_s);
  void finish_task(Context& ctx, Memory& m, const char* event, int32_t outcome,
                   std::vector<Field> extra = {});
  // The online correction during a reach (docs/users.md "Reach"): once the grip site, carried
  // with the object since the reach was planned, has been correct_m or more from the offset's
  // aim for kCorrectionDelay_s, the wrist's offset moves on a minimum-jerk path (Fitts' time
  // for the distance) to where the site is then, unless the grasp pose would then be farther
  // than reach_m from the wrist's start.
  void correct_reach(Memory& m, int64_t t_ns) const;
  // A Fitts'-law move of the wrist to `to` from where it is (a reach's correction so far
  // included; the correction ends); `loaded`: with the held object, no faster than its loads
  // allow (load_acceleration_m_s2).
  void move(Memory& m, int64_t t_ns, const Pose& to, double width_m, bool loaded = false);
  // A movement's duration: Fitts' law for `distance_m` to a target `width_m` wide, times the
  // user's time scale.
  double movement_s(double distance_m, double width_m) const;
  // Whether a grasped object moves slower than kStill_m_s.
  bool at_rest(int body) const;
  // The largest acceleration the held object's loads (the dynamic `clear of` bodies of its
  // grasp line, which rest on it) stand: kLoadShare of μ g for each; +inf without loads.
  double load_acceleration_m_s2(const Memory& m) const;
  // The wrist drawn back by approach_m along the palm's normal (H's +Y: away from what the palm
  // faces).
  Pose drawn_back(const Pose& X_WH) const;
  // Before a regrasp: drawn back, then clear_above (reach.h) a digit radius above the object's
  // top.
  Pose withdrawn(const Memory& m, const Pose& X_WH) const;
  // A place surface's top (z in W, its pose in the scene) and the gap from the placed object's
  // lowest point down to it.
  static double top_m(const physics::Body& surface);
  double gap_m(const Task& place) const;
  void open_hand(Memory& m, int64_t t_ns);
  void begin_roll(Memory& m, int64_t t_ns, const Task& task);
  // The joint change of the rolls so far at t (roll_base plus the current path's point).
  devices::JointAngles roll_offset(const Memory& m, int64_t t_ns) const;
  bool held(const Memory& m) const;
  Vec3 object_p(const Memory& m) const;

  physics::Scene scene_;
  physics::HandSpec hand_;
  hand::TrackerMounting mount_;
  Population population_;
  uint64_t seed_;
  UserTraits traits_;
  std::vector<Task> tasks_;
  std::vector<std::optional<GripGeometry>> grips_;  // per task (grasp lines)
  std::vector<Object> objects_;
  GraspType rest_;                          // the relaxed hand's path before the first grasp
  std::unique_ptr<hand::HandModel> model_;  // for planning rolls (null without a roll line)
  // The drawn hand's proxy centres in the tracked hand's frame H at t (empty: not seen).
  std::vector<Eigen::Vector3d> drawn_centres_H(const Memory& m, int64_t t_ns) const;
  // At a roll's success (docs/users.md "Roll"): the thumb and the index go, over the digits'
  // time at the closing speed, to the drawn digits' posture plus kHoldSqueeze times the
  // pinch's squeeze (Memory::roll_squeeze).
  void begin_hold(Memory& m, int64_t t_ns);
  double reach_m_, approach_m_, margin_m_, pushed_m_, carry_tol_m_, stroke_m_, correct_m_;
  bool palm_power_;  // palm_contact: power
  int32_t regrasps_;
  Duration hold_timeout_, open_time_;
  Output<Pose> wrist_;
  Output<devices::JointAngles> hand_rad_;
  Input<devices::Amplitudes> amplitude_;
  // The drawn (simulated) hand the user sees, for the hold after a roll (unconnected: no
  // bodies, and the hold is the roll's end posture).
  Input<physics::HandProxies> seen_hand_;
  State<Memory> memory_;
};

}  // namespace tactus::users
