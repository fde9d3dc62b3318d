// The ODE world behind the contact solver: one world, one simple space, one contact group.
//
// Each step (the paper's Algorithm 1, lines 9 and 21-23): apply spring and input forces, move
// kinematic bodies to their targets, collide every geom pair whose bounding boxes overlap, in
// scene order, sort the contacts canonically, create one temporary contact joint per contact
// that involves a dynamic body, take one QuickStep, empty the contact group. Contacts of a
// hand body (one with a region) with kinematic or static geometry, and of pairs switched off
// at run time, are reported but make no joint; two hand bodies never collide.
// QuickStep draws from ODE's process-global generator, so every step seeds it first.
// The implementation is one file per part: ode_world.cpp (construction, inputs, the step),
// ode_world_build.cpp, ode_world_collide.cpp (broad phase, near callback, mesh contacts of a
// hand), ode_world_contact_joints.cpp, ode_world_islands.cpp, ode_world_sleep.cpp,
// ode_world_checkpoint.cpp.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include <ode/ode.h>

#include "components/kernel/bytes.h"
#include "components/physics/anchor.h"
#include "components/physics/ccd.h"
#include "components/physics/contact_model.h"
#include "components/physics/scene.h"
#include "components/physics/spin.h"
#include "components/physics/types.h"

namespace tactus::physics {

struct WorldParams {
  double erp = 0.2;    // ODE default: the paper gives none
  double cfm = 1e-10;  // ODE default in double precision
  // dWorldQuickStep (iterative, `iterations` sweeps) or dWorldStep (ODE's exact Dantzig LCP).
  enum Solver { kQuickStep, kDantzig } solver = kQuickStep;
  int iterations = 20;           // QuickStep iterations
  double sor = 1.3;              // QuickStep over-relaxation
  double surface_layer_m = 0.0;  // penetration allowed before contacts push apart (ODE: 0)
  // Sleeping: a free body (no joint, spring or kinematic drive) that stays within
  // sleep_distance_m and sleep_angle_rad of where it was `sleep_steps` steps ago is disabled
  // until something touches, pushes or uncovers it. 0 steps: never. Judging displacement over
  // a window rather than speed lets a jittering stack sleep but not a body that accelerates.
  double sleep_distance_m = 0.003, sleep_angle_rad = 0.01;
  int sleep_steps = 40;
  // Continuous collision for fast bodies (ccd.h): a body whose speed × step exceeds its
  // smallest radius does not pass into an obstacle within a step.
  bool ccd = true;
  // A body with no joint, contact or input torque keeps its angular momentum (spin.h).
  bool keep_angular_momentum = true;
  // Resting contacts take back their slip since they began (anchor.h), in every island.
  bool friction_anchor = false;
  // Stacks: an awake island where a free dynamic body rests on another, with no hand,
  // kinematic or jointed body in it, takes n inner steps per exchange with friction anchors on
  // its contacts, n = ceil(levels / 3) between 2 and stack_substeps (levels: how many bodies
  // high it stands; each of step()'s `of` steps takes ceil(n / of)); rubble (a stack with a
  // body that moved faster than 0.25 m/s in the last 2 s) one step with anchors; the rest of
  // the world one step (docs/scenes.md, "Stacks"). 1: stacks are stepped like the rest,
  // without anchors.
  int stack_substeps = 4;
  // Speculative contacts for the hands' bodies (the simulated hand's `hand_contact_margin_m`;
  // 0: none, as for a kinematic hand): their geoms collide as if this much larger, every depth
  // is reduced by it, and a contact still short of touching (a gap g) gets a joint that lets
  // the pair approach at most (g + 0.1 mm) / h in the step, so that a finger arriving fast
  // stops 0.1 mm inside the surface (then felt) instead of a step's travel inside it. Such a
  // contact is not reported. Against meshes each depth is also checked against the exact geom
  // and the contact's triangle (mesh_hand_contact.h).
  double hand_margin_m = 0;
  // The islands where a hand body touches something (with all they touch or are jointed to) are
  // solved by ODE's exact dWorldStep; the rest by `solver` (the
  // simulated hand's
  // `hand_solver: dantzig`): QuickStep's iterations leave a light phalanx between the heavy palm
  // and an object millimetres deep, and Dantzig throws stacks apart (docs/scenes.md, "Solver").
  bool exact_hands = false;
};

// A body's mass and its inertia about its centre of mass in the body frame (row-major), as the
// world gives it to ODE (from `mass_kg` or the density and the shape).
struct MassInertia {
  double mass_kg = 0;
  std::array<double, 9> I_kg_m2{};
};
MassInertia mass_inertia(const Body& b);

class OdeWorld {
 public:
  OdeWorld(const Scene& scene, const WorldParams& params);
  ~OdeWorld();
  OdeWorld(const OdeWorld&) = delete;
  OdeWorld& operator=(const OdeWorld&) = delete;

