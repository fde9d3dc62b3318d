// HDF5 of trace tables (docs/traces.md, "HDF5"): a group per port with its samples' times and
// one plain numeric dataset per field; a subgroup per list with a row per element.
#include <hdf5.h>
#include <unistd.h>

#include <cstdio>
#include <functional>

#include "components/kernel/error.h"
#include "tools/tactus/trace_export.h"

namespace tactus::cli {
namespace {

// Closes an HDF5 handle when it goes out of scope; RunError if it could not be made.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t), const std::string& what) : id_(id), close_(close) {
    if (id_ < 0) throw RunError("HDF5: cannot create " + what);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { close_(id_); }
  operator hid_t() const { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

void check(herr_t e, const std::string& what) {
  if (e < 0) throw RunError("HDF5: cannot write " + what);
}

hid_t file_type(const std::string& scalar) {
  if (scalar == "f64") return H5T_IEEE_F64LE;
  if (scalar == "f32") return H5T_IEEE_F32LE;
  if (scalar == "i8") return H5T_STD_I8LE;
  if (scalar == "i16") return H5T_STD_I16LE;
  if (scalar == "i32") return H5T_STD_I32LE;
  if (scalar == "i64") return H5T_STD_I64LE;
  if (scalar == "u16") return H5T_STD_U16LE;
  if (scalar == "u32") return H5T_STD_U32LE;
  if (scalar == "u64") return H5T_STD_U64LE;
  return H5T_STD_U8LE;  // u8, bool
}

void text_attribute(hid_t on, const char* name, const std::string& value) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "a string type");
  check(H5Tset_size(type, H5T_VARIABLE), name);  // h5py reads it as str, MATLAB as char
  check(H5Tset_cset(type, H5T_CSET_UTF8), name);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose, "a scalar space");
  Handle a(H5Acreate2(on, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, name);
  const char* text = value.c_str();
  check(H5Awrite(a, type, &text), name);
}

void number_attribute(hid_t on, const char* name, hid_t type, const void* value) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose, "a scalar space");
  Handle a(H5Acreate2(on, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, name);
  check(H5Awrite(a, type, value), name);
}

// A dataset of `dims` at `name` in `at`, written from `data` of memory type `mem`.
void dataset(hid_t at, const std::string& name, hid_t type, const std::vector<hsize_t>& dims,
             hid_t mem, const void* data, const std::string& unit, const std::string& frame) {
  Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose,
               "the space of " + name);
  Handle d(H5Dcreate2(at, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
           H5Dclose, "dataset " + name);
  if (dims.front() > 0) check(H5Dwrite(d, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), name);
  if (!unit.empty()) text_attribute(d, "unit", unit);
  if (!frame.empty()) text_attribute(d, "frame", frame);
}

// A leaf's name without its trailing array indices ("p_m[2]" -> "p_m"), and those indices.
std::string base_of(const std::string& leaf, std::vector<hsize_t>& index) {
  std::string base = leaf;
  index.clear();
  while (!base.empty() && base.back() == ']') {
    const size_t open = base.rfind('[');
    index.insert(index.begin(), std::stoull(base.substr(open + 1)));
    base.resize(open);
  }
  return base.empty() ? "value" : base;
}

// The leaves of a table as datasets: a run of leaves that differ only in their trailing indices
// is one dataset of rows x (those indices' ranges).
void leaves(hid_t at, const std::vector<Column>& ls, size_t rows, const std::string& where,
            const std::string& unit, const std::string& frame) {
  const size_t width = ls.size();
  for (size_t k = 0; k < width;) {
    std::vector<hsize_t> index;
    const std::string base = base_of(ls[k].name, index);
    if (base == "time_ns" || base == "index" || base == "length")
      throw SpecError(where + ": a field named '" + base + "' would hide the table's own '" + base +
                      "' dataset; leave the port out with --ports, or export it as CSV");
    size_t end = k + 1;
    std::vector<hsize_t> last = index, next;
    for (; end < width && base_of(ls[end].name, next) == base; ++end) last = next;
    std::vector<hsize_t> dims{rows};
    for (const hsize_t i : last) dims.push_back(i + 1);
    std::vector<double> column(rows * (end - k));
    for (size_t r = 0; r < rows; ++r)
      for (size_t j = k; j < end; ++j) column[r * (end - k) + (j - k)] = ls[j].number(r);
    dataset(at, base, file_type(ls[k].scalar), dims, H5T_NATIVE_DOUBLE, column.data(), unit, frame);
    k = end;
  }
}

