#include "tools/tactus/trace_table.h"

#include <cstdio>
#include <memory>

#include "components/kernel/error.h"
#include "components/kernel/schema.h"
#include "components/kernel/value.h"

namespace tactus::cli {
namespace {

std::string member(const std::string& path, const std::string& name) {
  return path.empty() ? name : path + "." + name;
}

// The leaves and lists of a port's schema, named as flatten_by_schema names them.
void lay_out(const SchemaNode& n, const std::string& path, PortTable& t, ListTable* list) {
  const std::string& port = t.port->name;
  switch (n.kind) {
    case SchemaNode::kScalar:
      (list ? list->leaves : t.fixed).push_back({path, n.scalar});
      break;
    case SchemaNode::kText:
      throw SpecError("port " + port + " (schema " + t.port->schema + ") holds text at '" + path +
                      "', which no table of trace export or plot holds; leave it out with "
                      "--ports");
    case SchemaNode::kArray:
      for (size_t i = 0; i < n.count; ++i)
        lay_out(*n.element, path + "[" + std::to_string(i) + "]", t, list);
      break;
    case SchemaNode::kList:
      if (list)
        throw SpecError("port " + port + " (schema " + t.port->schema + ") holds a list inside " +
                        "a list at '" + path + "', which no table of trace export or plot " +
                        "holds; leave it out with --ports");
      t.lists.push_back({path, {}, {}, {}, {}, {}});
      lay_out(*n.element, "", t, &t.lists.back());
      break;
    case SchemaNode::kStruct:
      for (const auto& [name, child] : n.fields) lay_out(*child, member(path, name), t, list);
      break;
  }
}

// One sample's numbers: fixed leaves into `row`, list elements into their tables.
void decode(const SchemaNode& n, ByteReader& r, PortTable& t, size_t& next_list,
            std::vector<double>& row) {
  switch (n.kind) {
    case SchemaNode::kScalar:
      row.push_back(read_scalar(n.scalar, r));
      break;
    case SchemaNode::kText:
      r.str();
      break;
    case SchemaNode::kArray:
      for (size_t i = 0; i < n.count; ++i) decode(*n.element, r, t, next_list, row);
      break;
    case SchemaNode::kList: {
      ListTable& l = t.lists[next_list++];
      const uint32_t count = r.u32();
      if (count > r.remaining())
        throw DecodeError("list length " + std::to_string(count) + " too large");
      l.length.push_back(count);
      for (uint32_t i = 0; i < count; ++i) {
        l.time_ns.push_back(t.time_ns.back());
        l.index.push_back(i);
        decode(*n.element, r, t, next_list, l.values);
      }
      break;
    }
    case SchemaNode::kStruct:
      for (const auto& field : n.fields) decode(*field.second, r, t, next_list, row);
      break;
  }
}

}  // namespace

std::string ListTable::element_name(uint32_t i, size_t k) const {
  const std::string& leaf = leaves[k].name;
  return path + "[" + std::to_string(i) + "]" + (leaf.empty() || leaf[0] == '[' ? "" : ".") + leaf;
}

void note_ending(const TraceReader& r, uint64_t instants) {
  if (r.fault())
    std::fprintf(stderr, "tactus: note: %s: the run stopped %s; %llu instants before that\n",
                 r.path().c_str(), r.fault()->c_str(), static_cast<unsigned long long>(instants));
  else if (r.cut_off())
    std::fprintf(stderr,
                 "tactus: note: %s ends at byte offset %llu without an end record (the run was "
                 "killed or its disk was full); it is complete up to there: %llu instants\n",
                 r.path().c_str(), static_cast<unsigned long long>(*r.cut_off()),
                 static_cast<unsigned long long>(instants));
}

TraceTables read_tables(const std::string& file, const std::vector<std::string>& ports) {
  TraceReader r(file);
  TraceTables out;
  out.header = r.header();
  const auto& h = out.header;
  out.selected.assign(h.ports.size(), -1);
  std::vector<int> order;  // trace port indices, in the order asked for
  if (ports.empty()) {
    for (size_t i = 0; i < h.ports.size(); ++i) order.push_back(static_cast<int>(i));
  } else {
    for (const auto& p : ports) {
      const int i = h.find(p);
      if (i < 0) {
        std::string known;
        for (const auto& q : h.ports) known += (known.empty() ? "" : ", ") + q.name;
        throw SpecError("--ports: '" + p + "' is not in " + file + "; it holds: " + known);
      }
      order.push_back(i);
    }
  }
  std::vector<std::unique_ptr<SchemaNode>> schemas(h.ports.size());
  try {
    for (const int i : order) {
      if (out.selected[static_cast<size_t>(i)] >= 0) continue;  // named twice
      out.selected[static_cast<size_t>(i)] = static_cast<int>(out.ports.size());
      PortTable& t = out.ports.emplace_back();
      t.port = &h.ports[static_cast<size_t>(i)];
      schemas[static_cast<size_t>(i)] = parse_schema(t.port->schema);
      lay_out(*schemas[static_cast<size_t>(i)], "", t, nullptr);
    }
    TraceInstant in;
    while (r.next(in)) {
      out.instants_ns.push_back(in.t.ns);
      for (const auto& [port, bytes] : in.values) {
        const int s = out.selected[port];
        if (s < 0) continue;
        PortTable& t = out.ports[static_cast<size_t>(s)];
        t.time_ns.push_back(in.t.ns);
        ByteReader br(bytes);
        size_t next_list = 0;
        decode(*schemas[port], br, t, next_list, t.values);
      }
    }
  } catch (const DecodeError& e) {
    throw SpecError(SourceLoc{file},
                    std::string("a value does not match its port's schema: ") + e.what());
  }
  note_ending(r, out.instants_ns.size());
  return out;
}

}  // namespace tactus::cli