  // Bodies with an ODE body (dynamic and kinematic), in scene order: indices 0..n-1.
  size_t body_count() const { return bodies_.size(); }
  BodyState state(size_t i) const;
  void set_state(size_t i, const BodyState& s);
  void add_wrench(size_t i, const Wrench& w);
  // Smallest distance from the body's frame to its collision surface (for tunnelling checks).
  double min_radius_m(size_t i) const { return min_radius_[i]; }
  double mass_kg(size_t i) const { return mass_[i]; }
  // Largest distance from the body's centre of mass to its collision surface.
  double max_radius_m(size_t i) const { return max_radius_[i]; }
  // For the simulated hand (sim_hand.h): the ODE world and bodies, to join and drive them; a
  // body that never sleeps; a geom's hand region (-1 none).
  dWorldID ode_world() const { return world_; }
  dBodyID ode_body(size_t i) const { return bodies_[i]; }
  void keep_awake(size_t i) { may_sleep_[i] = 0; }
  int region(size_t i) const { return region_[i]; }
  // The solver's work so far, a deterministic measure of cost: over every ODE step taken
  // (inner steps included), the joints of its awake bodies summed (a contact between two
  // bodies counts twice). Counted from construction; not part of a checkpoint.
  uint64_t joint_steps() const { return joint_steps_; }
  // Bodies whose approach the continuous collision cut in the last (inner) step.
  size_t swept() const { return ccd_.cut_count(); }

  // From the next step on, these body pairs no longer push each other: their contacts are
  // still reported, without contact joints (a held object stays felt and classified). The
  // scene's no_collide pairs are not collided at all. Throws std::out_of_range naming a bad
  // index.
  void set_disabled_pairs(const std::vector<std::array<int32_t, 2>>& pairs);
  // One step of h seconds with ODE's generator seeded from `seed`: inner step `inner` (from 0)
  // of `of` in one exchange. Later inner steps merge their contacts into the first's
  // (merge_deepest, substeps.h); the last judges sleep.
  void step(double h, unsigned long seed, int inner = 0, int of = 1);
  // The contacts of the last step (or exchange of inner steps), canonical order.
  const std::vector<Contact>& contacts() const { return contacts_; }
  void restore_contacts(std::vector<Contact> c) { contacts_ = std::move(c); }
  // The bodies' exact internal state (position, quaternion and rotation matrix bit for bit,
  // velocities), for checkpoints: restoring through the public setters would renormalise the
  // quaternion and change its last bits.
  void save(ByteWriter& w) const;
  void load(ByteReader& r);
  double kinetic_energy_J() const;
  size_t sleeping() const;

 private:
  // The near callback (ode_world_collide.cpp): a's and b's contacts into raw_; the branch for a
  // hand against a triangle mesh asks mesh_hand_contact.h for each contact's depth.
  void collide(dGeomID a, dGeomID b);
  void apply_springs();
  void update_sleep();
  void restart_window(size_t i);
  void sweep(double h);                                // the continuous collision before a step
  static double dot(const dReal* a, const double* b);  // a · b of two 3-vectors
  // Each body's island group this step (group_): plain, a hand's (exact_hands: solved by
  // dWorldStep), a stack (WorldParams::stack_substeps).
  // A stack's group is kStack + its inner steps in this step; rubble's is kStack + 1. An island
  // without an awake body is asleep: ODE's step starts its islands from awake bodies and never
  // reaches it, so its contacts get no joint.
  enum Group : int { kAsleep = -1, kPlain = 0, kHands = 1, kStack = 2 };
  // Rubble (classify_islands): a stack with a body faster than kRubbleSpeed_m_s within the
  // last kRubbleQuiet_s.
  static constexpr double kRubbleSpeed_m_s = 0.25, kRubbleQuiet_s = 2.0;
  void classify_islands(double h);
  bool free_body(int g) const;  // a dynamic body, not driven, not a hand's
  // Per body: how many levels its stack stands (stack_inner_steps), from near_ and raw_.
  void stack_levels(std::vector<int>& levels);
  // ODE's steps of the awake bodies, group by group (the others paused meanwhile).
  void solve_groups(double h, unsigned long seed);
  void step_stacks(double h, unsigned long seed, int group);  // a stack group's inner steps
  // The inner steps per exchange of a stack `levels` bodies high (0: not standing on static
  // geometry).
  int stack_inner_steps(int levels) const;
  void solve(double h, bool exact);  // ODE's step of the awake bodies: exact or `solver`'s
  // Collides the geom pairs whose bounding boxes overlap, in scene order, into raw_; with
  // `only` >= 0, only pairs of that group's bodies and static geometry.
  void broad_phase(int only);
  // Contact raw_[i]'s joint for a step of h, anchored if `anchor` and raw_[i] starts its pair's
  // run or continues an anchored one (in_pair: its index in that run). Without `joint` only
  // the anchor is kept (touched), for a pair of an asleep island.
  void make_joint(size_t i, double h, bool anchor, bool joint, bool& anchored, size_t& in_pair);
  // Geoms i < j of one broad phase: collide() them, or with the cache (only in the step's own
  // broad phase) copy their last contacts; `cursor` walks cached_pairs_.
  void collide_pair(size_t i, size_t j, bool cache, size_t& cursor);
  bool anchors_in_use() const { return params_.friction_anchor || params_.stack_substeps > 1; }
  // Whether the pair whose contacts start at raw_[first] is anchored this step (anchor.h).
  bool anchor_pair(size_t first);

