// The 22-DOF virtual hand: a kinematic tree of pin joints on Simbody, one joint per sensor of
// the 22-sensor CyberGlove, with capsule and box collision proxies.
//
// FRAMES (all right-handed, metres, radians)
//  - H, the hand's wrist frame (not the world W), is the model's base (Simbody's Ground). Its
//    origin is the wrist joint centre; the tracker receiver is mounted relative to it by
//    whoever places the hand.
//  - Every link frame follows the OpenXR XR_EXT_hand_tracking convention: its origin is the
//    joint at the base of its bone, -Z runs along the bone toward the fingertip, +Y comes out
//    of the back of the hand. With every joint at zero the hand is flat, all link axes equal
//    H's: fingers along -Z, back of the hand +Y, palm facing -Y. For the right hand +X points
//    from the thumb side to the little finger side (ulnar); the thumb is at -X.
//  - The left hand is the mirror image of the right through H's YZ plane: every position has
//    x -> -x, every joint axis a -> (a.x, -a.y, -a.z), every orientation R -> M R M with
//    M = diag(-1, 1, 1) (quaternion (w, x, y, z) -> (w, x, -y, -z)). The same joint angles
//    give mirrored poses, so a joint angle means the same anatomical motion on both hands.
//
// JOINTS (model order = the tree order; the first 22 entries of JointId)
//  Names are "<OpenXR joint at the base of the moved bone>_<motion>" ("index_proximal_flex" is
//  the index MCP, "index_intermediate_flex" the PIP, "thumb_metacarpal_rot" the thumb CMC).
//  Senses: flexion positive toward the palm (axis -X); abduction positive away from the middle
//  finger (index and thumb toward -X, ring and little toward +X, right hand); wrist pitch
//  positive in flexion, wrist yaw positive in radial deviation (toward the thumb); thumb
//  rotation positive toward opposition (the thumb swings under the palm, -Y); palm arch
//  positive cups the palm (the little metacarpal turns palmward, toward the thumb).
//  Two-DOF joints are two pins through the same point with a light intermediate body; the
//  first pin's axis is in the parent link frame, the second's in the intermediate frame, which
//  coincides with the parent link frame when the first angle is zero.
//
//   model joint               glove joint (devices::kGloveJointNames)   axis (right)  limits deg
//   0  wrist_pitch             20 wrist_pitch                            -X    [-70, 80]
//   1  wrist_yaw               21 wrist_yaw                              +Y    [-30, 20]
//   2  thumb_metacarpal_rot     0 thumb_roll   (CMC rotation)            +Z    [-20, 90]
//   3  thumb_metacarpal_abd     3 thumb_abd    (CMC abduction)           +Y    [-20, 60]
//   4  thumb_proximal_flex      1 thumb_mcp                              -X    [-10, 60]
//   5  thumb_distal_flex        2 thumb_ip                               -X    [-15, 80]
//   6  index_proximal_abd      10 middle_abd   (index-middle sensor)     +Y    [-20, 20]
//   7  index_proximal_flex      4 index_mcp                              -X    [-20, 90]
//   8  index_intermediate_flex  5 index_pip                              -X    [0, 110]
//   9  index_distal_flex        6 index_dip                              -X    [-10, 80]
//   10 middle_proximal_flex     7 middle_mcp                             -X    [-20, 90]
//   11 middle_intermediate_flex 8 middle_pip                             -X    [0, 110]
//   12 middle_distal_flex       9 middle_dip                             -X    [-10, 80]
//   13 ring_proximal_abd       14 ring_abd     (middle-ring sensor)      -Y    [-20, 20]
//   14 ring_proximal_flex      11 ring_mcp                               -X    [-20, 90]
//   15 ring_intermediate_flex  12 ring_pip                               -X    [0, 110]
//   16 ring_distal_flex        13 ring_dip                               -X    [-10, 80]
//   17 little_metacarpal_arch  19 palm_arch                              -Z    [0, 30]
//   18 little_proximal_abd     18 little_abd   (ring-little sensor)      -Y    [-20, 30]
//   19 little_proximal_flex    15 little_mcp                             -X    [-20, 90]
//   20 little_intermediate_flex 16 little_pip                            -X    [0, 110]
//   21 little_distal_flex      17 little_dip                             -X    [-10, 80]
//  The glove's abduction sensors are relative (between neighbouring fingers); turning them into
//  these absolute angles is joint_mapping's job. The middle finger is the abduction reference.
//  Limits: typical active ranges of motion of adult hands, rounded (MCP/PIP/DIP flexion 90/110/
//  80 deg, hyperextension 20/0/10; wrist 70 extension, 80 flexion, 30 ulnar, 20 radial; finger
//  spread +-20, little 30). The thumb rotation, thumb abduction and palm arch ranges are
//  engineering choices that cover the glove's calibrated span for this model's zero pose.
//
// DIMENSIONS (L = HandDimensions::length_m, wrist crease to middle fingertip; B = breadth_m,
//  across the MCP heads from the index to the little finger)
//  Bone lengths are fractions of L (kRatios below):
//  - Thumb metacarpal/proximal/distal 0.251/0.196/0.158 and middle metacarpal/intermediate/
//    distal 0.373/0.170/0.108: Buchholz, Armstrong & Goldstein (1992), "Anthropometric data
//    for describing the kinematics of the human hand", Ergonomics 35(3):261-273.
//  - Middle proximal 0.264 = 46.9 / 177.8, the MIT generic hand (shared/assets/hand) measured
//    joint to joint, divided by its hand length.
//  - Index, ring and little metacarpal, intermediate and distal: the middle finger's Buchholz
//    ratio times the MIT hand's bone over its middle-finger bone (metacarpals 60.8, 58.5, 41.8
//    over 62.7; intermediates 24.3, 26.6, 20.3 over 27.5; distals 11.6, 11.9, 11.9 over 12.2);
//    their proximal phalanges are MIT lengths over 177.8 (45.3, 42.9, 34.6 mm).
//  - Carpal offset kCarpal = 1 - (0.373 + 0.264 + 0.170 + 0.108) = 0.085: the finger
//    metacarpals start at z = -kCarpal L, so the flat middle fingertip lies at exactly z = -L.
//  Joint positions in the palm link (right hand; x is negated for the left):
//  - MCP of finger f (index, middle, ring, little) at (xf, 0, -(kCarpal + metacarpal_f) L) with
//    xf = (-1, 0, 1, 2) B/4: MCP centres B/4 apart, the middle finger on the wrist axis (the
//    third metacarpal is the hand's long axis) and the outer finger edges B/8 beyond the outer
//    centres, so the four fingers span B. The metacarpals are modelled parallel.
//  - Thumb CMC at (-0.30 B, -0.119 L, -0.208 L): the MIT hand's thumb-metacarpal joint relative
//    to its wrist (-25.1, -21.2, -37.0 mm; x over its 4-finger MCP span, y, z over 177.8).
//    At zero the thumb metacarpal lies in the palm plane splayed kThumbSplayRad = 30 deg from
//    -Z toward the thumb side (the MIT hand's thumb metacarpal projected on its palm plane
//    makes 31 deg). Thumb MCP and IP flexion axes are -X of the thumb links.
//  - Palm arch pin on the ring-little boundary at (1.5 B/4, 0, -kCarpal L), axis along the
//    metacarpals; the little metacarpal link has its origin there and the little MCP at
//    (B/8, 0, -metacarpal_little L) in it. The ring metacarpal stays rigid in the palm.
//
// PROXIES
//  One capsule per thumb bone (metacarpal, proximal, distal) and per finger phalanx (15), and one
//  box for the palm (names = link names). A capsule's axis is its link's Z; its segment runs
//  from the link origin to the next joint (half length = bone / 2), and for distal bones it ends
//  one radius short of the tip so the rounded end is the fingertip (half length = (bone - r) / 2).
//  Radii as fractions of B: thumb 0.13/0.12/0.11, finger proximal/intermediate/distal
//  0.115/0.105/0.095, little finger x0.85 (at B = 85 mm: finger widths 19.6/17.9/16.2 mm,
//  narrower than the 21.25 mm MCP spacing so flat neighbours do not overlap). The palm box spans
//  x over B (-1.5 .. 2.5 B/4), y +-0.15 B (25.5 mm thick at B = 85 mm), z from the wrist centre
//  (0) to the mean MCP depth of the four fingers; it covers the little metacarpal too, which has
//  no capsule. Size: capsule {radius, half length, 0}; box {half x, half y, half z}.
//  Regions follow devices::kActuatorNames: 0 thumb, 1 index, 2 middle, 3 ring, 4 little, 5 palm.
//
// MASSES (the bodies are driven kinematically; masses only keep Simbody's model well posed)
//  Each bone is a solid cylinder of its capsule's radius and the bone length, the palm a solid
//  box of the proxy's size, density 1100 kg/m^3 (soft tissue and bone); the intermediate bodies
//  of two-DOF joints are 1 g spheres of radius 5 mm.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "components/devices/calibration.h"
#include "components/devices/types.h"

