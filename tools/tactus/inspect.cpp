// `tactus validate`, `tactus graph` and `tactus list`: look at schedules and implementations
// without running anything.
#include <algorithm>
#include <cstdio>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "components/kernel/file_roles.h"
#include "components/kernel/output_file.h"
#include "tools/tactus/commands.h"

namespace tactus::cli {
namespace {

std::string port_line(const PortBase& p) {
  std::string s = p.name() + "  " + p.type().name;
  if (p.type().schema != p.type().name) s += " " + p.type().schema;
  s += "  unit '" + p.spec().unit + "'";
  if (!p.spec().frame.empty()) s += "  frame " + p.spec().frame;
  return s;
}

std::string dot_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o;
}

}  // namespace

int validate(const std::vector<std::string>& files, const std::vector<std::string>& sets) {
  for (const auto& f : files) {
    const System sys = load_system(f, Overrides{{}, {}, {}, {}, sets});
    std::printf("%s: ok — %zu instances, %zu connections, %zu expectations, %s\n", f.c_str(),
                sys.instances.size(), sys.connections.size(), sys.schedule.expects.size(),
                format_duration(sys.schedule.duration).c_str());
  }
  return kOk;
}

int graph(const std::string& file, const std::string& out) {
  const System sys = load_system(file);
  std::ostringstream d;
  d << "digraph \"" << dot_escape(file) << "\" {\n"
    << "  rankdir=LR;\n  node [shape=box, fontname=\"Helvetica\"];\n"
    << "  edge [fontname=\"Helvetica\", fontsize=10];\n";
  for (int i : sys.order) {
    const Instance& in = sys.instances[static_cast<size_t>(i)];
    d << "  \"" << in.name << "\" [label=\"" << in.name << "\\n"
      << in.impl << "\\n"
      << in.rate.to_string() << "\"" << (in.component->is_observer() ? ", shape=note" : "")
      << "];\n";
  }
  for (const auto& c : sys.connections) {
    const auto& unit = c.from->spec().unit;
    d << "  \"" << c.from->owner().name() << "\" -> \"" << c.to->owner().name() << "\" [label=\""
      << c.from->name() << " → " << c.to->name() << "\\n"
      << c.from->type().name << (unit.empty() ? "" : " [" + unit + "]")
      << (c.from->spec().frame.empty() ? "" : " in " + c.from->spec().frame) << "\""
      << (c.delayed ? ", style=dashed, taillabel=\"delayed\"" : "") << "];\n";
  }
  d << "}\n";
  if (out.empty() || out == "-") {
    std::fputs(d.str().c_str(), stdout);
    flush_standard_output("graph");
  } else {
    refuse_clobbering(files_read(sys), {{out, "the graph (-o)"}});
    OutputFile f(out, OutputFile::Mode::kWhole, "graph");
    f.append(d.str());
    f.close();
  }
  return kOk;
}

int list(const std::vector<std::string>& names) {
  const Registry& reg = registry();
  for (const std::string& name : names)
    if (!reg.find(name)) throw SpecError("no implementation '" + name + "'; " + reg.suggest(name));
  for (const Implementation* impl : reg.all()) {
    if (!names.empty() && std::find(names.begin(), names.end(), impl->name) == names.end())
      continue;
    std::printf("%s — %s\n", impl->name.c_str(), impl->summary.c_str());
    std::printf("  spec: %s\n", impl->header.c_str());
    if (!impl->contract.empty())
      std::printf("  contract: %s (interchangeable with the other %s.* implementations)\n",
                  impl->contract.c_str(), impl->contract.c_str());
    YAML::Node shown;
    if (!impl->list_params.empty()) {
      shown = YAML::Load(impl->list_params);
      std::printf("  (ports as built with %s)\n", impl->list_params.c_str());
    }
    Config cfg(impl->name, 0, impl->list_params.empty() ? nullptr : &shown, SourceLoc{}, ".", reg);
    std::unique_ptr<Component> c;
    std::string why;
    try {
      c = impl->make(cfg);
    } catch (const std::exception& e) {
      why = e.what();
    }
    if (c) {
      std::printf("  rate: %s%s\n",
                  c->default_rate() ? c->default_rate()->to_string().c_str() : "set in schedule",
                  c->is_observer() ? "  (observer: reads committed values only)" : "");
      for (InputBase* in : c->inputs()) {
        std::string def = "  (must be connected)";
        if (in->has_default()) {
          std::vector<Field> f;
          in->type().flatten(in->default_value(), f);
          def = "  default " + format_fields(f);
        }
        std::printf("  in   %s%s — %s\n", port_line(*in).c_str(), def.c_str(),
                    in->spec().doc.c_str());
      }
      for (const auto* out : c->outputs())
        std::printf("  out  %s — %s\n", port_line(*out).c_str(), out->spec().doc.c_str());
      for (const StateBase* x : c->states())
        std::printf("  state %s: %s %s — %s\n", x->name().c_str(), x->type().name.c_str(),
                    x->type().schema.c_str(), x->doc().c_str());
    } else {
      std::printf("  ports: depend on its parameters (%s)\n", why.c_str());
    }
    for (const auto& p : cfg.declared()) {
      const std::string unit = p.unit.empty() ? "" : " " + p.unit;
      // The words of a choice stand for its type; a range follows the type.
      const std::string allowed = p.allowed();
      const std::string type =
          !p.choices.empty() ? allowed : p.type + (allowed.empty() ? "" : " " + allowed);
      std::printf("  param %s: %s = %s%s — %s\n", p.name.c_str(), type.c_str(),
                  p.default_text.c_str(), unit.c_str(), p.help.c_str());
    }
    std::printf("\n");
  }
  return kOk;
}

}  // namespace tactus::cli
