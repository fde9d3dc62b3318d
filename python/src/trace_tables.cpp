#include "python/src/trace_tables.h"

#include <cstring>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "components/kernel/schema.h"
#include "components/kernel/trace.h"
#include "python/src/convert.h"
#include "tools/tactus/commands.h"

namespace py = pybind11;

namespace tactus::python {
namespace {

struct Column {
  std::string name, scalar;  // scalar "" for text
  std::vector<uint8_t> data;
  py::list text;
};

struct Table {
  std::string name;
  bool is_long = false;
  std::vector<int64_t> time_ns, index;
  std::vector<Column> columns;
};

// What decoding one value does, in the order of its bytes (fixed arrays unrolled).
struct Op {
  enum Kind { kScalar, kText, kList } kind = kScalar;
  std::string scalar;
  size_t table = 0, column = 0;
  std::vector<Op> element;  // kList: the ops of one element, into `table`
};

std::string join(const std::string& path, const std::string& name) {
  return path.empty() ? name : path + "." + name;
}

void plan(const SchemaNode& n, const std::string& port, const std::string& path, size_t table,
          std::vector<Table>& tables, std::vector<Op>& ops) {
  switch (n.kind) {
    case SchemaNode::kScalar:
    case SchemaNode::kText: {
      Table& t = tables[table];
      t.columns.push_back({path.empty() ? "value" : path,
                           n.kind == SchemaNode::kText ? "" : n.scalar,
                           {},
                           py::list()});
      ops.push_back({n.kind == SchemaNode::kText ? Op::kText : Op::kScalar,
                     n.scalar,
                     table,
                     t.columns.size() - 1,
                     {}});
      return;
    }
    case SchemaNode::kArray:
      for (size_t i = 0; i < n.count; ++i)
        plan(*n.element, port, path + "[" + std::to_string(i) + "]", table, tables, ops);
      return;
    case SchemaNode::kStruct:
      for (const auto& [name, child] : n.fields)
        plan(*child, port, join(path, name), table, tables, ops);
      return;
    case SchemaNode::kList: {
      if (tables[table].is_long)
        throw SpecError("trace port '" + port + "': the list '" + path +
                        "' lies inside another list, which no table holds whole");
      tables.push_back({join(port, path), true, {}, {}, {}});
      Op op{Op::kList, "", tables.size() - 1, 0, {}};
      plan(*n.element, port, "", op.table, tables, op.element);
      ops.push_back(std::move(op));
      return;
    }
  }
}

void run(const std::vector<Op>& ops, ByteReader& r, int64_t t, std::vector<Table>& tables) {
  for (const Op& op : ops) {
    Column* c = op.kind == Op::kList ? nullptr : &tables[op.table].columns[op.column];
    if (op.kind == Op::kScalar) {
      const size_t size = scalar_size(op.scalar);
      const uint8_t* p = r.bytes(size);
      c->data.insert(c->data.end(), p, p + size);
    } else if (op.kind == Op::kText) {
      c->text.append(py::str(r.str()));
    } else {
      const uint32_t count = r.u32();
      if (count > r.remaining())
        throw DecodeError("list length " + std::to_string(count) + " too large");
      Table& lt = tables[op.table];
      for (uint32_t i = 0; i < count; ++i) {
        lt.time_ns.push_back(t);
        lt.index.push_back(i);
        run(op.element, r, t, tables);
      }
    }
  }
}

template <class T>
py::array vector_array(const std::vector<T>& v) {
  py::array_t<T> a(static_cast<py::ssize_t>(v.size()));
  if (!v.empty()) std::memcpy(a.mutable_data(), v.data(), v.size() * sizeof(T));
  return a;
}

py::object column_array(const Column& c) {
  if (c.scalar.empty()) return py::module_::import("numpy").attr("array")(c.text, "object");
  const size_t size = scalar_size(c.scalar);
  py::array a = scalar_array(c.scalar, c.data.size() / size);
  if (!c.data.empty()) std::memcpy(a.mutable_data(), c.data.data(), c.data.size());
  return py::object(std::move(a));
}

struct PortPlan {
  std::vector<Op> ops;
  size_t fixed;  // the table of the fields outside lists
  bool fixed_kept;
  std::vector<size_t> tables;
};

}  // namespace

py::dict read_trace_tables(const std::string& path) {
  TraceReader reader(path);
  const TraceHeader& h = reader.header();
  std::vector<Table> tables;
  std::vector<PortPlan> plans;
  py::dict ports;
  for (const TracePort& p : h.ports) {
    const auto schema = parse_schema(p.schema);
    PortPlan pp;
    pp.fixed = tables.size();
    tables.push_back({p.name, false, {}, {}, {}});
    plan(*schema, p.name, "", pp.fixed, tables, pp.ops);
    const size_t lists = tables.size() - pp.fixed - 1;
    // A port of nothing but one list is that list's table; one with no fields outside its
    // lists has no table of its own.
    pp.fixed_kept = !tables[pp.fixed].columns.empty() || lists == 0;
    if (tables[pp.fixed].columns.empty() && lists == 1) tables[pp.fixed + 1].name = p.name;
    for (size_t i = pp.fixed; i < tables.size(); ++i)
      if (i != pp.fixed || pp.fixed_kept) pp.tables.push_back(i);
    py::list names;
    for (size_t i : pp.tables) names.append(tables[i].name);
    ports[py::str(p.name)] =
        py::dict(py::arg("type") = p.type, py::arg("schema") = p.schema, py::arg("unit") = p.unit,
                 py::arg("frame") = p.frame, py::arg("tables") = names);
    plans.push_back(std::move(pp));
  }
  TraceInstant in;
  while (reader.next(in)) {
    const int64_t t = in.t.ns;
    for (const auto& [port, bytes] : in.values) {
      if (port >= plans.size())
        throw DecodeError("port index " + std::to_string(port) + " out of range in " + path);
      const PortPlan& pp = plans[port];
      if (pp.fixed_kept) tables[pp.fixed].time_ns.push_back(t);
      ByteReader r(bytes);
      run(pp.ops, r, t, tables);
      if (r.remaining() != 0)
        throw DecodeError(std::to_string(r.remaining()) + " bytes after the value of " +
                          h.ports[port].name + " at " + std::to_string(t) + " ns in " + path);
    }
  }
  py::list out;
  for (const PortPlan& pp : plans)
    for (size_t i : pp.tables) {
      const Table& t = tables[i];
      py::list cols;
      cols.append(py::make_tuple("time_ns", vector_array(t.time_ns)));
      if (t.is_long) cols.append(py::make_tuple("index", vector_array(t.index)));
      for (const Column& c : t.columns) cols.append(py::make_tuple(c.name, column_array(c)));
      out.append(py::make_tuple(t.name, cols));
    }
  py::dict header(py::arg("kind") = h.kind, py::arg("schedule") = h.schedule_file,
                  py::arg("seed") = h.seed, py::arg("profile") = h.profile,
                  py::arg("overrides") = h.overrides);
  py::object footer = py::none();
  if (reader.footer()) {
    footer = py::dict(py::arg("digest") = cli::hex(reader.footer()->digest),
                      py::arg("instants") = reader.footer()->instants);
  }
  py::dict result;
  result["tables"] = out;
  result["ports"] = ports;
  result["header"] = header;
  result["footer"] = footer;
  result["fault"] = reader.fault() ? py::object(py::str(*reader.fault())) : py::none();
  result["cut_off"] = reader.cut_off() ? py::object(py::int_(*reader.cut_off())) : py::none();
  return result;
}

}  // namespace tactus::python
