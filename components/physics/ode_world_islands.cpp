// OdeWorld's islands (ode_world.h): which group each island of a step belongs to (plain, a
// hand's, a stack of n inner steps, rubble) and the passes that step each group.
#include <algorithm>
#include <cmath>
#include <utility>

#include "components/physics/islands.h"
#include "components/physics/ode_world.h"
#include "components/physics/substeps.h"

namespace tactus::physics {

void OdeWorld::classify_islands(double h) {
  // The islands of this step: bodies joined by a contact joint, a scene joint or one hand.
  const size_t nb = bodies_.size();
  Islands is(scratch_root_, nb);
  for (const RawContact& c : raw_)
    if (!c.sense_only) is.join(c.g1, c.g2);
  for (const Joint& j : scene_.joints) is.join(j.body1, j.body2);
  for (const HandSpec& hs : scene_.hands)
    for (int k = 1; k < hs.body_count; ++k) is.join(hs.first_body, hs.first_body + k);
  std::vector<int>& group = root_group_;  // per island root
  group.assign(nb, kPlain);
  if (params_.stack_substeps > 1) {
    // A stack: an awake island where a free dynamic body rests on another, nothing driven.
    enum : char { kTouching = 1, kDriven = 2, kAwake = 4, kRubble = 8 };
    std::vector<char>& flags = scratch_still_;
    flags.assign(nb, 0);
    for (size_t i = 0; i < nb; ++i)
      flags[is.find(i)] |= static_cast<char>((free_body(static_cast<int>(i)) ? 0 : kDriven) |
                                             (dBodyIsEnabled(bodies_[i]) ? kAwake : 0));
    // Rubble: a free body that moved faster than kRubbleSpeed_m_s (its centre's speed plus
    // |w| x its largest radius) within the last kRubbleQuiet_s makes its island rubble, a
    // collapse or a hit that substeps would not protect from drift: one step with anchors.
    for (size_t i = 0; i < nb; ++i) {
      if (!free_body(static_cast<int>(i))) continue;
      const dReal* v = dBodyGetLinearVel(bodies_[i]);
      const dReal* w = dBodyGetAngularVel(bodies_[i]);
      const double speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) +
                           max_radius_[i] * std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
      double& quiet = quiet_s_[i];
      quiet = speed > kRubbleSpeed_m_s ? 0 : std::min(quiet + h, kRubbleQuiet_s);
      if (quiet < kRubbleQuiet_s) flags[is.find(i)] |= kRubble;
    }
    // Resting: the bodies' points at the contact move apart slower than an anchor's sliding
    // speed (an impact between two free bodies is no stack: its bounce is one step's).
    const auto resting = [](const dContactGeom& g) {
      const dReal* p = g.pos;
      dVector3 v1, v2;
      dBodyGetPointVel(dGeomGetBody(g.g1), p[0], p[1], p[2], v1);
      dBodyGetPointVel(dGeomGetBody(g.g2), p[0], p[1], p[2], v2);
      const double dv[3] = {v1[0] - v2[0], v1[1] - v2[1], v1[2] - v2[2]};
      return std::sqrt(dv[0] * dv[0] + dv[1] * dv[1] + dv[2] * dv[2]) <
             FrictionAnchors::kSlipSpeed_m_s;
    };
    // (Only an awake island's contacts: the others' flags decide nothing.)
    bool stacks = false;  // any island is a stack that is not rubble: its levels count
    for (const RawContact& c : raw_) {
      if (c.sense_only || !free_body(c.g1) || !free_body(c.g2)) continue;
      char& f = flags[is.find(static_cast<size_t>(c.g1))];
      if ((f & kAwake) && !(f & kTouching) && resting(c.geom)) {
        f |= kTouching;
        stacks = stacks || !(f & (kDriven | kRubble));
      }
    }
    std::vector<int>& levels = body_levels_;
    if (stacks) stack_levels(levels);
    for (size_t i = 0; i < nb; ++i)
      if (flags[i] == (kTouching | kAwake | kRubble)) {
        group[i] = kStack + 1;
      } else if (flags[i] == (kTouching | kAwake)) {
        group[i] = kStack + (stack_inner_steps(levels[i]) + of_ - 1) / of_;
      }
  }
  if (params_.exact_hands && !scene_.hands.empty()) {
    // Exact: the islands where a hand body has a contact joint (in free space QuickStep
    // follows the hand's joints well enough, at a fraction of the cost). Meshes too since the
    // fifth session's mesh contacts (mesh_hand_contact.h): before them the exact solve left
    // ODE's triangle contacts as deep and halved the bunny's successes; with them it raised
    // them (docs/experiments.md, "The bunny").
    std::vector<char>& touched = scratch_still_;
    touched.assign(nb, 0);
    for (const RawContact& c : raw_) {
      if (c.sense_only ||
          !(hand_body_[static_cast<size_t>(c.g1)] || hand_body_[static_cast<size_t>(c.g2)]))
        continue;
      const int body = hand_body_[static_cast<size_t>(c.g1)] ? c.g1 : c.g2;
      touched[is.find(static_cast<size_t>(body))] = 1;
    }
    for (size_t i = 0; i < nb; ++i)
      if (touched[i]) group[i] = kHands;
  }
  std::vector<char>& awake = scratch_group_;  // per island root: has an awake body
  awake.assign(nb, 0);
  for (size_t i = 0; i < nb; ++i)
    if (dBodyIsEnabled(bodies_[i])) awake[is.find(i)] = 1;
  for (size_t i = 0; i < nb; ++i) {
    const size_t root = is.find(i);
    group_[i] = awake[root] ? group[root] : kAsleep;
  }
}

bool OdeWorld::free_body(int g) const {
  const auto i = static_cast<size_t>(g);
  return i < bodies_.size() && !driven_[i] && !hand_body_[i];
}

