#include "python/src/trace_tables.h"

#include <cstring>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "python/src/convert.h"
#include "tools/tactus/commands.h"
#include "tools/tactus/trace_table.h"

namespace py = pybind11;

namespace tactus::python {
namespace {

template <class T>
py::array vector_array(const std::vector<T>& v) {
  py::array_t<T> a(static_cast<py::ssize_t>(v.size()));
  if (!v.empty()) std::memcpy(a.mutable_data(), v.data(), v.size() * sizeof(T));
  return a;
}

py::object column_array(const cli::Column& c) {
  if (c.scalar.empty()) {
    py::list text;
    for (const std::string& s : c.text) text.append(py::str(s));
    return py::module_::import("numpy").attr("array")(text, "object");
  }
  py::array a = scalar_array(c.scalar, c.bytes.size() / c.size);
  if (!c.bytes.empty()) std::memcpy(a.mutable_data(), c.bytes.data(), c.bytes.size());
  return py::object(std::move(a));
}

// A table's columns: time_ns, index (a long table), then its leaves ("value" for a scalar).
py::list columns(const std::vector<int64_t>& time_ns, const std::vector<uint32_t>* index,
                 const std::vector<cli::Column>& leaves) {
  py::list cols;
  cols.append(py::make_tuple("time_ns", vector_array(time_ns)));
  if (index)  // int64, as numpy's default integer
    cols.append(
        py::make_tuple("index", vector_array(std::vector<int64_t>(index->begin(), index->end()))));
  for (const cli::Column& c : leaves)
    cols.append(py::make_tuple(c.name.empty() ? "value" : c.name, column_array(c)));
  return cols;
}

}  // namespace

py::dict read_trace_tables(const std::string& path) {
  cli::TableRequest request;
  request.text = true;
  request.refuse = [](const TracePort& p, bool, const std::string& list) {
    return "trace port '" + p.name + "': the list '" + list +
           "' lies inside another list, which no table holds whole";
  };
  const cli::TraceTables t = cli::read_tables(path, request);
  py::list out;
  py::dict ports;
  for (const cli::PortTable& pt : t.ports) {
    const TracePort& p = *pt.port;
    py::list names;
    // A port of nothing but one list is that list's table; one with no fields outside its
    // lists has no table of its own.
    if (!pt.fixed.empty() || pt.lists.empty()) {
      names.append(p.name);
      out.append(py::make_tuple(p.name, columns(pt.time_ns, nullptr, pt.fixed)));
    }
    for (const cli::ListTable& l : pt.lists) {
      const bool only = pt.fixed.empty() && pt.lists.size() == 1;
      const std::string name = only || l.path.empty() ? p.name : p.name + "." + l.path;
      names.append(name);
      out.append(py::make_tuple(name, columns(l.time_ns, &l.index, l.leaves)));
    }
    ports[py::str(p.name)] =
        py::dict(py::arg("type") = p.type, py::arg("schema") = p.schema, py::arg("unit") = p.unit,
                 py::arg("frame") = p.frame, py::arg("tables") = names);
  }
  const TraceHeader& h = t.header;
  py::dict header(py::arg("kind") = h.kind, py::arg("schedule") = h.schedule_file,
                  py::arg("seed") = h.seed, py::arg("profile") = h.profile,
                  py::arg("overrides") = h.overrides);
  py::object footer = py::none();
  if (t.footer)
    footer = py::dict(py::arg("digest") = cli::hex(t.footer->digest),
                      py::arg("instants") = t.footer->instants);
  py::dict result;
  result["tables"] = out;
  result["ports"] = ports;
  result["header"] = header;
  result["footer"] = footer;
  result["fault"] = t.fault ? py::object(py::str(*t.fault)) : py::none();
  result["cut_off"] = t.cut_off ? py::object(py::int_(*t.cut_off)) : py::none();
  return result;
}

}  // namespace tactus::python
