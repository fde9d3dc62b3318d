#include "python/src/convert.h"

#include <cstring>

namespace py = pybind11;

namespace tactus::python {

std::string dtype_of(const std::string& scalar) {
  if (scalar == "bool") return "?";
  if (scalar == "f32") return "<f4";
  if (scalar == "f64") return "<f8";
  const char kind = scalar[0] == 'u' ? 'u' : 'i';
  const int bits = std::stoi(scalar.substr(1));
  return std::string("<") + kind + std::to_string(bits / 8);
}

namespace {}  // namespace

py::array scalar_array(const std::string& scalar, size_t n) {
  return py::array(py::dtype(dtype_of(scalar)),
                   py::array::ShapeContainer{static_cast<py::ssize_t>(n)});
}

namespace {

std::string where(const std::string& path) {
  return path.empty() ? "the value" : "'" + path + "'";
}

}  // namespace

py::object to_python(const SchemaNode& n, ByteReader& r) {
  switch (n.kind) {
    case SchemaNode::kScalar: {
      const double v = read_scalar(n.scalar, r);
      if (n.scalar == "bool") return py::bool_(v != 0);
      if (n.scalar[0] == 'f') return py::float_(v);
      return py::int_(static_cast<long long>(v));
    }
    case SchemaNode::kText:
      return py::str(r.str());
    case SchemaNode::kArray:
    case SchemaNode::kList: {
      const size_t count = n.kind == SchemaNode::kArray ? n.count : r.u32();
      if (n.kind == SchemaNode::kList && count > r.remaining())
        throw DecodeError("list length " + std::to_string(count) + " too large");
      if (n.element->kind == SchemaNode::kScalar) {
        // The canonical encoding is little endian, as numpy's "<" dtypes.
        const size_t size = scalar_size(n.element->scalar);
        py::array a = scalar_array(n.element->scalar, count);
        if (count > 0) std::memcpy(a.mutable_data(), r.bytes(count * size), count * size);
        return py::object(std::move(a));
      }
      py::list l;
      for (size_t i = 0; i < count; ++i) l.append(to_python(*n.element, r));
      return py::object(std::move(l));
    }
    case SchemaNode::kStruct: {
      py::dict d;
      for (const auto& [name, child] : n.fields) d[py::str(name)] = to_python(*child, r);
      return py::object(std::move(d));
    }
  }
  return py::none();
}

void from_python(const SchemaNode& n, py::handle obj, const std::string& path, ByteWriter& w) {
  switch (n.kind) {
    case SchemaNode::kScalar: {
      if (!py::isinstance<py::float_>(obj) && !py::isinstance<py::int_>(obj) &&
          !py::hasattr(obj, "__float__"))
        throw py::type_error(where(path) + ": expected a number (" + n.scalar + "), got " +
                             std::string(py::str(py::type::of(obj).attr("__name__"))));
      write_scalar(n.scalar, obj.cast<double>(), w);
      return;
    }
    case SchemaNode::kText:
      if (!py::isinstance<py::str>(obj)) throw py::type_error(where(path) + ": expected a str");
      w.str(obj.cast<std::string>());
      return;
    case SchemaNode::kArray:
    case SchemaNode::kList: {
      if (py::isinstance<py::str>(obj) || py::isinstance<py::dict>(obj) ||
          !py::hasattr(obj, "__len__") || !py::hasattr(obj, "__getitem__"))
        throw py::type_error(where(path) + ": expected a sequence" +
                             (n.kind == SchemaNode::kArray
                                  ? " of " + std::to_string(n.count) + " elements"
                                  : std::string()));
      const size_t count = py::len(obj);
      if (n.kind == SchemaNode::kArray && count != n.count)
        throw py::value_error(where(path) + ": expected " + std::to_string(n.count) +
                              " elements, got " + std::to_string(count));
      if (n.kind == SchemaNode::kList) w.u32(static_cast<uint32_t>(count));
      const py::sequence seq = py::reinterpret_borrow<py::sequence>(obj);
      for (size_t i = 0; i < count; ++i)
        from_python(*n.element, seq[i], path + "[" + std::to_string(i) + "]", w);
      return;
    }
    case SchemaNode::kStruct: {
      if (!py::isinstance<py::dict>(obj))
        throw py::type_error(where(path) + ": expected a dict with the fields " + [&] {
          std::string s;
          for (const auto& f : n.fields) s += (s.empty() ? "" : ", ") + f.first;
          return s;
        }());
      const py::dict d = py::reinterpret_borrow<py::dict>(obj);
      for (const auto& [key, value] : d) {
        const std::string k = py::str(key);
        bool known = false;
        for (const auto& f : n.fields) known = known || f.first == k;
        if (!known) throw py::value_error(where(path) + ": no field '" + k + "'");
      }
      for (const auto& [name, child] : n.fields) {
        const std::string p = path.empty() ? name : path + "." + name;
        if (!d.contains(name)) throw py::value_error(where(p) + ": missing");
        from_python(*child, d[py::str(name)], p, w);
      }
      return;
    }
  }
}

}  // namespace tactus::python