void OdeWorld::stack_levels(std::vector<int>& levels) {
  const size_t nb = bodies_.size();
  // How many bodies high each stack stands, counted through free bodies whose bounding boxes
  // overlap (a column whose boxes are a hair apart in this step still weighs on its base): a
  // body touching static geometry is level 1, one next to a level-k body (and none lower)
  // k + 1, one without such a path to the ground 0. An island takes the highest level of the
  // bodies so connected to it; any 0 among them, the most inner steps.
  std::vector<int>& level = level_;
  level.assign(nb, 0);
  for (const RawContact& c : raw_)
    if (!c.sense_only && static_cast<size_t>(c.g2) >= nb && free_body(c.g1))
      level[static_cast<size_t>(c.g1)] = 1;
  Islands near(scratch_near_root_, nb);
  for (const auto& [i, j] : near_) {
    if (!free_body(i) || !free_body(j)) continue;
    near.join(i, j);
  }
  for (bool changed = true; changed;) {
    changed = false;
    for (const auto& [i, j] : near_) {
      if (!free_body(i) || !free_body(j)) continue;
      int& a = level[static_cast<size_t>(i)];
      int& b = level[static_cast<size_t>(j)];
      for (auto [from, to] : {std::pair{&a, &b}, std::pair{&b, &a}})
        if (*from > 0 && (*to == 0 || *to > *from + 1)) *to = *from + 1, changed = true;
    }
  }
  std::vector<int>& top = near_top_;  // per root of `near`: its highest level, -1 for a 0
  top.assign(nb, 0);
  for (size_t i = 0; i < nb; ++i) {
    if (!free_body(static_cast<int>(i))) continue;
    int& t = top[near.find(i)];
    if (t >= 0) t = level[i] == 0 ? -1 : std::max(t, level[i]);
  }
  // Per body: its island's levels (the highest of its `near` group; 0 for a group with a 0).
  levels.resize(nb);
  for (size_t i = 0; i < nb; ++i) levels[i] = std::max(top[near.find(i)], 0);
}

int OdeWorld::stack_inner_steps(int levels) const {
  // Measured (docs/performance.md, "Stacks at the defaults"), worst of seeds 1-3: with 2 inner
  // steps towers of 5 and 7 boxes and a 4-row wall stand within 0.75 mm, with 3 a 7-box tower
  // within 0.35 mm (10 boxes: 0.98), with 4 a 10-box tower within 0.64 mm.
  constexpr int kLevelsPerInnerStep = 3;
  const int wanted = levels == 0
                         ? params_.stack_substeps
                         : std::max(2, (levels + kLevelsPerInnerStep - 1) / kLevelsPerInnerStep);
  return std::min(params_.stack_substeps, wanted);
}

void OdeWorld::solve_groups(double h, unsigned long seed) {
  const size_t nb = bodies_.size();
  bool hands = false;
  std::vector<int>& stacks = level_;  // the stack groups present, ascending
  stacks.clear();
  for (size_t i = 0; i < nb; ++i) {
    hands = hands || group_[i] == kHands;
    if (group_[i] > kStack) stacks.push_back(group_[i]);
  }
  if (!hands && stacks.empty()) return solve(h, false);
  std::sort(stacks.begin(), stacks.end());
  stacks.erase(std::unique(stacks.begin(), stacks.end()), stacks.end());
  // Each pass steps one group: the other groups' awake bodies are disabled meanwhile. No joint
  // crosses the groups, so ODE wakes nothing across.
  std::vector<char>& paused = scratch_still_;
  const auto pass = [&](int g) {
    paused.assign(nb, 0);
    for (size_t i = 0; i < nb; ++i)
      if (group_[i] != g && dBodyIsEnabled(bodies_[i])) {
        paused[i] = 1;
        dBodyDisable(bodies_[i]);
      }
    if (g > kStack)
      step_stacks(h, seed, g);
    else
      solve(h, g == kHands);
    for (size_t i = 0; i < nb; ++i)
      if (paused[i]) dBodyEnable(bodies_[i]);
  };
  if (hands) pass(kHands);
  pass(kPlain);
  for (const int g : stacks) pass(g);
}

void OdeWorld::step_stacks(double h, unsigned long seed, int group) {
  // The inputs (wrenches and springs) of the step act in every inner step: ODE clears them
  // after the first.
  const size_t nb = bodies_.size();
  held_wrench_.resize(nb);
  for (size_t i = 0; i < nb; ++i) {
    if (group_[i] != group) continue;
    const dReal* f = dBodyGetForce(bodies_[i]);
    const dReal* t = dBodyGetTorque(bodies_[i]);
    held_wrench_[i] = {f[0], f[1], f[2], t[0], t[1], t[2]};
  }
  const int n = group - kStack;
  const double hi = h / n;
  for (int k = 0; k < n; ++k) {
    if (k > 0) {  // collide the stacks again (new contacts with others wait for the next step)
      dJointGroupEmpty(contact_group_);
      broad_phase(group);
      bool anchored = false;
      size_t in_pair = 0;
      for (size_t i = 0; i < raw_.size(); ++i)
        if (!raw_[i].sense_only) make_joint(i, hi, true, true, anchored, in_pair);
      for (size_t i = 0; i < nb; ++i) {  // a sleeping body still holds its unused inputs
        if (group_[i] != group || !dBodyIsEnabled(bodies_[i])) continue;
        const auto& w = held_wrench_[i];
        dBodyAddForce(bodies_[i], w[0], w[1], w[2]);
        dBodyAddTorque(bodies_[i], w[3], w[4], w[5]);
      }
      dRandSetSeed(inner_seed(seed, k));
    }
    solve(hi, false);
  }
}

}  // namespace tactus::physics
