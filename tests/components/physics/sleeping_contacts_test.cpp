// Sleeping bodies' contacts (ode_world.h): a pair of bodies unmoved since the last step keeps
// that step's contacts (the collision cache), and an island without an awake body gets no
// contact joints. Both only save work: the contacts and states stay those of a world that
// collides every pair afresh each step (load() clears the cache), bit for bit.
#include <array>
#include <string>

#include <gtest/gtest.h>

#include "components/kernel/bytes.h"
#include "components/physics/ode_world.h"
#include "components/physics/scene.h"
#include "tests/support/physics_support.h"

namespace tactus {
namespace {

constexpr double kStep_s = 0.005;

// The 4-row wall (22 bricks), which sleeps standing, and a ball dropped onto it from 2 m (it
// lands at about 0.57 s).
std::string wall_and_dropped_ball() {
  return test::wall_scene(4) +
         "  - {name: ball, shape: sphere, radius_m: 0.1, mass_kg: 5, p_m: [0.3, 0, 2.0]}\n";
}

// Saves the world and loads it back: the same state, an empty collision cache.
void reload(physics::OdeWorld& world) {
  Bytes bytes;
  ByteWriter w(bytes);
  world.save(w);
  ByteReader r(bytes);
  world.load(r);
}

bool same_contacts(const std::vector<physics::Contact>& a, const std::vector<physics::Contact>& b) {
  if (a.size() != b.size()) return false;
  for (size_t k = 0; k < a.size(); ++k)
    if (a[k].body1 != b[k].body1 || a[k].body2 != b[k].body2 || a[k].region != b[k].region ||
        a[k].p_m != b[k].p_m || a[k].n != b[k].n || a[k].depth_m != b[k].depth_m)
      return false;
  return true;
}

bool same_state(const physics::BodyState& a, const physics::BodyState& b) {
  return a.p_m == b.p_m && a.q == b.q && a.v_m_s == b.v_m_s && a.w_rad_s == b.w_rad_s;
}

TEST(SleepingContacts, ASleepingWallHitByABallIsSteppedAsByAWorldThatCollidesAfresh) {
  const physics::Scene scene = physics::parse_scene(wall_and_dropped_ball(), "wall.yaml", {});
  physics::OdeWorld cached(scene, {}), fresh(scene, {});
  size_t most_asleep = 0;
  for (int k = 0; k < 200; ++k) {  // 1 s: the wall sleeps, then the ball wakes it
    const auto seed = static_cast<unsigned long>(k);
    cached.step(kStep_s, seed);
    reload(fresh);
    fresh.step(kStep_s, seed);
    ASSERT_TRUE(same_contacts(cached.contacts(), fresh.contacts())) << "step " << k;
    for (size_t i = 0; i < cached.body_count(); ++i)
      ASSERT_TRUE(same_state(cached.state(i), fresh.state(i))) << "step " << k << " body " << i;
    most_asleep = std::max(most_asleep, cached.sleeping());
  }
  EXPECT_EQ(most_asleep, 22u);  // every brick slept before the ball came
  EXPECT_LT(cached.sleeping(), 22u);
}

TEST(SleepingContacts, ABallLandingOnASleepingWallWakesAllOfIt) {
  // ODE wakes a whole touching group through its contact joints: the joints between two
  // sleeping bricks must exist as soon as their island has an awake body (here the ball).
  const physics::Scene scene = physics::parse_scene(wall_and_dropped_ball(), "wall.yaml", {});
  physics::OdeWorld world(scene, {});
  const int ball = 22;
  const auto touches_ball = [&] {
    for (const physics::Contact& c : world.contacts())
      if (c.body1 == ball || c.body2 == ball) return true;
    return false;
  };
  size_t asleep_before = 0;  // before the step in which the ball first touches
  int k = 0;
  for (; k < 200 && !touches_ball(); ++k) {
    asleep_before = world.sleeping();
    world.step(kStep_s, static_cast<unsigned long>(k));
  }
  ASSERT_LT(k, 200) << "the ball never landed";
  EXPECT_EQ(asleep_before, 22u) << "the wall was awake when the ball landed";
  EXPECT_EQ(world.sleeping(), 0u);  // that step's joints woke every brick
}

TEST(SleepingContacts, ASleepingBoxMovedBySetStateIsCollidedWhereItNowIs) {
  const std::string text =
      "static:\n  - {name: ground, shape: plane, normal: [0, 0, 1]}\nbodies:\n"
      "  - {name: box, shape: box, size_m: [0.2, 0.1, 0.1], density_kg_m3: 500, "
      "p_m: [0, 0, 0.05]}\n";
  const physics::Scene scene = physics::parse_scene(text, "box.yaml", {});
  physics::OdeWorld world(scene, {});
  int k = 0;
  for (; k < 100 && world.sleeping() == 0; ++k) world.step(kStep_s, static_cast<unsigned long>(k));
  ASSERT_EQ(world.sleeping(), 1u);
  world.step(kStep_s, static_cast<unsigned long>(k++));  // asleep and unmoved: from the cache
  const std::vector<physics::Contact> before = world.contacts();
  ASSERT_FALSE(before.empty());
  physics::BodyState s = world.state(0);
  s.p_m[0] += 0.02;  // 2 cm along x, still asleep
  world.set_state(0, s);
  ASSERT_EQ(world.sleeping(), 1u);
  world.step(kStep_s, static_cast<unsigned long>(k));
  ASSERT_EQ(world.contacts().size(), before.size());
  for (size_t c = 0; c < before.size(); ++c)
    EXPECT_DOUBLE_EQ(world.contacts()[c].p_m[0], before[c].p_m[0] + 0.02) << c;
}

}  // namespace
}  // namespace tactus
