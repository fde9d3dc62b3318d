#include "components/hand/kinematics.h"

#include <Eigen/Geometry>

#include "components/devices/calibration.h"

namespace tactus::hand {

namespace {

Eigen::Quaterniond quat(const devices::Pose& p) {
  return Eigen::Quaterniond(p.q[0], p.q[1], p.q[2], p.q[3]);
}
Eigen::Vector3d vec(const std::array<double, 3>& a) {
  return {a[0], a[1], a[2]};
}
std::array<double, 3> arr(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

devices::Pose pose(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  const Eigen::Quaterniond n = q.normalized();
  return {arr(p), {n.w(), n.x(), n.y(), n.z()}};
}

// a·b for poses: b's frame expressed in a's parent.
devices::Pose compose(const devices::Pose& a, const devices::Pose& b) {
  return pose(vec(a.p_m) + quat(a) * vec(b.p_m), quat(a) * quat(b));
}

devices::Pose inverse(const devices::Pose& a) {
  const Eigen::Quaterniond qi = quat(a).conjugate();
  return pose(-(qi * vec(a.p_m)), qi);
}

// A pose parameter: position (m) and roll-pitch-yaw (rad, R = Rz Ry Rx).
devices::Pose pose_param(Config& cfg, const std::string& prefix, std::string_view what) {
  const auto p = cfg.numbers(prefix + "_p_m", {0, 0, 0}, "m", std::string(what) + ": position");
  const auto r = cfg.numbers(prefix + "_rpy_rad", {0, 0, 0}, "rad",
                             std::string(what) + ": roll, pitch, yaw (R = Rz Ry Rx)");
  if (p.size() != 3) cfg.fail(prefix + "_p_m", "expected 3 numbers (x, y, z)");
  if (r.size() != 3) cfg.fail(prefix + "_rpy_rad", "expected 3 numbers (roll, pitch, yaw)");
  const Eigen::Quaterniond q(rotation_from_rpy({r[0], r[1], r[2]}));
  return pose({p[0], p[1], p[2]}, q);
}

HandDimensions dimensions_param(Config& cfg) {
  HandDimensions d;
  d.length_m = cfg.number("length_m", d.length_m, "m", "hand length, wrist crease to middle tip");
  d.breadth_m = cfg.number("breadth_m", d.breadth_m, "m", "palm breadth across the knuckles");
  if (!(d.length_m > 0.05 && d.length_m < 0.4))
    cfg.fail("length_m", "expected a hand length between 0.05 and 0.4 m");
  if (!(d.breadth_m > 0.02 && d.breadth_m < 0.2))
    cfg.fail("breadth_m", "expected a palm breadth between 0.02 and 0.2 m");
  const std::string hand = cfg.text("hand", "right", "right or left");
  if (hand != "right" && hand != "left") cfg.fail("hand", "expected right or left");
  d.side = hand == "left" ? devices::Hand::kLeft : devices::Hand::kRight;
  return d;
}

}  // namespace

Kinematics::Kinematics(Config& cfg)
    : Component(cfg),
      model_(std::make_unique<HandModel>(dimensions_param(cfg))),
      mapping_(mapping_params(cfg)),
      sensors_(static_cast<int>(cfg.integer("sensors", 18, "", "the glove's sensors: 18 or 22"))),
      X_TW_(pose_param(cfg, "transmitter", "the tracker's transmitter T in the world")),
      X_HR_(pose_param(cfg, "mount", "the tracker receiver in the wrist frame H")),
      min_cos_pitch_(cfg.number("min_cos_pitch", 0.2, "1",
                                "use equation 6 while |cos pitch| is at least this")),
      angles_rad_(this, {"angles_rad", "rad", "", "the glove's calibrated sensor angles"}),
      glove_time_ns_(this, {"glove_time_ns", "ns", "", "when the glove took the angles"}),
      tracker_(this, {"tracker", "", "T", "the wrist receiver's sample"}),
      joints_rad_(this, {"joints_rad", "rad", "", "joint angles (kGloveJointNames slots)"}),
      wrist_(this, {"wrist", "", "W", "the wrist frame H in the world"}),
      palm_(this, {"palm_frame", "", "W", "the palm frame in the world"}),
      v_m_s_(this, {"v_m_s", "m/s", "W", "linear velocity of the wrist frame"}),
      w_rad_s_(this, {"w_rad_s", "rad/s", "W", "angular velocity of the hand (equation 6)"}),
      links_(this, {"links", "", "W", "every link frame (HandModel::LinkId order)"}),
      proxies_(this, {"proxies", "", "W", "every collision proxy's pose and velocity"}),
      velocity_(min_cos_pitch_) {
  if (sensors_ != 18 && sensors_ != 22) cfg.fail("sensors", "expected 18 or 22");
  if (!(min_cos_pitch_ >= 0 && min_cos_pitch_ <= 1)) cfg.fail("min_cos_pitch", "expected 0..1");
  for (const JointInfo& j : model_->joints()) limits_[j.glove] = {j.min_rad, j.max_rad};
  links_.value().resize(static_cast<size_t>(model_->links()));
  physics::HandProxies& out = proxies_.value();
  const HandDimensions& d = model_->dimensions();
  out.left = d.side == devices::Hand::kLeft;
  out.length_m = d.length_m;
  out.breadth_m = d.breadth_m;
}

void Kinematics::evaluate(Context& ctx) {
  const auto& info = model_->joints();
  GloveSample& g = glove_next_;
  g = glove_;
  const int64_t stamp = glove_time_ns_.get();
  if (stamp >= 0 && (!glove_.seen || stamp != glove_.stamp_ns)) {  // a new sample
    const std::vector<double>& a = angles_rad_.get();
    if (static_cast<int>(a.size()) != sensors_)
      throw RunError("hand.kinematics '" + name() + "': angles_rad has " +
                     std::to_string(a.size()) + " values but `sensors` is " +
                     std::to_string(sensors_) + "; set sensors to the glove's count");
    const devices::JointAngles joints = map_glove(a, sensors_, mapping_, &limits_);
    for (int i = 0; i < HandModel::kJoints; ++i) g.q[i] = joints[info[i].glove];
    const double dt = glove_.seen ? (ctx.now() - glove_.seen_at).to_seconds() : 0;
    for (int i = 0; i < HandModel::kJoints; ++i)
      g.qdot[i] = dt > 0 ? (g.q[i] - glove_.q[i]) / dt : 0;
    g.seen = true;
    g.stamp_ns = stamp;
    g.seen_at = ctx.now();
  }
  devices::JointAngles& joints = joints_rad_.value();
  for (int i = 0; i < HandModel::kJoints; ++i) joints[info[i].glove] = g.q[i];
  // Simbody realises the tree only for a new glove sample (or after a restore): between
  // samples only the wrist moves, which the composition with X_WH below takes care of.
  if (!model_current_ || g.stamp_ns != glove_.stamp_ns || g.seen != glove_.seen) {
    model_->set_state(g.q, &g.qdot);
    model_current_ = true;
  }

  const devices::TrackerSample& s = tracker_.get();
  const devices::Pose X_TR{s.p_m, s.q};
  const devices::Pose X_WH = compose(compose(X_TW_, X_TR), inverse(X_HR_));
  wrist_.set(X_WH);
  palm_.set(compose(X_WH, model_->palm_frame()));
  std::vector<devices::Pose>& links = links_.value();
  for (int l = 0; l < model_->links(); ++l)
    links[static_cast<size_t>(l)] = compose(X_WH, model_->link_pose(l));
  HandVelocity next = velocity_;
  tracker_stamp_next_ = tracker_stamp_ns_;
  const bool tracked = s.sample_time_ns >= 0;
  if (tracked && s.sample_time_ns != tracker_stamp_ns_) {  // a new sample
    next.update(ctx.now().ns, X_WH);
    tracker_stamp_next_ = s.sample_time_ns;
  }
  const HandVelocity::Twist& tw = next.twist();
  v_m_s_.set(tw.v_mps);
  w_rad_s_.set(tw.omega_radps);
  velocity_next_ = next;
  // Without a tracker sample the hand is nowhere: no proxy targets, so the contact solver
  // leaves the proxies where the scene put them.
  physics::HandProxies& out = proxies_.value();
  out.bodies.resize(tracked ? model_->proxies().size() : 0);
  if (!tracked) return;

  const Eigen::Quaterniond R_WH = quat(X_WH);
  const Eigen::Vector3d p_WH = vec(X_WH.p_m), w_hand = vec(tw.omega_radps);
  const auto& proxies = model_->proxies();
  for (size_t i = 0; i < proxies.size(); ++i) {
    const devices::Pose& X_HP = model_->proxy_pose(static_cast<int>(i));
    const devices::Pose X_WP = compose(X_WH, X_HP);
    const int link = proxies[i].link;
    const auto& lv = model_->link_velocity(link);  // {ω, v of the link origin}, in H
    const Eigen::Vector3d w_link(lv[0], lv[1], lv[2]), v_link(lv[3], lv[4], lv[5]);
    const Eigen::Vector3d r_H = vec(X_HP.p_m) - vec(model_->link_pose(link).p_m);
    const Eigen::Vector3d p_WP = vec(X_WP.p_m);
    physics::BodyState& b = out.bodies[i];
    b.p_m = X_WP.p_m;
    b.q = X_WP.q;
    b.w_rad_s = arr(w_hand + R_WH * w_link);
    b.v_m_s = arr(vec(tw.v_mps) + w_hand.cross(p_WP - p_WH) + R_WH * (v_link + w_link.cross(r_H)));
  }
}

void Kinematics::update(Context&) {
  glove_ = glove_next_;
  tracker_stamp_ns_ = tracker_stamp_next_;
  velocity_ = velocity_next_;
}

void Kinematics::save(ByteWriter& w) const {
  w.u8(glove_.seen ? 1 : 0);
  w.i64(glove_.stamp_ns);
  w.i64(glove_.seen_at.ns);
  w.i64(tracker_stamp_ns_);
  for (double q : glove_.q) w.f64(q);
  for (double q : glove_.qdot) w.f64(q);
  velocity_.save(w);
}

void Kinematics::load(ByteReader& r) {
  model_current_ = false;
  glove_.seen = r.u8() != 0;
  glove_.stamp_ns = r.i64();
  glove_.seen_at = Time{r.i64()};
  tracker_stamp_ns_ = r.i64();
  for (double& q : glove_.q) q = r.f64();
  for (double& q : glove_.qdot) q = r.f64();
  velocity_.load(r);
}

}  // namespace tactus::hand
