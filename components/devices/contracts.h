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
// glove    in  hand_rad        JointAngles (f64[22])  rad  -  the hand wearing the glove
//          out raw_counts      u8[] (18 or 22)        -    -  sensor bytes, 1..255, record order
//          out angles_rad      f64[] (18 or 22)       rad  -  calibrated sensor angles
//          out status          GloveStatus            -    -  connected, wrist switch, light
//          out sample_time_ns  i64                    ns   -  when the delivered sample was taken
//          out health          Health                 -    -
// tracker  in  pose1           Pose                   m    T  station 1's receiver (the wrist)
//          out station1        TrackerSample          m    T  station 1 (more stations: 2..4)
//          out health          Health                 -    -
// haptic   in  amplitude       Amplitudes (f64[6])    1    -  commanded, 0..1 per actuator
//          out acknowledged    Amplitudes (f64[6])    1    -  what the device confirmed
//          out health          Health                 -    -
//
// Implementations are named `<contract>.<kind>[.<device>]`: glove.sim, glove.hw.cyberglove,
// glove.replay, glove.null, and so on; `tactus list` shows which contract each one fulfils.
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
