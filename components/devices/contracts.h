// Device contracts: the ports every implementation of a device offers.
//
// A schedule picks a device's implementation with one word; the contract is what makes the
// words interchangeable. Elaboration checks that an implementation registered for a contract
// has each of the contract's ports with exactly its direction, type, unit and frame (extra
// ports are allowed). Inputs of a contract carry the simulated world to the device (the
// hand the glove is on, the wrist the tracker is strapped to): simulated devices and the
// emulators started by a run read them; real hardware and replays ignore them, so the same
// connections stay valid whichever implementation is chosen.
//
// Implementations are named `<contract>.<kind>[.<device>]`: glove.sim, glove.hw.cyberglove,
// glove.replay, glove.null, and so on; `tactus list` shows which contract each one fulfils.
// Each contract's ports are exactly those of its null device, below.
//
// glove.null — no glove: the glove contract's ports, outputs at zero, health 'absent'.
// Ports:
//   in  hand_rad        f64[22]              unit "rad"  frame -
//       the hand wearing the glove (JointAngles)
//   out raw_counts      [u8]                 unit ""     frame -
//       sensor bytes 1..255 in record order (18 or 22)
//   out angles_rad      [f64]                unit "rad"  frame -
//       calibrated sensor angles in record order (18 or 22)
//   out status          devices.GloveStatus  unit ""     frame -
//       glove connected, wrist switch, light
//   out sample_time_ns  i64                  unit "ns"   frame -
//       when the delivered sample was taken; -1: none yet
//   out health          devices.Health       unit ""     frame -
//       ok/stale/fault/absent, sample age, counters
// Parameters: none
//
// tracker.null — no tracker: the tracker contract's ports (stations 2..4 of a tracker add
// pose2/station2 and so on), outputs at zero, health 'absent'.
// Ports:
//   in  pose1     devices.Pose           unit ""  frame T  station 1's receiver (the wrist)
//   out station1  devices.TrackerSample  unit ""  frame T  station 1's measured pose
//   out health    devices.Health         unit ""  frame -  ok/stale/fault/absent, sample age,
//                                                          counters
// Parameters: none
//
// haptic.null — no haptic device: the haptic contract's ports, outputs at zero, health 'absent'.
// Ports:
//   in  amplitude     f64[6]          unit "1"  frame -  commanded amplitude 0..1 per actuator
//                                                        (Amplitudes)
//   out acknowledged  f64[6]          unit "1"  frame -  the amplitudes the device confirmed
//   out health        devices.Health  unit ""   frame -  ok/stale/fault/absent, sample age,
//                                                        counters
// Parameters: none
//
// glove.replay, tracker.replay, haptic.replay — the `replay` of components/kernel/replay.h that
// also accepts its contract's inputs (and ignores them), so the recorded instance's connections
// stay valid.
// Ports:
//   in  <input>  *  unit *  frame *  the contract's inputs, as above; ignored
//   out <port>   *  unit *  frame *  exactly the recorded instance's outputs (names, types, units,
//                                    frames from the journal header)
// Parameters:
//   file  default ""  unit ""  range -  the journal to play back (required)
#pragma once

#include <string>
#include <vector>

#include "components/devices/types.h"
#include "components/kernel/component.h"

namespace tactus {
class Registry;
}

namespace tactus::devices {

struct ContractPort {
  bool input;
  PortSpec spec;
  const TypeInfo* type;
};

struct Contract {
  std::string name;
  std::string doc;
  std::vector<ContractPort> ports;
};

// The three contracts, by name ("glove", "tracker", "haptic"); nullptr if unknown.
const Contract* find_contract(std::string_view name);
const std::vector<Contract>& contracts();

// "" if `c` fulfils `contract`, else what is missing or different and how to fix it.
std::string check_contract(const Component& c, const Contract& contract);

// Registers the port value types, the contract checks, and the `replay` and `null`
// implementations of every contract.
void register_devices(Registry& reg);

}  // namespace tactus::devices
