#pragma once
// A scene hand made dynamic, jointed and driven toward targets computed from the hand model,
// one 5 ms step per target (tests/components/physics/sim_hand_test.cpp,
// mesh_hand_test.cpp).
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "components/hand/hand_model.h"
#include "components/physics/ode_world.h"
#include "components/physics/sim_hand.h"
#include "tools/app/registry.h"

namespace tactus::test {

using physics::BodyState;
constexpr double kPi = 3.14159265358979323846;
constexpr double kStep_s = 0.005;
constexpr size_t kIndexDistal =
    6;  // proxies: palm, thumb (3), index proximal, intermediate, distal

// Minimum jerk from 0 to 1 over [0, 1]: position and rate.
inline double mj(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (10 - 15 * s + 6 * s * s);
}
inline double mj_rate(double s) {
  if (s <= 0 || s >= 1) return 0;
  return 30 * s * s * (1 - 2 * s + s * s);
}

struct Rig {
  physics::Scene scene;
  std::unique_ptr<physics::OdeWorld> world;
  std::unique_ptr<physics::SimHand> sim;
  hand::HandModel model{hand::HandDimensions{}};
  explicit Rig(const std::string& statics) : Rig(physics::SimHandParams{}, statics) {}
  Rig(const physics::SimHandParams& p, const std::string& statics,
      const physics::WorldParams& wp = {}) {
    scene = physics::parse_scene(
        "hands:\n  - {name: hand, side: right, length_m: 0.19, breadth_m: 0.085, p_m: [0, 0, "
        "0.5], q: " +
            wrist_q() + "}\n" + statics,
        "sim_hand.yaml", app::scene_loaders());
    const physics::HandArticulation a = app::scene_loaders().articulation(scene.hands[0]);
    physics::make_hand_dynamic(scene, scene.hands[0], a, p.hand_mass_kg);
    world = std::make_unique<physics::OdeWorld>(scene, wp);
    sim = std::make_unique<physics::SimHand>(*world, scene.hands[0], a, p);
  }
  // Palm down, fingers along +x: H's y is W's z, H's -z is W's x.
  static std::string wrist_q() {
    const Eigen::Quaterniond q = orientation();
    return "[" + std::to_string(q.w()) + ", " + std::to_string(q.x()) + ", " +
           std::to_string(q.y()) + ", " + std::to_string(q.z()) + "]";
  }
  static Eigen::Quaterniond orientation() {
    Eigen::Matrix3d R;
    R.col(0) = Eigen::Vector3d(0, -1, 0);
    R.col(1) = Eigen::Vector3d(0, 0, 1);
    R.col(2) = Eigen::Vector3d(-1, 0, 0);
    return Eigen::Quaterniond(R);
  }
  // The proxies' targets for joints q turning at qdot, the wrist at pose X_WH moving at v, w.
  std::vector<BodyState> targets(const std::array<double, 22>& q, const Pose& X_WH,
                                 const Eigen::Vector3d& v, const Eigen::Vector3d& w,
                                 const std::array<double, 22>& qdot = {}) {
    model.set_state(q, &qdot);
    std::vector<BodyState> out;
    const Eigen::Quaterniond R = to_eigen(X_WH.q);
    for (size_t k = 0; k < model.proxies().size(); ++k) {
      const int link = model.proxies()[k].link;
      const Pose X = compose(X_WH, model.proxy_pose(static_cast<int>(k)));
      const auto& V = model.link_velocity(link);  // in H: angular, then the link origin's
      const Eigen::Vector3d w_link(V[0], V[1], V[2]), v_link(V[3], V[4], V[5]);
      const Eigen::Vector3d r_H =
          to_eigen(model.proxy_pose(static_cast<int>(k)).p_m) - to_eigen(model.link_pose(link).p_m);
      const Eigen::Vector3d r = to_eigen(X.p_m) - to_eigen(X_WH.p_m);
      out.push_back({X.p_m, X.q, to_vec3(v + w.cross(r) + R * (v_link + w_link.cross(r_H))),
                     to_vec3(w + R * w_link)});
    }
    return out;
  }
  void step(const std::vector<BodyState>& targets) {
    sim->drive(targets, last.empty() ? targets : last, kStep_s, kStep_s);
    last = targets;
    world->step(kStep_s, 1);
  }
  std::vector<BodyState> last;  // the targets of the step before
  static Pose start() { return {{0, 0, 0.5}, to_quat(orientation())}; }
};

// The lowest point of capsule body `b` of `scene` at pose `s`.
inline double lowest_m(const physics::Scene& scene, size_t b, const BodyState& s) {
  const physics::Shape& c = scene.bodies[b].shape;
  const Vec3 axis = rotate(s.q, {0, 0, 0.5 * c.length_m});
  return s.p_m[2] - std::abs(axis[2]) - c.radius_m;
}

}  // namespace tactus::test