  const Scene& scene_;
  WorldParams params_;
  dWorldID world_;
  dSpaceID space_;
  dJointGroupID contact_group_;
  std::vector<dBodyID> bodies_;  // scene index -> body (non-static only)
  std::vector<dGeomID> geoms_;   // scene index -> geom
  std::vector<dGeomID> exact_;   // scene index -> a grown hand geom's own size (outside the
                                 // space; against meshes), else null
  std::vector<dTriMeshDataID> mesh_data_;
  std::vector<std::vector<double>> mesh_vertices_;  // kept alive for ODE
  std::vector<std::vector<dTriIndex>> mesh_indices_;
  std::vector<double> min_radius_, mass_, max_radius_;
  ccd::SweptSpheres ccd_;
  SpinKeeper spin_;
  FrictionAnchors anchors_;
  std::vector<char> may_sleep_;  // per ODE body
  struct Stillness {
    int32_t steps = 0;    // steps since the window started
    bool asleep = false;  // put to sleep by update_sleep (ODE may wake it in a step)
    std::array<double, 3> p{};
    std::array<double, 4> q{1, 0, 0, 0};
  };
  std::vector<Stillness> still_;                     // per ODE body: the current sleep window
  std::vector<char> scratch_still_, scratch_group_;  // update_sleep's work space
  std::vector<size_t> scratch_root_;
  std::vector<int> region_;      // scene index -> region index or -1
  std::vector<char> hand_body_;  // scene index -> one of a hand's bodies
  std::vector<char> driven_;     // per ODE body: kinematic, jointed or on a spring (never a stack)
  std::vector<int> group_;       // per ODE body: its island's group this step (classify_islands)
  std::vector<int> root_group_, level_, near_top_, body_levels_;  // classify_islands' work space
  std::vector<size_t> scratch_near_root_;
  std::vector<std::pair<int, int>> near_;  // body pairs whose bounding boxes overlap (step)
  std::vector<double> quiet_s_;  // per ODE body: time since it was faster than kRubbleSpeed_m_s
  uint64_t joint_steps_ = 0;     // joint_steps()
  int of_ = 1;                   // step()'s `of`: the steps of this exchange
  std::vector<std::array<dReal, 6>> held_wrench_;      // step_stacks: the inputs, for inner steps
  std::vector<char> excluded_;                         // no_collide, [g1 * n + g2], both orders
  std::vector<char> unpushed_;                         // set_disabled_pairs, likewise
  std::vector<std::array<int32_t, 2>> runtime_pairs_;  // the last set_disabled_pairs list
  std::vector<Material> pair_;  // combined contact parameters, [material1 * M + material2]
  const Material& pair(int g1, int g2) const;
  // Contact raw_[index]'s surface parameters at step h: friction, softness (the material's
  // form converted at h), bounce (ODE's, or the apex model of scene.h's Material).
  void set_surface(dContact& ct, size_t index, double h) const;
  ErpCfm softness(size_t index, double h) const;
  std::vector<dJointID> joints_;
  struct RawContact {
    int g1, g2;
    bool sense_only;    // no dynamic body: reported, but no contact joint
    dContactGeom geom;  // a hand pair's depth without the margin (negative: a gap)
    bool speculative;   // a hand pair short of touching: a joint, not reported
  };
  std::vector<RawContact> raw_;
  // The collision cache (broad_phase): a pair of geoms that are static or belong to a body
  // unmoved (bit for bit) since the last step's broad phase gets that step's contacts again
  // instead of a new dCollide, which would give the same. Only primitive shapes of free or
  // jointed dynamic bodies (no hand, kinematic body or mesh); cleared by set_disabled_pairs
  // and load.
  struct PairContacts {
    int g1, g2;
    uint32_t begin, end;  // its contacts in cached_raw_
  };
  std::vector<PairContacts> cached_pairs_, next_pairs_;  // in broad-phase order
  std::vector<RawContact> cached_raw_, next_raw_;
  std::vector<char> cacheable_;                   // per geom: its pairs may be cached
  std::vector<char> unmoved_;                     // per geom: static or unmoved this step
  std::vector<std::array<dReal, 15>> last_pose_;  // per ODE body: position, rotation there
  void mark_unmoved();                            // unmoved_ and last_pose_ for this step
  // The contact joint of c (in raw_) for a step of h.
  // The contact joint's parameters for c (its surface, the first friction direction).
  dContact contact_of(const RawContact& c, double h);
  void attach(const dContact& ct);  // a contact joint between ct's two bodies
  std::vector<Contact> contacts_;
  std::vector<Contact> inner_contacts_;  // a later inner step's, before merging
  std::vector<dContactGeom> scratch_, pair_geoms_;
  std::vector<std::array<dReal, 6>> aabb_;
};

}  // namespace tactus::physics
