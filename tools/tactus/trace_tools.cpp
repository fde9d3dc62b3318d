// `tactus trace diff` and `tactus trace export`: read trace files through their schemas.
#include <cstdio>
#include <map>

#include "components/kernel/file_roles.h"
#include "components/kernel/trace.h"
#include "tools/tactus/commands.h"
#include "tools/tactus/trace_export.h"

namespace tactus::cli {
namespace {

std::vector<Field> fields_of(const TracePort& p, const std::vector<uint8_t>& bytes) {
  ByteReader r(bytes);
  return flatten_by_schema(p.schema, r);
}

std::string shown(const TracePort& p, const std::vector<uint8_t>& bytes) {
  try {
    return format_fields(fields_of(p, bytes)) + (p.unit.empty() ? "" : " " + p.unit);
  } catch (const DecodeError& e) {
    return std::string("(undecodable: ") + e.what() + ")";
  }
}

}  // namespace

int trace_diff(const std::string& a_path, const std::string& b_path) {
  TraceReader a(a_path), b(b_path);
  if (a.header().overrides != b.header().overrides) {
    auto sets = [](const TraceReader& r) {
      std::string s;
      for (const auto& o : r.header().overrides) s += " --set " + o;
      return s.empty() ? std::string(" no --set") : s;
    };
    std::printf("note: the runs had different overrides: %s:%s; %s:%s\n", a_path.c_str(),
                sets(a).c_str(), b_path.c_str(), sets(b).c_str());
  }
  TraceInstant ia, ib;
  uint64_t n = 0;
  for (;;) {
    const bool ha = a.next(ia), hb = b.next(ib);
    if (!ha) note_ending(a, n);
    if (!hb) note_ending(b, n);
    if (!ha && !hb) break;
    if (ha != hb) {
      const Time t = ha ? ia.t : ib.t;
      std::printf(
          "first divergence at t = %s: only %s has an instant there (%s ends after %llu "
          "instants)\n",
          format_time(t).c_str(), ha ? a_path.c_str() : b_path.c_str(),
          ha ? b_path.c_str() : a_path.c_str(), static_cast<unsigned long long>(n));
      return kFailed;
    }
    if (ia.t != ib.t) {
      std::printf("first divergence: instant %llu is at t = %s in %s but t = %s in %s\n",
                  static_cast<unsigned long long>(n), format_time(ia.t).c_str(), a_path.c_str(),
                  format_time(ib.t).c_str(), b_path.c_str());
      return kFailed;
    }
    // Compare by port name, in the order of A's record, then ports only B has.
    std::map<std::string, const std::vector<uint8_t>*> bvals;
    for (const auto& [port, bytes] : ib.values) bvals[b.header().ports[port].name] = &bytes;
    for (const auto& [port, bytes] : ia.values) {
      const TracePort& pa = a.header().ports[port];
      const auto it = bvals.find(pa.name);
      const auto [inst, name] =
          std::pair(pa.name.substr(0, pa.name.find('.')), pa.name.substr(pa.name.find('.') + 1));
      if (it == bvals.end()) {
        std::printf("first divergence at t = %s: component %s, port %s: %s in %s, absent in %s\n",
                    format_time(ia.t).c_str(), inst.c_str(), name.c_str(), shown(pa, bytes).c_str(),
                    a_path.c_str(), b_path.c_str());
        return kFailed;
      }
      if (*it->second != bytes) {
        const TracePort& pb = b.header().ports[static_cast<size_t>(b.header().find(pa.name))];
        std::printf("first divergence at t = %s: component %s, port %s\n  %s: %s\n  %s: %s\n",
                    format_time(ia.t).c_str(), inst.c_str(), name.c_str(), a_path.c_str(),
                    shown(pa, bytes).c_str(), b_path.c_str(), shown(pb, *it->second).c_str());
        return kFailed;
      }
      bvals.erase(it);
    }
    if (!bvals.empty()) {
      const auto& [name, bytes] = *bvals.begin();
      const TracePort& pb = b.header().ports[static_cast<size_t>(b.header().find(name))];
      std::printf("first divergence at t = %s: port %s: absent in %s, %s in %s\n",
                  format_time(ia.t).c_str(), name.c_str(), a_path.c_str(),
                  shown(pb, *bytes).c_str(), b_path.c_str());
      return kFailed;
    }
    ++n;
  }
  std::printf("identical: %llu instants\n", static_cast<unsigned long long>(n));
  return kOk;
}

int trace_export(const ExportArgs& a) {
  const bool by_name = !a.csv && !a.hdf5;
  const auto ends = [&](const char* ext) {
    const std::string e = ext;
    return a.out.size() > e.size() && a.out.compare(a.out.size() - e.size(), e.size(), e) == 0;
  };
  const bool hdf5 = a.hdf5 || (by_name && (ends(".h5") || ends(".hdf5")));
  if (by_name && !hdf5 && !ends(".csv"))
    throw SpecError("trace export: say which format: --csv or --hdf5 (or -o FILE.csv, -o FILE.h5)");
  if (hdf5 && a.layout != "wide")
    throw SpecError("--layout " + a.layout + " is for CSV; HDF5 holds every list as a long table");
  if (hdf5 && (a.out.empty() || a.out == "-"))
    throw SpecError("--hdf5 writes a file, not standard output: give -o FILE.h5");
  if (!a.out.empty() && a.out != "-")
    refuse_clobbering({{a.file, "the trace being exported"}},
                      {{a.out, hdf5 ? "the HDF5 file (-o)" : "the CSV (-o)"}});
  const TraceTables t = read_tables(a.file, a.ports);
  if (hdf5)
    write_hdf5(t, a.out);
  else
    write_csv(t, a.layout == "long", a.file, a.out);
  return kOk;
}

}  // namespace tactus::cli
