#include "components/hand/hand_model.h"

// Simbody 3.7's index types (SimTK_DEFINE_UNIQUE_INDEX_TYPE) compare with one another only
// through member operator==(int) and a conversion to int, which C++20's reversed candidates make
// ambiguous (GCC 12: "ambiguous overload for operator=="). An exact-match comparison, declared
// before the headers and found by argument-dependent lookup, settles it.
namespace SimTK {
template <class T>
requires requires(const T& t) {
  t.isValidExtended();
}
bool operator==(const T& a, const T& b) {
  return static_cast<int>(a) == static_cast<int>(b);
}
}  // namespace SimTK

// Debian's Simbody 3.7 libraries are built without NDEBUG, and SimTKcommon's CacheEntryInfo has
// debug-only members: headers read under NDEBUG (our Release builds) disagree with the library
// on its layout and corrupt the heap in realizeTopology. Read them as the library was built.
#pragma push_macro("NDEBUG")
#undef NDEBUG
#include <SimTKcommon.h>
#include <simbody/internal/Body.h>
#include <simbody/internal/MobilizedBody_Pin.h>
#include <simbody/internal/MultibodySystem.h>
#include <simbody/internal/SimbodyMatterSubsystem.h>
#pragma pop_macro("NDEBUG")

namespace tactus::hand {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDensity = 1100.0;  // kg/m^3
constexpr double kSpacerMass = 1e-3;
constexpr double kSpacerRadius = 5e-3;

constexpr double deg(double d) {
  return d * kPi / 180.0;
}

// One pin joint of the right hand, before scaling: `parent` is a joint index whose child body
// carries this joint (-1: the wrist frame), `origin` the joint centre in the parent body frame,
// `child_link` the link this joint's child body is (-1: an intermediate body of a two-DOF
// joint), `splay` a fixed rotation about +Y of the child at zero angle.
struct PinSpec {
  std::string_view name;
  int glove;
  int parent;
  std::array<double, 3> origin;
  std::array<double, 3> axis;
  double min_deg, max_deg;
  int child_link;
  double splay = 0;
};

constexpr std::array<std::string_view, kLinkCount> kLinkNames = {"palm",
                                                                 "thumb_metacarpal",
                                                                 "thumb_proximal",
                                                                 "thumb_distal",
                                                                 "index_proximal",
                                                                 "index_intermediate",
                                                                 "index_distal",
                                                                 "middle_proximal",
                                                                 "middle_intermediate",
                                                                 "middle_distal",
                                                                 "ring_proximal",
                                                                 "ring_intermediate",
                                                                 "ring_distal",
                                                                 "little_metacarpal",
                                                                 "little_proximal",
                                                                 "little_intermediate",
                                                                 "little_distal"};

// Finger (0 thumb .. 4 little) and bone (0 metacarpal .. 3 distal) of each link; the palm is -1.
constexpr std::array<std::array<int, 2>, kLinkCount> kLinkBone = {{{-1, -1},
                                                                   {0, 0},
                                                                   {0, 1},
                                                                   {0, 3},
                                                                   {1, 1},
                                                                   {1, 2},
                                                                   {1, 3},
                                                                   {2, 1},
                                                                   {2, 2},
                                                                   {2, 3},
                                                                   {3, 1},
                                                                   {3, 2},
                                                                   {3, 3},
                                                                   {4, 0},
                                                                   {4, 1},
                                                                   {4, 2},
                                                                   {4, 3}}};
constexpr std::array<int, HandModel::kFingers> kDistalLink = {
    kThumbDistal, kIndexDistal, kMiddleDistal, kRingDistal, kLittleDistal};

double bone(int finger, int which) {
  const BoneRatios& r = kRatios[finger];
  const double v[4] = {r.metacarpal, r.proximal, r.intermediate, r.distal};
  return v[which];
}

// The right hand's joints, with lengths in units of L (z, thumb y) and B (x, thumb x).
std::array<PinSpec, HandModel::kJoints> pin_specs(double L, double B) {
  const double s = B / 4;
  auto mcp_z = [&](int f) { return -(kCarpal + kRatios[f].metacarpal) * L; };
  const std::array<double, 3> X{-1, 0, 0}, Y{0, 1, 0}, nY{0, -1, 0}, Z{0, 0, 1}, nZ{0, 0, -1};
  const std::array<double, 3> O{0, 0, 0};
  auto along = [&](int f, int b) { return std::array<double, 3>{0, 0, -bone(f, b) * L}; };
  return {{
      {"wrist_pitch", 20, -1, O, X, -70, 80, -1},
      {"wrist_yaw", 21, kWristPitch, O, Y, -30, 20, kPalm},
      {"thumb_metacarpal_rot", 0, kWristYaw, {-0.30 * B, -0.119 * L, -0.208 * L}, Z, -20, 90, -1},
      {"thumb_metacarpal_abd", 3, kThumbMetacarpalRot, O, Y, -20, 60, kThumbMetacarpal,
       kThumbSplayRad},
      {"thumb_proximal_flex", 1, kThumbMetacarpalAbd, along(0, 0), X, -10, 60, kThumbProximal},
      {"thumb_distal_flex", 2, kThumbProximalFlex, along(0, 1), X, -15, 80, kThumbDistal},
      {"index_proximal_abd", 10, kWristYaw, {-s, 0, mcp_z(1)}, Y, -20, 20, -1},
      {"index_proximal_flex", 4, kIndexProximalAbd, O, X, -20, 90, kIndexProximal},
      {"index_intermediate_flex", 5, kIndexProximalFlex, along(1, 1), X, 0, 110,
       kIndexIntermediate},
      {"index_distal_flex", 6, kIndexIntermediateFlex, along(1, 2), X, -10, 80, kIndexDistal},
      {"middle_proximal_flex", 7, kWristYaw, {0, 0, mcp_z(2)}, X, -20, 90, kMiddleProximal},
      {"middle_intermediate_flex", 8, kMiddleProximalFlex, along(2, 1), X, 0, 110,
       kMiddleIntermediate},
      {"middle_distal_flex", 9, kMiddleIntermediateFlex, along(2, 2), X, -10, 80, kMiddleDistal},
      {"ring_proximal_abd", 14, kWristYaw, {s, 0, mcp_z(3)}, nY, -20, 20, -1},
      {"ring_proximal_flex", 11, kRingProximalAbd, O, X, -20, 90, kRingProximal},
      {"ring_intermediate_flex", 12, kRingProximalFlex, along(3, 1), X, 0, 110, kRingIntermediate},
      {"ring_distal_flex", 13, kRingIntermediateFlex, along(3, 2), X, -10, 80, kRingDistal},
      {"little_metacarpal_arch",
       19,
       kWristYaw,
       {1.5 * s, 0, -kCarpal * L},
       nZ,
       0,
       30,
       kLittleMetacarpal},
      {"little_proximal_abd",
       18,
       kLittleMetacarpalArch,
       {0.5 * s, 0, -kRatios[4].metacarpal * L},
       nY,
       -20,
       30,
       -1},
      {"little_proximal_flex", 15, kLittleProximalAbd, O, X, -20, 90, kLittleProximal},
      {"little_intermediate_flex", 16, kLittleProximalFlex, along(4, 1), X, 0, 110,
       kLittleIntermediate},
      {"little_distal_flex", 17, kLittleIntermediateFlex, along(4, 2), X, -10, 80, kLittleDistal},
  }};
}

// Capsule radius of a link's bone, in units of B.
double radius_ratio(int finger, int b) {
  if (finger == 0) return std::array<double, 4>{0.13, 0.12, 0.0, 0.11}[b];
  const double r = std::array<double, 4>{0.0, 0.115, 0.105, 0.095}[b];
  return finger == 4 ? 0.85 * r : r;
}

SimTK::Vec3 vec(const std::array<double, 3>& a) {
  return {a[0], a[1], a[2]};
}

devices::Pose to_pose(const SimTK::Transform& X) {
  const SimTK::Quaternion q = X.R().convertRotationToQuaternion();
  return {{X.p()[0], X.p()[1], X.p()[2]}, {q[0], q[1], q[2], q[3]}};
}

}  // namespace

