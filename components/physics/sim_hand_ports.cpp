#include "components/physics/sim_hand_ports.h"

namespace tactus::physics {

SimHandPorts::SimHandPorts(Component* owner, const HandSpec& hand,
                           const std::vector<BodyState>& start)
    : spec_(hand) {
  const std::string& n = hand.name;
  const std::string of = "of the simulated hand '" + n + "'";
  target_ = std::make_unique<State<std::vector<BodyState>>>(
      owner, n + "_targets", "the targets " + of + " in the last exchange", start);
  proxies_ = std::make_unique<Output<HandProxies>>(
      owner, PortSpec{n + "_proxies", "", "W", "the proxy bodies' states " + of});
  links_ = std::make_unique<Output<std::vector<Pose>>>(
      owner, PortSpec{n + "_links", "", "W", "the 17 link frames " + of});
  wrist_ = std::make_unique<Output<Pose>>(
      owner, PortSpec{n + "_wrist", "", "W", "the wrist frame (palm link) " + of});
  palm_ = std::make_unique<Output<Pose>>(
      owner, PortSpec{n + "_palm_frame", "", "W", "the palm frame " + of});
  v_ = std::make_unique<Output<Vec3>>(
      owner, PortSpec{n + "_v_m_s", "m/s", "W", "the wrist's linear velocity " + of});
  w_ = std::make_unique<Output<Vec3>>(
      owner, PortSpec{n + "_w_rad_s", "rad/s", "W", "the angular velocity " + of});
  stretch_ = std::make_unique<Output<std::array<double, 6>>>(
      owner, PortSpec{n + "_stretch_m", "m", "",
                      "per region, tracked to simulated proxies while touching"});
  depth_ = std::make_unique<Output<double>>(
      owner, PortSpec{n + "_depth_m", "m", "", "the deepest contact " + of});
}

void SimHandPorts::evaluate(const SimHand& sim, const std::vector<Contact>& contacts) {
  HandProxies& p = proxies_->value();
  p.left = spec_.left ? 1 : 0;
  p.length_m = spec_.length_m;
  p.breadth_m = spec_.breadth_m;
  p.bodies = sim.bodies();
  links_->set(sim.links());
  wrist_->set(sim.wrist());
  palm_->set(sim.palm_frame());
  v_->set(sim.wrist_v_m_s());
  w_->set(sim.w_rad_s());
  stretch_->set(sim.stretch_m(target_->get(), contacts));
  depth_->set(sim.depth_m(contacts));
}

}  // namespace tactus::physics
