// The 22-DOF hand: forward kinematics against poses computed here from the documented
// dimensions (hand_model.h's DIMENSIONS block, retyped, not read from the code under test),
// mirroring, Simbody velocities against finite differences, proxies and joint limits.
#include "components/hand/hand_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

namespace tactus::hand {
namespace {

using V3 = std::array<double, 3>;
using M3 = std::array<V3, 3>;  // rows

constexpr double kPi = 3.14159265358979323846;
// Positions are sums of a few products of lengths below 0.2 m: rounding stays near 1e-16 m.
constexpr double kTolM = 1e-12;
constexpr double kTolRot = 1e-12;  // rotation matrix entries

// The documented dimensions, retyped: L, B, bone ratios (metacarpal, proximal, intermediate,
// distal) thumb..little, the carpal offset, the thumb CMC and splay.
constexpr double L = 0.19, B = 0.085;
const double kBones[5][4] = {
    {0.251, 0.196, 0.0, 0.158},
    {0.373 * 60.8 / 62.7, 45.3 / 177.8, 0.170 * 24.3 / 27.5, 0.108 * 11.6 / 12.2},
    {0.373, 46.9 / 177.8, 0.170, 0.108},
    {0.373 * 58.5 / 62.7, 42.9 / 177.8, 0.170 * 26.6 / 27.5, 0.108 * 11.9 / 12.2},
    {0.373 * 41.8 / 62.7, 34.6 / 177.8, 0.170 * 20.3 / 27.5, 0.108 * 11.9 / 12.2}};
const double kC = 1.0 - (0.373 + 46.9 / 177.8 + 0.170 + 0.108);
const V3 kThumbCmc = {-0.30 * B, -0.119 * L, -0.208 * L};
const double kSplay = 30.0 * kPi / 180.0;
const double kFingerX[5] = {0, -B / 4, 0, B / 4, B / 2};

V3 add(V3 a, V3 b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
V3 sub(V3 a, V3 b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
V3 scale(V3 a, double s) {
  return {a[0] * s, a[1] * s, a[2] * s};
}
V3 mul(const M3& R, V3 v) {
  V3 r{};
  for (int i = 0; i < 3; ++i) r[i] = R[i][0] * v[0] + R[i][1] * v[1] + R[i][2] * v[2];
  return r;
}
M3 mul(const M3& A, const M3& Bm) {
  M3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) r[i][j] += A[i][k] * Bm[k][j];
  return r;
}
M3 transpose(const M3& A) {
  M3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = A[j][i];
  return r;
}
M3 rot_x(double a) {
  return {{{1, 0, 0}, {0, std::cos(a), -std::sin(a)}, {0, std::sin(a), std::cos(a)}}};
}
M3 rot_y(double a) {
  return {{{std::cos(a), 0, std::sin(a)}, {0, 1, 0}, {-std::sin(a), 0, std::cos(a)}}};
}
M3 matrix(const devices::Pose& p) {
  const double w = p.q[0], x = p.q[1], y = p.q[2], z = p.q[3];
  return {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
           {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
           {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
}

void expect_near(V3 a, V3 b, double tol, const std::string& what) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], tol) << what << " [" << i << "]";
}
void expect_near(const M3& a, const M3& b, double tol, const std::string& what) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(a[i][j], b[i][j], tol) << what << " (" << i << j << ")";
}

V3 mcp(int f) {
  return {kFingerX[f], 0, -(kC + kBones[f][0]) * L};
}
double finger_length(int f) {
  return (kBones[f][1] + kBones[f][2] + kBones[f][3]) * L;
}

// A posture with every joint moved, within the limits.
std::array<double, 22> posture() {
  std::array<double, 22> q{};
  for (int i = 0; i < 22; ++i) q[i] = 0.05 + 0.03 * i;
  q[kWristYaw] = -0.2;
  q[kIndexProximalAbd] = 0.15;
  q[kLittleMetacarpalArch] = 0.3;
  return q;
}

TEST(HandModelTest, ZeroPoseIsFlat) {
  HandModel hand;
  hand.set_state({});
  for (int f = 1; f < 5; ++f) {
    expect_near(hand.fingertip(f), add(mcp(f), {0, 0, -finger_length(f)}), kTolM,
                "tip " + std::to_string(f));
  }
  EXPECT_NEAR(hand.fingertip(2)[2], -L, kTolM);  // the middle tip defines hand length
  const V3 thumb_dir = {-std::sin(kSplay), 0, -std::cos(kSplay)};
  const double thumb_len = (kBones[0][0] + kBones[0][1] + kBones[0][3]) * L;
  expect_near(hand.fingertip(0), add(kThumbCmc, scale(thumb_dir, thumb_len)), kTolM, "thumb");
  // Link origins: MCPs, PIPs, DIPs; orientations: identity except the thumb's splay.
  expect_near(hand.link_pose(kIndexProximal).p_m, mcp(1), kTolM, "index MCP");
  expect_near(hand.link_pose(kRingDistal).p_m,
              add(mcp(3), {0, 0, -(kBones[3][1] + kBones[3][2]) * L}), kTolM, "ring DIP");
  expect_near(hand.link_pose(kThumbProximal).p_m,
              add(kThumbCmc, scale(thumb_dir, kBones[0][0] * L)), kTolM, "thumb MCP");
  for (int l = 0; l < hand.links(); ++l) {
    const bool thumb = l >= kThumbMetacarpal && l <= kThumbDistal;
    expect_near(matrix(hand.link_pose(l)), thumb ? rot_y(kSplay) : rot_x(0), kTolRot,
                hand.link_name(l));
  }
  const double hz = (kC + (kBones[1][0] + kBones[2][0] + kBones[3][0] + kBones[4][0]) / 4) * L / 2;
  expect_near(hand.palm_frame().p_m, {B / 8, 0, -hz}, kTolM, "palm centre");
}

TEST(HandModelTest, IndexMcpFlexedNinetyPointsAlongPalmNormal) {
  HandModel hand;
  std::array<double, 22> q{};
  q[kIndexProximalFlex] = kPi / 2;
  hand.set_state(q);
  // Flexion turns the finger toward the palm: -Y, the palm normal on the palm side.
  expect_near(hand.fingertip(1), add(mcp(1), {0, -finger_length(1), 0}), kTolM, "index tip");
  expect_near(hand.fingertip(2), add(mcp(2), {0, 0, -finger_length(2)}), kTolM, "middle tip");
  expect_near(matrix(hand.link_pose(kIndexDistal)), rot_x(-kPi / 2), kTolRot, "index distal");
}

TEST(HandModelTest, PipOnlyFlex) {
  HandModel hand;
  std::array<double, 22> q{};
  const double a = 0.7;
  q[kMiddleIntermediateFlex] = a;
  hand.set_state(q);
  const V3 pip = add(mcp(2), {0, 0, -kBones[2][1] * L});
  const double rest = (kBones[2][2] + kBones[2][3]) * L;
  expect_near(hand.link_pose(kMiddleIntermediate).p_m, pip, kTolM, "PIP");
  expect_near(hand.fingertip(2), add(pip, {0, -rest * std::sin(a), -rest * std::cos(a)}), kTolM,
              "middle tip");
  expect_near(matrix(hand.link_pose(kMiddleProximal)), rot_x(0), kTolRot, "proximal unmoved");
}

TEST(HandModelTest, WristPitchRotatesEverythingRigidly) {
  HandModel hand;
  std::array<double, 22> q = posture();
  q[kWristPitch] = 0;
  hand.set_state(q);
  std::vector<devices::Pose> before(hand.links());
  for (int l = 0; l < hand.links(); ++l) before[l] = hand.link_pose(l);
  std::array<V3, 5> tips;
  for (int f = 0; f < 5; ++f) tips[f] = hand.fingertip(f);
  const double a = 0.6;
  q[kWristPitch] = a;
  hand.set_state(q);
  const M3 R = rot_x(-a);  // flexion: about -X through the wrist centre
  for (int l = 0; l < hand.links(); ++l) {
    expect_near(hand.link_pose(l).p_m, mul(R, before[l].p_m), kTolM, hand.link_name(l));
    expect_near(matrix(hand.link_pose(l)), mul(R, matrix(before[l])), kTolRot, hand.link_name(l));
  }
  for (int f = 0; f < 5; ++f) expect_near(hand.fingertip(f), mul(R, tips[f]), kTolM, "tip");
  EXPECT_LT(hand.fingertip(2)[1], tips[2][1]);  // flexion moves the fingers palmward
}

TEST(HandModelTest, LeftHandIsTheMirrorImage) {
  HandModel right;
  HandModel left({L, B, devices::Hand::kLeft});
  const std::array<double, 22> q = posture();
  right.set_state(q);
  left.set_state(q);
  const M3 M = {{{-1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  for (int l = 0; l < right.links(); ++l) {
    expect_near(left.link_pose(l).p_m, mul(M, right.link_pose(l).p_m), kTolM, right.link_name(l));
    expect_near(matrix(left.link_pose(l)), mul(M, mul(matrix(right.link_pose(l)), M)), kTolRot,
                right.link_name(l));
  }
  for (size_t i = 0; i < right.proxies().size(); ++i) {
    expect_near(left.proxy_pose(i).p_m, mul(M, right.proxy_pose(i).p_m), kTolM, "proxy");
  }
  for (int f = 0; f < 5; ++f) {
    expect_near(left.fingertip(f), mul(M, right.fingertip(f)), kTolM, "tip");
  }
  EXPECT_GT(left.fingertip(0)[0], 0);  // the left thumb is on +X
  EXPECT_LT(right.fingertip(0)[0], 0);
}

// Central differences with h = 1e-6 rad: truncation ~h^2 * |q'''| (~1e-12) and rounding
// ~1e-16 m / 1e-6 s (~1e-10), so 1e-7 (m/s, rad/s) is a safe bound for rates of order 1.
TEST(HandModelTest, LinkVelocityMatchesFiniteDifference) {
  HandModel hand;
  const std::array<double, 22> q = posture();
  std::array<double, 22> qdot{};
  for (int i = 0; i < 22; ++i) qdot[i] = 0.8 - 0.07 * i;
  const double h = 1e-6, tol = 1e-7;
  auto shifted = [&](double t) {
    std::array<double, 22> r{};
    for (int i = 0; i < 22; ++i) r[i] = q[i] + t * qdot[i];
    return r;
  };
  HandModel plus, minus;
  plus.set_state(shifted(h));
  minus.set_state(shifted(-h));
  hand.set_state(q, &qdot);
  for (int l = 0; l < hand.links(); ++l) {
    const auto& v = hand.link_velocity(l);
    const V3 dp = scale(sub(plus.link_pose(l).p_m, minus.link_pose(l).p_m), 1 / (2 * h));
    expect_near({v[3], v[4], v[5]}, dp, tol, "linear " + hand.link_name(l));
    // dR/dt R^T = [w]x.
    const M3 Rp = matrix(plus.link_pose(l)), Rm = matrix(minus.link_pose(l));
    M3 dR{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) dR[i][j] = (Rp[i][j] - Rm[i][j]) / (2 * h);
    const M3 W = mul(dR, transpose(matrix(hand.link_pose(l))));
    const V3 w = {(W[2][1] - W[1][2]) / 2, (W[0][2] - W[2][0]) / 2, (W[1][0] - W[0][1]) / 2};
    expect_near({v[0], v[1], v[2]}, w, tol, "angular " + hand.link_name(l));
  }
  hand.set_state(q);  // no rates: at rest
  for (int l = 0; l < hand.links(); ++l) {
    for (double c : hand.link_velocity(l)) EXPECT_EQ(c, 0.0);
  }
}

TEST(HandModelTest, ProxiesFitTheirLinks) {
  HandModel hand;
  const auto& proxies = hand.proxies();
  ASSERT_EQ(proxies.size(), 16u);  // palm box, 3 thumb capsules, 12 finger capsules
  const std::array<std::string, 5> fingers = {"thumb", "index", "middle", "ring", "little"};
  int boxes = 0;
  std::set<int> capsule_links;
  for (const auto& p : proxies) {
    if (p.shape == HandModel::Proxy::kBox) {
      ++boxes;
      EXPECT_EQ(p.link, kPalm);
      EXPECT_EQ(p.region, 5);
      continue;
    }
    EXPECT_EQ(p.name, hand.link_name(p.link));
    capsule_links.insert(p.link);
    EXPECT_EQ(p.name.rfind(fingers[p.region] + "_", 0), 0u) << p.name;
    // Bone lengths from the documented ratios (0 metacarpal .. 3 distal).
    const int f = p.region;
    const std::string bone = p.name.substr(fingers[f].size() + 1);
    const int b = bone == "metacarpal"     ? 0
                  : bone == "proximal"     ? 1
                  : bone == "intermediate" ? 2
                                           : 3;
    const double len = kBones[f][b] * L, r = p.size[0];
    const double covered = 2 * p.size[1] + (b == 3 ? r : 0.0);  // distal: the cap ends at the tip
    EXPECT_NEAR(covered, len, kTolM) << p.name;
    EXPECT_GT(r, 0.05 * B) << p.name;
    // Flat neighbouring fingers (B/4 apart) do not overlap; the thumb is thicker.
    EXPECT_LT(r, f == 0 ? 0.15 * B : B / 8) << p.name;
    expect_near(p.X_link_proxy.p_m, {0, 0, -p.size[1]}, kTolM, p.name);
  }
  EXPECT_EQ(boxes, 1);
  EXPECT_EQ(capsule_links.size(), 15u);
  EXPECT_EQ(capsule_links.count(kLittleMetacarpal), 0u);

  // Posed: a non-distal capsule's segment runs from its joint to the next link's origin.
  hand.set_state(posture());
  for (size_t i = 0; i < proxies.size(); ++i) {
    const auto& p = proxies[i];
    if (p.shape != HandModel::Proxy::kCapsule || p.name.find("distal") != std::string::npos) {
      continue;
    }
    const devices::Pose& X = hand.proxy_pose(static_cast<int>(i));
    const V3 axis = mul(matrix(X), V3{0, 0, -1});
    expect_near(sub(X.p_m, scale(axis, p.size[1])), hand.link_pose(p.link).p_m, kTolM, p.name);
    expect_near(add(X.p_m, scale(axis, p.size[1])), hand.link_pose(p.link + 1).p_m, kTolM, p.name);
  }
  // The distal capsule's far cap ends at the fingertip.
  for (size_t i = 0; i < proxies.size(); ++i) {
    const auto& p = proxies[i];
    if (p.name.find("distal") == std::string::npos) continue;
    const devices::Pose& X = hand.proxy_pose(static_cast<int>(i));
    const V3 end = add(X.p_m, scale(mul(matrix(X), V3{0, 0, -1}), p.size[1] + p.size[0]));
    expect_near(end, hand.fingertip(p.region), kTolM, p.name);
  }
}

TEST(HandModelTest, JointTableAndLimits) {
  HandModel hand;
  const auto& joints = hand.joints();
  std::set<int> glove;
  std::set<std::string_view> names;
  // Model joint -> glove sensor name, as documented.
  const std::array<std::string_view, 22> expected_glove = {
      "wrist_pitch", "wrist_yaw",  "thumb_roll", "thumb_abd", "thumb_mcp",  "thumb_ip",
      "middle_abd",  "index_mcp",  "index_pip",  "index_dip", "middle_mcp", "middle_pip",
      "middle_dip",  "ring_abd",   "ring_mcp",   "ring_pip",  "ring_dip",   "palm_arch",
      "little_abd",  "little_mcp", "little_pip", "little_dip"};
  for (int i = 0; i < HandModel::kJoints; ++i) {
    const JointInfo& j = joints[i];
    glove.insert(j.glove);
    names.insert(j.name);
    ASSERT_GE(j.glove, 0);
    ASSERT_LT(j.glove, devices::kHandJoints);
    EXPECT_EQ(devices::kGloveJointNames[j.glove], expected_glove[i]) << j.name;
    EXPECT_NEAR(std::hypot(j.axis[0], j.axis[1], j.axis[2]), 1.0, 1e-15) << j.name;
    EXPECT_LE(j.min_rad, 0.0) << j.name;  // zero (the flat hand) is inside every range
    EXPECT_GT(j.max_rad, 0.0) << j.name;
    const double span = j.max_rad - j.min_rad;
    EXPECT_GT(span, 20 * kPi / 180) << j.name;
    EXPECT_LT(span, kPi) << j.name;
    if (j.name.ends_with("_flex")) {
      EXPECT_GE(j.max_rad, 60 * kPi / 180) << j.name;
      EXPECT_GE(j.min_rad, -20 * kPi / 180) << j.name;
    }
  }
  EXPECT_EQ(glove.size(), 22u);  // one to one
  EXPECT_EQ(names.size(), 22u);
  EXPECT_EQ(joints[kIndexIntermediateFlex].name, "index_intermediate_flex");
  EXPECT_EQ(joints[kIndexIntermediateFlex].link, kIndexIntermediate);
  EXPECT_EQ(joints[kIndexProximalAbd].link, kIndexProximal);
}

}  // namespace
}  // namespace tactus::hand
