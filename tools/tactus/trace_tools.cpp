// `tactus trace diff` and `tactus trace export`: read trace files through their schemas.
#include <cstdio>
#include <map>
#include <optional>

#include "components/kernel/file_roles.h"
#include "components/kernel/output_file.h"
#include "components/kernel/trace.h"
#include "tools/tactus/commands.h"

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

// A note on standard error if `r` ended without its end record: a fault, a signal, or a file
// cut off (SIGKILL, a full disk); what came before is whole (checked).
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

std::string seconds(Time t) {
  std::string s = format_time(t);
  return s.substr(0, s.size() - 2);  // drop " s"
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

int trace_export(const std::string& file, const std::vector<std::string>& ports,
                 const std::string& out_path) {
  TraceReader r(file);
  const auto& h = r.header();
  std::vector<int> selected;  // trace port indices, in column order
  if (ports.empty()) {
    for (size_t i = 0; i < h.ports.size(); ++i) selected.push_back(static_cast<int>(i));
  } else {
    for (const auto& p : ports) {
      const int i = h.find(p);
      if (i < 0) {
        std::string known;
        for (const auto& q : h.ports) known += (known.empty() ? "" : ", ") + q.name;
        throw SpecError("--ports: '" + p + "' is not in " + file + "; it holds: " + known);
      }
      selected.push_back(i);
    }
  }
  // Columns come from each port's first value; values are held until the port next changes.
  std::vector<std::vector<std::string>> columns(h.ports.size());
  std::vector<std::vector<std::string>> held(h.ports.size());
  std::optional<OutputFile> out;  // standard output if none
  if (!out_path.empty() && out_path != "-") {
    refuse_clobbering({{file, "the trace being exported"}}, {{out_path, "the CSV (-o)"}});
    out.emplace(out_path, OutputFile::Mode::kWhole, "CSV");
  }
  auto emit = [&](std::string line) {
    line += '\n';
    if (out) {
      out->append(line);
      out->end_record();
    } else {
      std::fwrite(line.data(), 1, line.size(), stdout);
    }
  };
  uint64_t instants = 0;
  std::vector<TraceInstant> buffered;
  TraceInstant in;
  bool header_done = false;
  auto write_header = [&] {
    std::string line = "t_s";
    for (int i : selected)
      for (const auto& c : columns[static_cast<size_t>(i)]) line += "," + c;
    emit(std::move(line));
    header_done = true;
  };
  auto write_row = [&](const TraceInstant& inst) {
    for (const auto& [port, bytes] : inst.values) {
      const auto f = fields_of(h.ports[port], bytes);
      auto& cells = held[port];
      cells.assign(columns[port].size(), "");
      for (size_t k = 0; k < f.size() && k < cells.size(); ++k)
        cells[k] = format_number(f[k].value);
    }
    std::string line = seconds(inst.t);
    for (int i : selected) {
      const auto& cells = held[static_cast<size_t>(i)];
      for (size_t k = 0; k < columns[static_cast<size_t>(i)].size(); ++k)
        line += "," + (k < cells.size() ? cells[k] : "");
    }
    emit(std::move(line));
  };
  auto all_known = [&] {
    for (int i : selected)
      if (columns[static_cast<size_t>(i)].empty()) return false;
    return true;
  };
  try {
    while (r.next(in)) {
      ++instants;
      for (const auto& [port, bytes] : in.values)
        if (columns[port].empty())
          for (const auto& f : fields_of(h.ports[port], bytes))
            columns[port].push_back(h.ports[port].name + (f.name.empty() ? "" : "." + f.name));
      if (header_done) {
        write_row(in);
        continue;
      }
      buffered.push_back(in);
      if (all_known()) {
        write_header();
        for (const auto& b : buffered) write_row(b);
        buffered.clear();
      }
    }
    if (!header_done) {
      write_header();
      for (const auto& b : buffered) write_row(b);
    }
  } catch (const DecodeError& e) {
    throw SpecError(SourceLoc{file},
                    std::string("a value does not match its port's schema: ") + e.what());
  }
  if (out)
    out->close();
  else
    flush_standard_output("CSV");
  note_ending(r, instants);
  return kOk;
}

}  // namespace tactus::cli