namespace tactus::hand {

struct HandDimensions {
  double length_m = 0.19;    // L: wrist crease to middle fingertip
  double breadth_m = 0.085;  // B: across the MCP heads, index to little
  devices::Hand side = devices::Hand::kRight;
};

// Bone lengths as fractions of hand length (sources above), per finger thumb..little:
// {metacarpal, proximal, intermediate, distal}; the thumb has no intermediate (0).
struct BoneRatios {
  double metacarpal, proximal, intermediate, distal;
};
inline constexpr std::array<BoneRatios, 5> kRatios = {{
    {0.251, 0.196, 0.0, 0.158},
    {0.373 * 60.8 / 62.7, 45.3 / 177.8, 0.170 * 24.3 / 27.5, 0.108 * 11.6 / 12.2},
    {0.373, 46.9 / 177.8, 0.170, 0.108},
    {0.373 * 58.5 / 62.7, 42.9 / 177.8, 0.170 * 26.6 / 27.5, 0.108 * 11.9 / 12.2},
    {0.373 * 41.8 / 62.7, 34.6 / 177.8, 0.170 * 20.3 / 27.5, 0.108 * 11.9 / 12.2},
}};
inline constexpr double kCarpal = 1.0 - (0.373 + 46.9 / 177.8 + 0.170 + 0.108);
inline constexpr double kThumbSplayRad = 30.0 * 3.14159265358979323846 / 180.0;

enum JointId : int {
  kWristPitch,
  kWristYaw,
  kThumbMetacarpalRot,
  kThumbMetacarpalAbd,
  kThumbProximalFlex,
  kThumbDistalFlex,
  kIndexProximalAbd,
  kIndexProximalFlex,
  kIndexIntermediateFlex,
  kIndexDistalFlex,
  kMiddleProximalFlex,
  kMiddleIntermediateFlex,
  kMiddleDistalFlex,
  kRingProximalAbd,
  kRingProximalFlex,
  kRingIntermediateFlex,
  kRingDistalFlex,
  kLittleMetacarpalArch,
  kLittleProximalAbd,
  kLittleProximalFlex,
  kLittleIntermediateFlex,
  kLittleDistalFlex,
};

// The 17 bones, each a link with a pose and velocity.
enum LinkId : int {
  kPalm,
  kThumbMetacarpal,
  kThumbProximal,
  kThumbDistal,
  kIndexProximal,
  kIndexIntermediate,
  kIndexDistal,
  kMiddleProximal,
  kMiddleIntermediate,
  kMiddleDistal,
  kRingProximal,
  kRingIntermediate,
  kRingDistal,
  kLittleMetacarpal,
  kLittleProximal,
  kLittleIntermediate,
  kLittleDistal,
  kLinkCount,
};

struct JointInfo {
  std::string_view name;
  int glove = 0;                   // index into devices::kGloveJointNames
  int link = 0;                    // the nearest link this joint moves (LinkId)
  std::array<double, 3> axis{};    // unit, in the frame of the body it is mounted on
  std::array<double, 3> origin{};  // joint centre in that frame (m)
  double min_rad = 0, max_rad = 0;
};

class HandModel {
 public:
  static constexpr int kJoints = 22;
  static constexpr int kFingers = 5;  // thumb, index, middle, ring, little

