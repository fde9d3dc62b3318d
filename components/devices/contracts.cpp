#include "components/devices/contracts.h"

#include "components/kernel/registry.h"
#include "components/kernel/replay.h"

namespace tactus::devices {

namespace {

ContractPort in(std::string name, std::string unit, std::string frame, std::string doc,
                const TypeInfo& t) {
  return {true, {std::move(name), std::move(unit), std::move(frame), std::move(doc)}, &t};
}
ContractPort out(std::string name, std::string unit, std::string frame, std::string doc,
                 const TypeInfo& t) {
  return {false, {std::move(name), std::move(unit), std::move(frame), std::move(doc)}, &t};
}

std::vector<Contract> make_contracts() {
  const ContractPort health =
      out("health", "", "", "ok/stale/fault/absent, sample age, counters", type_of<Health>());
  return {
      {"glove",
       "a data glove (CyberGlove/CyberTouch sensing)",
       {in("hand_rad", "rad", "", "the hand wearing the glove (simulated and emulated gloves)",
           type_of<JointAngles>()),
        out("raw_counts", "", "", "sensor bytes 1..255 in record order",
            type_of<std::vector<uint8_t>>()),
        out("angles_rad", "rad", "", "calibrated sensor angles in record order",
            type_of<std::vector<double>>()),
        out("status", "", "", "glove connected, wrist switch, light", type_of<GloveStatus>()),
        out("sample_time_ns", "ns", "", "when the delivered sample was taken; -1: none yet",
            type_of<int64_t>()),
        health}},
      {"tracker",
       "a 6-DOF motion tracker (FASTRAK); stations 2..4 add pose2/station2 and so on",
       {in("pose1", "", "T", "station 1's receiver (simulated and emulated trackers)",
           type_of<Pose>()),
        out("station1", "", "T", "station 1's measured pose", type_of<TrackerSample>()), health}},
      {"haptic",
       "vibrotactile actuators (CyberTouch): thumb, index, middle, ring, little, palm",
       {in("amplitude", "1", "", "commanded amplitude 0..1 per actuator", type_of<Amplitudes>()),
        out("acknowledged", "1", "", "the amplitudes the device confirmed", type_of<Amplitudes>()),
        health}},
  };
}

std::string describe(const ContractPort& p) {
  std::string s =
      std::string(p.input ? "input" : "output") + " '" + p.spec.name + "' (" + p.type->name;
  if (!p.spec.unit.empty()) s += ", unit " + p.spec.unit;
  if (!p.spec.frame.empty()) s += ", frame " + p.spec.frame;
  return s + ")";
}

// The null device: the contract's ports, outputs at their zero values, health "absent".
class NullDevice final : public Component {
 public:
  NullDevice(Config& cfg, const Contract& c) : Component(cfg) {
    for (const auto& p : c.ports) {
      if (p.input) {
        ins_.push_back(std::make_unique<ErasedInput>(this, p.spec, *p.type));
        continue;
      }
      outs_.push_back(std::make_unique<ErasedOutput>(this, p.spec, *p.type));
      if (p.type == &type_of<Health>()) {
        static_cast<Health*>(outs_.back()->next_mut())->state = Health::kAbsent;
        outs_.back()->commit();
      }
    }
    set_no_feedthrough();
  }

 private:
  std::vector<std::unique_ptr<ErasedInput>> ins_;
  std::vector<std::unique_ptr<ErasedOutput>> outs_;
};

}  // namespace

const std::vector<Contract>& contracts() {
  static const std::vector<Contract> all = make_contracts();
  return all;
}

const Contract* find_contract(std::string_view name) {
  for (const auto& c : contracts())
    if (c.name == name) return &c;
  return nullptr;
}

std::string check_contract(const Component& c, const Contract& contract) {
  for (const auto& p : contract.ports) {
    const PortBase* have = p.input ? static_cast<const PortBase*>(c.find_input(p.spec.name))
                                   : static_cast<const PortBase*>(c.find_output(p.spec.name));
    if (!have) return "it has no " + describe(p);
    if (&have->type() != p.type || have->spec().unit != p.spec.unit ||
        have->spec().frame != p.spec.frame) {
      ContractPort got{p.input, have->spec(), &have->type()};
      return describe(got) + " should be " + describe(p);
    }
  }
  return "";
}

void register_devices(Registry& reg) {
  reg.add_type<Pose>();
  reg.add_type<Health>();
  reg.add_type<GloveStatus>();
  reg.add_type<TrackerSample>();
  reg.add_type<JointAngles>();
  reg.add_type<Amplitudes>();
  reg.add_type<std::vector<uint8_t>>();
  reg.add_type<std::vector<double>>();
  reg.set_contract_check([](const Component& c, const std::string& name) {
    const Contract* contract = find_contract(name);
    return contract ? check_contract(c, *contract) : "unknown contract '" + name + "'";
  });
  for (const Contract& c : contracts()) {
    std::vector<IgnoredInput> inputs;
    for (const auto& p : c.ports)
      if (p.input) inputs.push_back({p.spec, p.type});
    reg.add<Replay>(c.name + ".replay", "components/devices/contracts.h",
                    "plays back a journal recorded from any " + c.name + " implementation", inputs)
        .contract(c.name);
    reg.add<NullDevice>(c.name + ".null", "components/devices/contracts.h",
                        "no " + c.name + ": zero outputs, health 'absent'", std::cref(c))
        .contract(c.name);
  }
}

}  // namespace tactus::devices