struct HandModel::Sim {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::State state;
  std::array<SimTK::MobilizedBodyIndex, kJoints> mobod;
  std::array<SimTK::QIndex, kJoints> qi;
  std::array<SimTK::UIndex, kJoints> ui;
  std::array<int, kLinkCount> link_body{};  // the joint whose child body is the link
};

HandModel::HandModel(const HandDimensions& d) : dims_(d), sim_(std::make_unique<Sim>()) {
  const double L = d.length_m, B = d.breadth_m;
  const double m = d.side == devices::Hand::kRight ? 1.0 : -1.0;
  // Mirroring: positions x -> -x, axes (pseudovectors) keep x and flip y and z.
  auto mirror_p = [&](std::array<double, 3> p) {
    return std::array<double, 3>{m * p[0], p[1], p[2]};
  };
  auto mirror_a = [&](std::array<double, 3> a) {
    return std::array<double, 3>{a[0], m * a[1], m * a[2]};
  };
  for (int l = 0; l < kLinkCount; ++l) {
    link_names_[l] = std::string(kLinkNames[l]);
    const auto [f, b] = kLinkBone[l];
    link_lengths_[l] = f < 0 ? (kCarpal + kRatios[2].metacarpal) * L : bone(f, b) * L;
  }

  // Proxies: the palm box, then a capsule per bone link except the little metacarpal.
  std::array<double, kLinkCount> link_radius{};
  {
    const double mcp_mean = (kRatios[1].metacarpal + kRatios[2].metacarpal + kRatios[3].metacarpal +
                             kRatios[4].metacarpal) /
                            4;
    const double hz = (kCarpal + mcp_mean) * L / 2;
    Proxy box{"palm", kPalm, 5, Proxy::kBox, {B / 2, 0.15 * B, hz}, {}};
    box.X_link_proxy.p_m = mirror_p({B / 8, 0, -hz});
    palm_proxy_ = 0;
    proxies_.push_back(box);
  }
  for (int l = 1; l < kLinkCount; ++l) {
    if (l == kLittleMetacarpal) continue;
    const auto [f, b] = kLinkBone[l];
    const double r = radius_ratio(f, b) * B, len = link_lengths_[l];
    link_radius[l] = r;
    const double half = b == 3 ? (len - r) / 2 : len / 2;
    Proxy c{link_names_[l], l, f, Proxy::kCapsule, {r, half, 0}, {}};
    c.X_link_proxy.p_m = {0, 0, -half};
    proxies_.push_back(c);
  }
  proxy_poses_.resize(proxies_.size());

  // The Simbody tree: joint i's child body is body i.
  Sim& sim = *sim_;
  const std::array<PinSpec, kJoints> specs = pin_specs(L, B);
  for (int i = 0; i < kJoints; ++i) {
    const PinSpec& p = specs[i];
    const std::array<double, 3> axis = mirror_a(p.axis), origin = mirror_p(p.origin);
    JointInfo& j = joints_[i];
    j.name = p.name;
    j.glove = p.glove;
    j.link = p.child_link >= 0 ? p.child_link : specs[i + 1].child_link;
    j.axis = axis;
    j.origin = origin;
    j.min_rad = deg(p.min_deg);
    j.max_rad = deg(p.max_deg);

    SimTK::MassProperties mass;
    const int l = p.child_link;
    if (l < 0) {
      mass = SimTK::MassProperties(kSpacerMass, SimTK::Vec3(0),
                                   SimTK::UnitInertia::sphere(kSpacerRadius));
    } else if (l == kPalm) {
      const auto& e = proxies_[palm_proxy_].size;
      const SimTK::Vec3 c = vec(proxies_[palm_proxy_].X_link_proxy.p_m);
      mass =
          SimTK::MassProperties(kDensity * 8 * e[0] * e[1] * e[2], c,
                                SimTK::UnitInertia::brick(e[0], e[1], e[2]).shiftFromCentroid(c));
    } else {
      // The little metacarpal has no capsule: give it the ring-little spacing as its radius.
      const double r = l == kLittleMetacarpal ? B / 8 : link_radius[l];
      const double len = link_lengths_[l];
      const SimTK::Vec3 c(0, 0, -len / 2);
      mass = SimTK::MassProperties(
          kDensity * kPi * r * r * len, c,
          SimTK::UnitInertia::cylinderAlongZ(r, len / 2).shiftFromCentroid(c));
    }
    // The pin turns about F's z = M's z. F: at the joint centre, z along the axis. M: chosen so
    // that at zero angle the child frame is the parent frame turned by the splay about +Y.
    const SimTK::Rotation R_PF(SimTK::UnitVec3(vec(axis)), SimTK::ZAxis);
    const SimTK::Rotation R_rest(m * p.splay, SimTK::YAxis);
    const SimTK::Transform X_PF(R_PF, vec(origin));
    const SimTK::Transform X_BM(~R_rest * R_PF, SimTK::Vec3(0));
    SimTK::MobilizedBody& parent =
        sim.matter.updMobilizedBody(p.parent < 0 ? SimTK::GroundIndex : sim.mobod[p.parent]);
    const SimTK::MobilizedBody::Pin pin(parent, X_PF, SimTK::Body::Rigid(mass), X_BM);
    sim.mobod[i] = pin.getMobilizedBodyIndex();
    if (l >= 0) sim.link_body[l] = i;
  }
  sim.system.realizeTopology();
  sim.state = sim.system.getDefaultState();
  sim.system.realizeModel(sim.state);
  for (int i = 0; i < kJoints; ++i) {
    const SimTK::MobilizedBody& b = sim.matter.getMobilizedBody(sim.mobod[i]);
    sim.qi[i] = b.getFirstQIndex(sim.state);
    sim.ui[i] = b.getFirstUIndex(sim.state);
  }
  set_state({});
}