void write_port(hid_t file, const PortTable& p) {
  const std::string& name = p.port->name;
  const std::string inst = name.substr(0, name.find('.'));
  if (H5Lexists(file, inst.c_str(), H5P_DEFAULT) <= 0)
    Handle(H5Gcreate2(file, inst.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
           "group " + inst);
  const std::string path = "/" + inst + "/" + name.substr(name.find('.') + 1);
  Handle g(H5Gcreate2(file, path.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
           "group " + path);
  text_attribute(g, "type", p.port->type);
  text_attribute(g, "schema", p.port->schema);
  text_attribute(g, "unit", p.port->unit);
  text_attribute(g, "frame", p.port->frame);
  const hsize_t n = p.time_ns.size();
  dataset(g, "time_ns", H5T_STD_I64LE, {n}, H5T_NATIVE_INT64, p.time_ns.data(), "ns", "");
  leaves(g, p.fixed, n, "port " + name, p.port->unit, p.port->frame);
  for (const ListTable& l : p.lists) {
    const std::string lname = l.path.empty() ? "elements" : l.path;
    Handle lg(H5Gcreate2(g, lname.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
              "group " + path + "/" + lname);
    dataset(lg, "length", H5T_STD_U32LE, {n}, H5T_NATIVE_UINT32, l.length.data(), "", "");
    const hsize_t m = l.time_ns.size();
    dataset(lg, "time_ns", H5T_STD_I64LE, {m}, H5T_NATIVE_INT64, l.time_ns.data(), "ns", "");
    dataset(lg, "index", H5T_STD_U32LE, {m}, H5T_NATIVE_UINT32, l.index.data(), "", "");
    leaves(lg, l.leaves, m, "port " + name + ", list " + lname, p.port->unit, p.port->frame);
  }
}

}  // namespace

void write_hdf5(const TraceTables& t, const std::string& out) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors become RunError, not HDF5's printout
  const std::string temp = out + ".tmp-" + std::to_string(::getpid());
  try {
    Handle f(H5Fcreate(temp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose,
             "the HDF5 file " + temp);
    const auto& h = t.header;
    text_attribute(f, "kind", h.kind);
    text_attribute(f, "schedule_file", h.schedule_file);
    char digest[17];
    std::snprintf(digest, sizeof digest, "%016llx",
                  static_cast<unsigned long long>(h.schedule_digest));
    text_attribute(f, "schedule_digest", digest);
    number_attribute(f, "seed", H5T_NATIVE_UINT64, &h.seed);
    text_attribute(f, "profile", h.profile);
    std::string sets;
    for (const auto& o : h.overrides) sets += (sets.empty() ? "" : "\n") + o;
    text_attribute(f, "overrides", sets);
    const hsize_t n = t.instants_ns.size();
    dataset(f, "instants_ns", H5T_STD_I64LE, {n}, H5T_NATIVE_INT64, t.instants_ns.data(), "ns", "");
    for (const PortTable& p : t.ports) write_port(f, p);
    check(H5Fflush(f, H5F_SCOPE_GLOBAL), "the HDF5 file " + out);
  } catch (const RunError& e) {
    std::remove(temp.c_str());
    throw RunError("cannot write the HDF5 file " + out + ": " + e.what());
  } catch (...) {
    std::remove(temp.c_str());
    throw;
  }
  if (std::rename(temp.c_str(), out.c_str()) != 0) {
    std::remove(temp.c_str());
    throw RunError("cannot write the HDF5 file " + out + ": cannot rename " + temp + " onto it");
  }
}

}  // namespace tactus::cli
