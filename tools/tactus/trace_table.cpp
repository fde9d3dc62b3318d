#include "tools/tactus/trace_table.h"

#include <cstdio>
#include <memory>
#include <utility>

#include "components/kernel/error.h"
#include "components/kernel/schema.h"

namespace tactus::cli {
namespace {

std::string member(const std::string& path, const std::string& name) {
  return path.empty() ? name : path + "." + name;
}

// What decoding one value does, in the order of its bytes (fixed arrays unrolled).
struct Op {
  enum Kind { kNumber, kText, kList } kind = kNumber;
  size_t size = 0;    // kNumber: the bytes of the scalar
  size_t target = 0;  // kNumber, kText: the column in its table; kList: the list in the port's
  std::vector<Op> element;  // kList: the ops of one element, into the list's columns
};

// The columns and lists of a port's schema, named as flatten_by_schema names them, and the ops
// that fill them; `list` is the list whose element `n` lies in, or null.
void plan(const SchemaNode& n, const std::string& path, const TableRequest& request, PortTable& t,
          ListTable* list, std::vector<Op>& ops) {
  std::vector<Column>& columns = list ? list->leaves : t.fixed;
  switch (n.kind) {
    case SchemaNode::kScalar: {
      const size_t size = scalar_size(n.scalar);
      columns.push_back({path, n.scalar, size, {}, {}});
      ops.push_back({Op::kNumber, size, columns.size() - 1, {}});
      break;
    }
    case SchemaNode::kText:
      if (!request.text) throw SpecError(request.refuse(*t.port, false, path));
      columns.push_back({path, "", 0, {}, {}});
      ops.push_back({Op::kText, 0, columns.size() - 1, {}});
      break;
    case SchemaNode::kArray:
      for (size_t i = 0; i < n.count; ++i)
        plan(*n.element, path + "[" + std::to_string(i) + "]", request, t, list, ops);
      break;
    case SchemaNode::kList: {
      if (list) throw SpecError(request.refuse(*t.port, true, path));
      t.lists.push_back({path, {}, {}, {}, {}});
      Op op{Op::kList, 0, t.lists.size() - 1, {}};
      plan(*n.element, "", request, t, &t.lists.back(), op.element);
      ops.push_back(std::move(op));
      break;
    }
    case SchemaNode::kStruct:
      for (const auto& [name, child] : n.fields)
        plan(*child, member(path, name), request, t, list, ops);
      break;
  }
}

// One sample's value: fixed leaves into `columns` (the port's), list elements into their lists.
void run(const std::vector<Op>& ops, ByteReader& r, PortTable& t, std::vector<Column>& columns) {
  for (const Op& op : ops) {
    switch (op.kind) {
      case Op::kNumber: {
        const uint8_t* p = r.bytes(op.size);
        std::vector<uint8_t>& b = columns[op.target].bytes;
        b.insert(b.end(), p, p + op.size);
        break;
      }
      case Op::kText:
        columns[op.target].text.push_back(r.str());
        break;
      case Op::kList: {
        ListTable& l = t.lists[op.target];
        const uint32_t count = r.u32();
        if (count > r.remaining())
          throw DecodeError("list length " + std::to_string(count) + " too large");
        l.length.push_back(count);
        for (uint32_t i = 0; i < count; ++i) {
          l.time_ns.push_back(t.time_ns.back());
          l.index.push_back(i);
          run(op.element, r, t, l.leaves);
        }
        break;
      }
    }
  }
}

void note(const std::string& path, const std::optional<std::string>& fault,
          const std::optional<uint64_t>& cut_off, uint64_t instants) {
  if (fault)
    std::fprintf(stderr, "tactus: note: %s: the run stopped %s; %llu instants before that\n",
                 path.c_str(), fault->c_str(), static_cast<unsigned long long>(instants));
  else if (cut_off)
    std::fprintf(stderr,
                 "tactus: note: %s ends at byte offset %llu without an end record (the run was "
                 "killed or its disk was full); it is complete up to there: %llu instants\n",
                 path.c_str(), static_cast<unsigned long long>(*cut_off),
                 static_cast<unsigned long long>(instants));
}

}  // namespace

double Column::number(size_t row) const {
  ByteReader r(bytes.data() + row * size, size);
  return read_scalar(scalar, r);
}

std::string ListTable::element_name(uint32_t i, size_t k) const {
  const std::string& leaf = leaves[k].name;
  return path + "[" + std::to_string(i) + "]" + (leaf.empty() || leaf[0] == '[' ? "" : ".") + leaf;
}

void note_ending(const TraceReader& r, uint64_t instants) {
  note(r.path(), r.fault(), r.cut_off(), instants);
}

TraceTables read_tables(const std::string& file, const TableRequest& request) {
  TraceReader r(file);
  TraceTables out;
  out.header = r.header();
  const auto& h = out.header;
  out.selected.assign(h.ports.size(), -1);
  std::vector<int> order;  // trace port indices, in the order asked for
  if (request.ports.empty()) {
    for (size_t i = 0; i < h.ports.size(); ++i) order.push_back(static_cast<int>(i));
  } else {
    for (const auto& p : request.ports) {
      const int i = h.find(p);
      if (i < 0) {
        std::string known;
        for (const auto& q : h.ports) known += (known.empty() ? "" : ", ") + q.name;
        throw SpecError("--ports: '" + p + "' is not in " + file + "; it holds: " + known);
      }
      order.push_back(i);
    }
  }
  std::vector<std::vector<Op>> ops(h.ports.size());
  for (const int i : order) {
    if (out.selected[static_cast<size_t>(i)] >= 0) continue;  // named twice
    out.selected[static_cast<size_t>(i)] = static_cast<int>(out.ports.size());
    PortTable& t = out.ports.emplace_back();
    t.port = &h.ports[static_cast<size_t>(i)];
    plan(*parse_schema(t.port->schema), "", request, t, nullptr, ops[static_cast<size_t>(i)]);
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
      run(ops[port], br, t, t.fixed);
      if (br.remaining() != 0)
        throw DecodeError(std::to_string(br.remaining()) + " bytes after the value of " +
                          t.port->name + " at " + std::to_string(in.t.ns) + " ns in " + file);
    }
  }
  if (r.footer()) out.footer = *r.footer();
  out.fault = r.fault();
  out.cut_off = r.cut_off();
  return out;
}

TraceTables read_tables(const std::string& file, const std::vector<std::string>& ports) {
  TableRequest request;
  request.ports = ports;
  request.refuse = [](const TracePort& p, bool nested, const std::string& path) {
    return "port " + p.name + " (schema " + p.schema + ") holds " +
           (nested ? "a list inside a list" : "text") + " at '" + path +
           "', which no table of trace export or plot holds; leave it out with --ports";
  };
  // Returned, not assigned: the tables point into their own header.
  TraceTables out = [&] {
    try {
      return read_tables(file, request);
    } catch (const DecodeError& e) {
      throw SpecError(SourceLoc{file},
                      std::string("a value does not match its port's schema: ") + e.what());
    }
  }();
  note(file, out.fault, out.cut_off, out.instants_ns.size());
  return out;
}

}  // namespace tactus::cli