  struct Proxy {
    enum Shape { kCapsule, kBox };
    std::string name;
    int link = 0;
    int region = 0;  // devices::kActuatorNames order
    Shape shape = kCapsule;
    std::array<double, 3> size{};  // capsule {radius, half length, 0}; box half extents
    devices::Pose X_link_proxy;    // the proxy's centre and axes in its link (capsule axis Z)
  };

  explicit HandModel(const HandDimensions& d = {});
  ~HandModel();
  HandModel(const HandModel&) = delete;
  HandModel& operator=(const HandModel&) = delete;

  const HandDimensions& dimensions() const { return dims_; }
  const std::array<JointInfo, kJoints>& joints() const { return joints_; }

  // Joint angles (rad, model order) and optionally rates (rad/s; null means at rest). Realises
  // Simbody's position and velocity stages and refreshes every pose, velocity and proxy pose.
  // Angles are not clamped to the limits. No allocation.
  void set_state(const std::array<double, kJoints>& q,
                 const std::array<double, kJoints>* qdot = nullptr);

  int links() const { return kLinkCount; }
  const std::string& link_name(int link) const { return link_names_[link]; }
  // Pose of a link frame in H.
  const devices::Pose& link_pose(int link) const { return link_poses_[link]; }
  // {angular velocity, linear velocity of the link origin}, both in H (rad/s, m/s).
  const std::array<double, 6>& link_velocity(int link) const { return link_velocities_[link]; }
  // The palm frame in H: the centre of the palm box, with the palm link's axes.
  devices::Pose palm_frame() const { return proxy_poses_[palm_proxy_]; }

  const std::vector<Proxy>& proxies() const { return proxies_; }
  const devices::Pose& proxy_pose(int i) const { return proxy_poses_[i]; }  // in H
  // Fingertip position in H (finger 0 thumb .. 4 little): the distal bone's far end.
  const std::array<double, 3>& fingertip(int finger) const { return tips_[finger]; }
  // Length of a link's bone (m); for the palm, the middle finger's carpal plus metacarpal.
  double link_length(int link) const { return link_lengths_[link]; }

 private:
  struct Sim;
  void refresh();

  HandDimensions dims_;
  std::array<JointInfo, kJoints> joints_{};
  std::array<std::string, kLinkCount> link_names_;
  std::array<double, kLinkCount> link_lengths_{};
  std::vector<Proxy> proxies_;
  int palm_proxy_ = 0;
  std::array<devices::Pose, kLinkCount> link_poses_{};
  std::array<std::array<double, 6>, kLinkCount> link_velocities_{};
  std::vector<devices::Pose> proxy_poses_;
  std::array<std::array<double, 3>, kFingers> tips_{};
  std::unique_ptr<Sim> sim_;
};

}  // namespace tactus::hand
