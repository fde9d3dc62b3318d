// `tactus grasp FILE.json`: force closure, epsilon and volume of one grasp (docs/grasp.md).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>

#include "components/grasp/analysis.h"
#include "components/kernel/input_file.h"
#include "components/kernel/yaml_util.h"
#include "models/scene/import.h"
#include "tools/tactus/commands.h"
#include "tools/tactus/json.h"
#include "tools/tactus/json_check.h"

namespace tactus::cli {
namespace {

constexpr size_t kMaxGraspBytes = 16u << 20;

struct GraspInput {
  std::vector<grasp::GraspContact> contacts;
  grasp::GraspObject object;
  int edges = 0;
  std::map<std::string, YAML::Node> nodes;  // by grasp::GraspInputError::field(), for places
};

// A JSON number: not a string ("0.5" quoted), finite (1e999 is valid JSON but no double).
double number(const std::string& file, const YAML::Node& n, const std::string& what) {
  if (n.IsScalar() && n.Tag() == "!")
    throw SpecError(loc_of(file, n),
                    what + ": expected a number, got the string \"" + n.Scalar() + "\"");
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    double v = 0;
    const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec == std::errc::result_out_of_range)
      throw SpecError(loc_of(file, n), what + ": not a finite number ('" + s +
                                           "'); JSON has no NaN or infinity, give a finite number");
  }
  return yaml_number(file, n, what);
}

Vec3 vector3(const std::string& file, const YAML::Node& n, const std::string& what) {
  if (!n.IsSequence() || n.size() != 3)
    throw SpecError(loc_of(file, n), what + ": expected a list of 3 numbers, got " + yaml_kind(n));
  return {number(file, n[0], what), number(file, n[1], what), number(file, n[2], what)};
}

grasp::GraspObject read_object(const std::string& file, const YAML::Node& o, GraspInput& in) {
  yaml_check_keys(file, o, "object", {"com", "max_radius", "mesh"});
  if (o["mesh"]) {
    if (o["com"] || o["max_radius"])
      throw SpecError(loc_of(file, o),
                      "object: give either \"mesh\" or both \"com\" and "
                      "\"max_radius\", not both");
    const YAML::Node m = o["mesh"];
    if (!m.IsScalar() || m.Tag() != "!")
      throw SpecError(loc_of(file, m),
                      "object.mesh: expected a file name (a JSON string), got " + yaml_kind(m));
    std::filesystem::path path = m.Scalar();
    if (path.is_relative() && file != "<stdin>")
      path = std::filesystem::path(file).parent_path() / path;
    try {
      return grasp::object_from_mesh(models::merged_mesh(models::import_model(path.string())));
    } catch (const std::exception& e) {  // SpecError from the importer, invalid_argument
      throw SpecError(loc_of(file, m), std::string("object.mesh: ") + e.what());
    }
  }
  const YAML::Node com = yaml_need(file, o, "object", "com", "the centre of mass [x, y, z] in m");
  const YAML::Node r = yaml_need(file, o, "object", "max_radius",
                                 "the largest distance from the centre of mass to a vertex, m");
  in.nodes["object.com"] = com;
  in.nodes["object.max_radius"] = r;
  return grasp::GraspObject{vector3(file, com, "object.com"), number(file, r, "object.max_radius")};
}

grasp::GraspContact read_contact(const std::string& file, const YAML::Node& c,
                                 const std::string& where, GraspInput& in) {
  yaml_check_keys(file, c, where, {"position", "normal", "mu", "tangent"});
  grasp::GraspContact out;
  const YAML::Node p = yaml_need(file, c, where, "position", "the contact point [x, y, z] in m");
  const YAML::Node n =
      yaml_need(file, c, where, "normal", "the unit normal [x, y, z] pointing into the object");
  const YAML::Node mu = yaml_need(file, c, where, "mu", "the friction coefficient, >= 0");
  out.p_m = vector3(file, p, where + ".position");
  out.n = vector3(file, n, where + ".normal");
  out.mu = number(file, mu, where + ".mu");
  in.nodes[where + ".position"] = p;
  in.nodes[where + ".normal"] = n;
  in.nodes[where + ".mu"] = mu;
  if (const YAML::Node t = c["tangent"]) {
    out.t1 = vector3(file, t, where + ".tangent");
    in.nodes[where + ".tangent"] = t;
  }
  return out;
}

