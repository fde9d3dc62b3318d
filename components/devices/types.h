// Port value types shared by every implementation of the device contracts (contracts.h).
//
// Frames: T is the tracker's transmitter frame (the FASTRAK's own axes: +X forward, away from
// the transmitter cable, +Z down). Joint and sensor orders follow the 22-sensor CyberGlove
// (see kGloveJointNames); an 18-sensor glove reports the subset kGlove18Sensors.
//
// Units: ports of the record types below have unit "" (docs/architecture.md); each field's unit
// is in its name — p_m in m, euler_rad in rad, age_ns and sample_time_ns in ns; q is a unit
// quaternion (1); counters, flags, states and the error letter have none. JointAngles are in rad
// and Amplitudes in 1 (0..1), which their ports say.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "components/geometry/spatial.h"

namespace tactus::devices {

// The hand's 22 glove-measured joints, in the 22-sensor CyberGlove's record order.
inline constexpr int kHandJoints = 22;
inline constexpr std::array<std::string_view, kHandJoints> kGloveJointNames = {
    "thumb_roll", "thumb_mcp",  "thumb_ip",    "thumb_abd",  "index_mcp",  "index_pip",
    "index_dip",  "middle_mcp", "middle_pip",  "middle_dip", "middle_abd", "ring_mcp",
    "ring_pip",   "ring_dip",   "ring_abd",    "little_mcp", "little_pip", "little_dip",
    "little_abd", "palm_arch",  "wrist_pitch", "wrist_yaw"};
// Which of the 22 joints an 18-sensor glove measures, in its record order (no DIP sensors).
inline constexpr std::array<int, 18> kGlove18Sensors = {0,  1,  2,  3,  4,  5,  7,  8,  10,
                                                        11, 12, 14, 15, 16, 18, 19, 20, 21};
// The CyberTouch's six actuators: one on the back of each finger, one in the palm.
inline constexpr int kActuators = 6;
inline constexpr std::array<std::string_view, kActuators> kActuatorNames = {
    "thumb", "index", "middle", "ring", "little", "palm"};

using tactus::Pose;  // devices.Pose: position and orientation of a frame in its parent frame

// What a device implementation reports about itself, every activation.
struct Health {
  static constexpr std::string_view type_name = "devices.Health";
  enum State : int32_t { kOk = 0, kStale = 1, kFault = 2, kAbsent = 3 };
  // kOk: a fresh sample; kStale: the last one held, within the timeout; kFault: none past
  // the timeout, or the device refused or went away (the policy holds, zeroes or stops).
  int32_t state = kOk;
  int64_t age_ns = 0;     // time since the delivered sample was taken
  uint64_t samples = 0;   // samples delivered so far
  uint64_t corrupt = 0;   // records rejected by the parser (never delivered)
  uint64_t resyncs = 0;   // bytes skipped to find the next record header
  uint64_t timeouts = 0;  // activations that found no fresh sample within the timeout
  template <class V>
  void visit(V& v) {
    v("state", state);
    v("age_ns", age_ns);
    v("samples", samples);
    v("corrupt", corrupt);
    v("resyncs", resyncs);
    v("timeouts", timeouts);
  }
};

// The glove's status byte, decoded.
struct GloveStatus {
  static constexpr std::string_view type_name = "devices.GloveStatus";
  bool connected = false;     // the glove is plugged into its interface unit
  bool wrist_switch = false;  // the wrist switch is on
  bool light = false;         // the wrist light is on
  template <class V>
  void visit(V& v) {
    v("connected", connected);
    v("wrist_switch", wrist_switch);
    v("light", light);
  }
};

// The tracker's Euler angles: azimuth about Z, then elevation about the new Y, then roll about
// the newest X, R = Rz(az) Ry(el) Rx(roll) (components/geometry/spatial.h).
inline constexpr EulerSeq kTrackerEuler{"zyx"};

// One tracker station's measurement, in the transmitter frame T.
struct TrackerSample {
  static constexpr std::string_view type_name = "devices.TrackerSample";
  std::array<double, 3> p_m{};
  std::array<double, 4> q{1, 0, 0, 0};  // (w, x, y, z)
  std::array<double, 3> euler_rad{};    // kTrackerEuler: azimuth, elevation, roll
  uint8_t error = ' ';                  // the device's error letter; ' ' is no error
  int64_t sample_time_ns = -1;          // when the sample was taken; -1: no sample yet
  template <class V>
  void visit(V& v) {
    v("p_m", p_m);
    v("q", q);
    v("euler_rad", euler_rad);
    v("error", error);
    v("sample_time_ns", sample_time_ns);
  }
};

using JointAngles = std::array<double, kHandJoints>;  // rad, in kGloveJointNames order
using Amplitudes = std::array<double, kActuators>;    // 0..1, in kActuatorNames order

}  // namespace tactus::devices
