// tactus._tactus: the native part of `import tactus` (docs/python.md). python/tactus/ wraps it.
#include <chrono>
#include <memory>
#include <optional>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "components/kernel/external.h"
#include "components/kernel/schema.h"
#include "python/src/convert.h"
#include "python/src/trace_tables.h"
#include "tools/tactus/commands.h"

#ifndef TACTUS_PROFILE
#define TACTUS_PROFILE "unknown"
#endif

namespace py = pybind11;

namespace tactus::python {
namespace {

// An elaborated schedule and its executor, initialised; the run goes on through run_until.
class Run {
 public:
  Run(const std::string& file, const cli::Overrides& o, const std::string& trace)
      : sys_(std::make_unique<System>(cli::load_system(file, o))) {
    ExecOptions opts;
    opts.trace_file = trace;
    opts.profile = TACTUS_PROFILE;
    refuse_clobbering(files_read(*sys_), files_written(*sys_, opts));
    ex_ = std::make_unique<Executor>(*sys_, opts);
    ex_->initialize();
  }

  int64_t end_ns() const { return sys_->schedule.duration.ns; }
  int64_t time_ns() const { return ex_->reached().ns; }

  void run_until(int64_t t_ns) {
    if (closed_) throw SpecError("run_until: the run is finished; load the schedule again");
    if (t_ns > end_ns())
      throw SpecError("run_until: " + format_time(Time{t_ns}) + " is past the end of the run (" +
                      format_duration(sys_->schedule.duration) +
                      "); raise run.duration in the schedule");
    if (t_ns < time_ns())
      throw SpecError("run_until: " + format_time(Time{t_ns}) + " is before the time reached, " +
                      format_time(ex_->reached()));
    py::gil_scoped_release unlocked;
    const auto start = std::chrono::steady_clock::now();
    try {
      ex_->run_until(Time{t_ns});
    } catch (const std::exception& e) {
      ex_->abort(e.what());
      closed_ = true;
      throw;
    }
    wall_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  py::object port(const std::string& name) const {
    const auto dot = name.find('.');
    const int i = dot == std::string::npos ? -1 : sys_->find(name.substr(0, dot));
    const OutputBase* o =
        i < 0
            ? nullptr
            : sys_->instances[static_cast<size_t>(i)].component->find_output(name.substr(dot + 1));
    if (!o)
      throw SpecError("port: no output '" + name + "' in " + sys_->schedule.file +
                      " (give INSTANCE.PORT; `tactus list IMPL` shows an instance's ports)");
    Bytes b;
    ByteWriter w(b);
    o->type().encode(o->committed(), w);
    ByteReader r(b);
    return to_python(*parse_schema(o->type().schema), r);
  }

  void set_input(const std::string& instance, const std::string& port, py::handle value) {
    External& e = external_instance(*sys_, instance);
    const OutputBase* o = e.find(port);
    Bytes b;
    if (o) {
      ByteWriter w(b);
      const std::string where = "external '" + instance + "', port '" + port + "': ";
      try {
        from_python(*parse_schema(o->type().schema), value, "", w);
      } catch (const py::type_error& err) {  // say which port the value was for
        throw py::type_error(where + err.what());
      } catch (const py::value_error& err) {
        throw py::value_error(where + err.what());
      }
    }
    e.set(port, b);  // SpecError naming the port if there is none
  }

  // Runs to the end if needed, closes the files; the summary JSON of `tactus run --summary`.
  std::string finish() {
    if (closed_) throw SpecError("finish: the run is finished already");
    if (time_ns() < end_ns()) run_until(end_ns());
    closed_ = true;
    try {
      ex_->close_files();
    } catch (const std::exception& e) {
      ex_->abort(e.what());
      throw;
    }
    return cli::summary_json(*sys_, *ex_, wall_s_, 0, ex_->expectations(), true, 0);
  }

  std::string digest() const { return cli::hex(ex_->digest()); }
  std::vector<std::string> instances() const {
    std::vector<std::string> names;
    for (const auto& in : sys_->instances) names.push_back(in.name);
    return names;
  }
  const System& system() const { return *sys_; }

 private:
  std::unique_ptr<System> sys_;
  std::unique_ptr<Executor> ex_;
  double wall_s_ = 0;
  bool closed_ = false;
};

std::unique_ptr<Run> make_run(const std::string& file, const std::vector<std::string>& sets,
                              const std::vector<std::string>& impls,
                              const std::vector<std::string>& journals,
                              std::optional<uint64_t> seed, const std::string& trace) {
  cli::Overrides o;
  o.seed = seed;
  o.impls = impls;
  o.journals = journals;
  o.sets = sets;
  return std::make_unique<Run>(file, o, trace);
}

// The ports of an instance: (name, type, unit, frame, direction).
py::list ports_of(const Run& run, const std::string& instance) {
  const System& sys = run.system();
  const int i = sys.find(instance);
  if (i < 0) throw SpecError("no instance named '" + instance + "' in " + sys.schedule.file);
  py::list out;
  const Component& c = *sys.instances[static_cast<size_t>(i)].component;
  for (const OutputBase* o : c.outputs())
    out.append(py::make_tuple(o->name(), o->type().name, o->spec().unit, o->spec().frame, "out"));
  for (const InputBase* in : c.inputs())
    out.append(
        py::make_tuple(in->name(), in->type().name, in->spec().unit, in->spec().frame, "in"));
  return out;
}

}  // namespace
}  // namespace tactus::python

PYBIND11_MODULE(_tactus, m) {
  using tactus::python::Run;
  m.doc() = "the native part of tactus (docs/python.md); use the tactus package";
  m.attr("profile") = TACTUS_PROFILE;
  m.attr("bin_dir") = TACTUS_BIN_DIR;

  // tactus.errors builds the exceptions, so that they carry their fields as attributes.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const tactus::SpecError& e) {
      const py::object cls = py::module_::import("tactus.errors").attr("ScheduleError");
      const py::object err = cls(e.what(), e.where.file, e.where.line, e.where.column, e.message);
      PyErr_SetObject(cls.ptr(), err.ptr());
    } catch (const tactus::RunError& e) {
      const py::object cls = py::module_::import("tactus.errors").attr("RunError");
      PyErr_SetObject(cls.ptr(), cls(e.what()).ptr());
    } catch (const tactus::DecodeError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });

  py::class_<Run>(m, "Run")
      .def(py::init(&tactus::python::make_run), py::arg("file"), py::arg("sets"), py::arg("impls"),
           py::arg("journals"), py::arg("seed"), py::arg("trace"))
      .def("run_until", &Run::run_until, py::arg("t_ns"))
      .def_property_readonly("time_ns", &Run::time_ns)
      .def_property_readonly("end_ns", &Run::end_ns)
      .def_property_readonly("digest", &Run::digest)
      .def_property_readonly("instances", &Run::instances)
      .def("ports", &tactus::python::ports_of, py::arg("instance"))
      .def("port", &Run::port, py::arg("name"))
      .def("set_input", &Run::set_input, py::arg("instance"), py::arg("port"), py::arg("value"))
      .def("finish", &Run::finish);
  m.def("read_trace_tables", &tactus::python::read_trace_tables, py::arg("path"));
}