GraspInput read_input(const std::string& file, const std::string& text) {
  check_strict_json(file, text);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw SpecError(SourceLoc{file, e.mark.line + 1, e.mark.column + 1},
                    "not valid JSON: " + e.msg);
  }
  GraspInput in;
  yaml_check_keys(file, root, "the grasp", {"object", "friction_edges", "contacts"});
  const YAML::Node edges = yaml_need(file, root, "the grasp", "friction_edges",
                                     "edges of each friction pyramid, 3 or more (8 is usual)");
  if (edges.IsScalar() && edges.Tag() == "!")
    throw SpecError(loc_of(file, edges), "friction_edges: expected an integer, got the string \"" +
                                             edges.Scalar() + "\"");
  const int64_t k = yaml_integer(file, edges, "friction_edges");
  in.edges = static_cast<int>(std::clamp<int64_t>(k, -1, grasp::kMaxEdges + 1));
  in.nodes["friction_edges"] = edges;
  in.object = read_object(file,
                          yaml_need(file, root, "the grasp", "object",
                                    "{\"com\": [x, y, z], \"max_radius\": r} or "
                                    "{\"mesh\": PATH}"),
                          in);
  const YAML::Node contacts =
      yaml_need(file, root, "the grasp", "contacts", "a list of {position, normal, mu}");
  if (!contacts.IsSequence())
    throw SpecError(loc_of(file, contacts),
                    "contacts: expected a list, got " + yaml_kind(contacts));
  in.nodes["contacts"] = contacts;
  for (size_t i = 0; i < contacts.size(); ++i)
    in.contacts.push_back(
        read_contact(file, contacts[i], "contacts[" + std::to_string(i) + "]", in));
  return in;
}

// The file's text, at most kMaxGraspBytes (a grasp at the size limits is far smaller); a path
// is read like every input file (a regular file only, so a FIFO or a device cannot hang it).
std::string read_text(const std::string& file, const std::string& name) {
  if (file != "-") return read_input_file(file, "the grasp file", kMaxGraspBytes);
  // In chunks, so that a small input costs a small buffer (not kMaxGraspBytes zeroed each time).
  std::string text;
  char chunk[1 << 16];
  while (text.size() <= kMaxGraspBytes && std::cin) {
    std::cin.read(chunk, sizeof chunk);
    text.append(chunk, static_cast<size_t>(std::cin.gcount()));
  }
  if (std::cin.bad()) throw SpecError(SourceLoc{name, 0, 0}, "cannot read standard input");
  if (text.size() > kMaxGraspBytes)
    throw SpecError(SourceLoc{name, 0, 0}, "larger than " + std::to_string(kMaxGraspBytes >> 20) +
                                               " MiB; a grasp file is a few kilobytes");
  return text;
}

}  // namespace

int grasp(const std::string& file) {
  const std::string name = file == "-" ? "<stdin>" : file;
  try {
    const GraspInput in = read_input(name, read_text(file, name));
    grasp::GraspQuality q;
    try {
      q = grasp::analyse(in.contacts, in.object, in.edges);
    } catch (const grasp::GraspInputError& e) {
      const auto at = in.nodes.find(e.field());
      throw SpecError(at == in.nodes.end() ? SourceLoc{name, 0, 0} : loc_of(name, at->second),
                      e.what());
    }
    Json j;
    j.begin_object()
        .key("force_closure")
        .value(q.force_closure)
        .key("epsilon")
        .value(q.epsilon)
        .key("volume")
        .value(q.volume)
        .key("rank")
        .value(static_cast<int64_t>(q.rank))
        .key("wrenches")
        .value(static_cast<int64_t>(q.wrenches))
        .end_object();
    std::printf("%s\n", j.str().c_str());
    return kOk;
  } catch (const SpecError& e) {
    std::fprintf(stderr, "tactus grasp: %s\n", e.what());
    return kBadInput;
  }
}

}  // namespace tactus::cli
