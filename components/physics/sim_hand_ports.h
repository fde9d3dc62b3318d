// The ports and state of one simulated hand of physics.ode (sim_hand.h): its outputs, named as
// hand.kinematics' so that schedules swap sources (contact_solver.h lists them), and the
// targets of the last exchange, from which the next exchange's inner steps interpolate.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "components/kernel/component.h"
#include "components/physics/sim_hand.h"

namespace tactus::physics {

class SimHandPorts {
 public:
  // `start`: the bodies where the scene puts them (the targets until the first arrive).
  SimHandPorts(Component* owner, const HandSpec& hand, const std::vector<BodyState>& start);
  // The outputs for the world's state now, with its last contacts.
  void evaluate(const SimHand& sim, const std::vector<Contact>& contacts);
  // The targets the bodies were driven to in the last exchange; the next exchange's.
  const std::vector<BodyState>& last_targets() const { return target_->get(); }
  void set_targets(const std::vector<BodyState>& t) { target_->next() = t; }

 private:
  HandSpec spec_;
  std::unique_ptr<State<std::vector<BodyState>>> target_;
  std::unique_ptr<Output<HandProxies>> proxies_;
  std::unique_ptr<Output<std::vector<Pose>>> links_;
  std::unique_ptr<Output<Pose>> wrist_, palm_;
  std::unique_ptr<Output<Vec3>> v_, w_;
  std::unique_ptr<Output<std::array<double, 6>>> stretch_;
  std::unique_ptr<Output<double>> depth_;
};

}  // namespace tactus::physics
