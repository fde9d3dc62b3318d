#include "components/kernel/external.h"

#include "components/kernel/elaborate.h"
#include "components/kernel/registry.h"
#include "components/kernel/suggest.h"
#include "components/kernel/yaml_util.h"

namespace tactus {

External::External(Config& cfg) : Component(cfg) {
  const YAML::Node* ports =
      cfg.tree("ports", "map",
               "map of port name to type name or {type, unit, frame, doc}: the outputs the "
               "program running the schedule sets");
  if (ports && !ports->IsMap())
    throw SpecError(loc_of(cfg.file(), *ports), "instance '" + cfg.instance() +
                                                    "', parameter 'ports': expected a map of "
                                                    "port name to type, got " +
                                                    yaml_kind(*ports));
  if (ports)
    for (const auto& kv : *ports) {
      const std::string name = yaml_text(cfg.file(), kv.first, "a port name");
      const std::string what = "instance '" + cfg.instance() + "', port '" + name + "'";
      PortSpec spec{name, "", "", "set by the program that runs the schedule"};
      const bool full = kv.second.IsMap();
      if (full) {
        yaml_check_keys(cfg.file(), kv.second, what, {"type", "unit", "frame", "doc"});
        for (auto [key, field] :
             {std::pair{"unit", &spec.unit}, {"frame", &spec.frame}, {"doc", &spec.doc}})
          if (kv.second[key]) *field = yaml_text(cfg.file(), kv.second[key], what + " " + key);
      }
      // Built, not assigned: assigning a YAML::Node would write into the schedule's tree.
      const YAML::Node type_node =
          full ? yaml_need(cfg.file(), kv.second, what, "type", "its value type, e.g. f64")
               : kv.second;
      const std::string type = yaml_text(cfg.file(), type_node, what + " type");
      const TypeInfo* t = cfg.registry().find_type(type);
      if (!t)
        throw SpecError(loc_of(cfg.file(), type_node),
                        what + ": unknown type '" + type + "'; `tactus list` shows the types");
      outs_.push_back(std::make_unique<ErasedOutput>(this, std::move(spec), *t));
      held_.push_back(std::make_unique<ErasedValue>(*t));
    }
  set_no_feedthrough();
}

External::~External() = default;

void External::set(std::string_view port, const Bytes& bytes) {
  for (size_t i = 0; i < outs_.size(); ++i) {
    if (outs_[i]->name() != port) continue;
    const TypeInfo& t = outs_[i]->type();
    ErasedValue v(t);
    ByteReader r(bytes);
    try {
      t.decode(r, v.get());
    } catch (const DecodeError& e) {
      throw SpecError("external '" + name() + "', port '" + std::string(port) +
                      "': not a value of type " + t.name + ": " + e.what());
    }
    if (r.remaining() != 0)
      throw SpecError("external '" + name() + "', port '" + std::string(port) + "': " +
                      std::to_string(r.remaining()) + " bytes after a value of type " + t.name);
    t.copy(held_[i]->get(), v.get());
    return;
  }
  std::vector<std::string_view> names;
  for (const auto& o : outs_) names.push_back(o->name());
  const std::string near = closest_name(port, names);
  throw SpecError("external '" + name() + "' has no port '" + std::string(port) + "'" +
                  (near.empty() ? "" : "; did you mean '" + near + "'?"));
}

void External::evaluate(Context&) {
  for (size_t i = 0; i < outs_.size(); ++i)
    outs_[i]->type().copy(outs_[i]->next_mut(), held_[i]->get());
}

void External::save(ByteWriter& w) const {
  for (size_t i = 0; i < outs_.size(); ++i) outs_[i]->type().encode(held_[i]->get(), w);
}

void External::load(ByteReader& r) {
  for (size_t i = 0; i < outs_.size(); ++i) outs_[i]->type().decode(r, held_[i]->get());
}

External& external_instance(System& sys, std::string_view name) {
  const int i = sys.find(name);
  if (i < 0) {
    std::vector<std::string_view> names;
    for (const auto& in : sys.instances) names.push_back(in.name);
    const std::string near = closest_name(name, names);
    throw SpecError("no instance named '" + std::string(name) + "' in " + sys.schedule.file +
                    (near.empty() ? "" : "; did you mean '" + near + "'?"));
  }
  Instance& in = sys.instances[static_cast<size_t>(i)];
  auto* e = dynamic_cast<External*>(in.component.get());
  if (!e)
    throw SpecError("instance '" + in.name + "' is not external (its impl is " + in.impl +
                    "): only an instance with `impl: external` takes values from the program "
                    "that runs the schedule");
  return *e;
}

}  // namespace tactus