HandModel::~HandModel() = default;

void HandModel::set_state(const std::array<double, kJoints>& q,
                          const std::array<double, kJoints>* qdot) {
  Sim& sim = *sim_;
  SimTK::Vector& Q = sim.state.updQ();
  for (int i = 0; i < kJoints; ++i) Q[sim.qi[i]] = q[i];
  SimTK::Vector& U = sim.state.updU();
  for (int i = 0; i < kJoints; ++i) U[sim.ui[i]] = qdot ? (*qdot)[i] : 0.0;
  sim.system.realize(sim.state, SimTK::Stage::Velocity);
  refresh();
}

void HandModel::refresh() {
  const Sim& sim = *sim_;
  std::array<SimTK::Transform, kLinkCount> X_WL;
  for (int l = 0; l < kLinkCount; ++l) {
    const SimTK::MobilizedBody& b = sim.matter.getMobilizedBody(sim.mobod[sim.link_body[l]]);
    X_WL[l] = b.getBodyTransform(sim.state);
    link_poses_[l] = to_pose(X_WL[l]);
    const SimTK::SpatialVec& V = b.getBodyVelocity(sim.state);
    link_velocities_[l] = {V[0][0], V[0][1], V[0][2], V[1][0], V[1][1], V[1][2]};
  }
  for (size_t i = 0; i < proxies_.size(); ++i) {
    const Proxy& p = proxies_[i];
    const SimTK::Transform& X = X_WL[p.link];
    const SimTK::Vec3 c = X.shiftFrameStationToBase(vec(p.X_link_proxy.p_m));
    // Proxy axes are the link's (X_link_proxy has no rotation).
    proxy_poses_[i] = {{c[0], c[1], c[2]}, link_poses_[p.link].q};
  }
  for (int f = 0; f < kFingers; ++f) {
    const int l = kDistalLink[f];
    const SimTK::Vec3 t = X_WL[l].shiftFrameStationToBase(SimTK::Vec3(0, 0, -link_lengths_[l]));
    tips_[f] = {t[0], t[1], t[2]};
  }
}

}  // namespace tactus::hand
