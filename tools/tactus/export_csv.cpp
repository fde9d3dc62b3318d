// CSV of trace tables: the wide layout (a row per instant, list ports padded to their longest
// list) and the long layout (a row per list element).
#include <cstdio>
#include <optional>

#include "components/kernel/error.h"
#include "components/kernel/output_file.h"
#include "components/kernel/value.h"
#include "tools/tactus/trace_export.h"

namespace tactus::cli {
namespace {

class CsvOut {
 public:
  explicit CsvOut(const std::string& path) {
    if (path.empty() || path == "-") return;
    file_.emplace(path, OutputFile::Mode::kWhole, "CSV");
  }
  void line(std::string s) {
    s += '\n';
    if (file_) {
      file_->append(s);
      file_->end_record();
    } else {
      std::fwrite(s.data(), 1, s.size(), stdout);
    }
  }
  void close() {
    if (file_)
      file_->close();
    else
      flush_standard_output("CSV");
  }

 private:
  std::optional<OutputFile> file_;
};

std::string seconds(int64_t ns) {
  std::string s = format_time(Time{ns});
  return s.substr(0, s.size() - 2);  // drop " s"
}

std::string column(const PortTable& p, const std::string& leaf) {
  return p.port->name + (leaf.empty() ? "" : "." + leaf);
}

uint32_t longest(const ListTable& l) {
  uint32_t n = 0;
  for (const uint32_t k : l.length) n = std::max(n, k);
  return n;
}

void write_wide(const TraceTables& t, CsvOut& out) {
  std::string head = "t_s";
  for (const PortTable& p : t.ports) {
    for (const Column& f : p.fixed) head += "," + column(p, f.name);
    for (const ListTable& l : p.lists)
      for (uint32_t i = 0, n = longest(l); i < n; ++i)
        for (size_t k = 0; k < l.leaves.size(); ++k) head += "," + column(p, l.element_name(i, k));
  }
  out.line(std::move(head));
  // Per port: the next sample, and the one held (-1: none yet); per list: its first row.
  std::vector<size_t> next(t.ports.size(), 0);
  std::vector<long> held(t.ports.size(), -1);
  std::vector<std::vector<size_t>> first(t.ports.size()), row_of(t.ports.size());
  for (size_t p = 0; p < t.ports.size(); ++p) {
    first[p].assign(t.ports[p].lists.size(), 0);
    row_of[p].assign(t.ports[p].lists.size(), 0);
  }
  for (const int64_t now : t.instants_ns) {
    std::string line = seconds(now);
    for (size_t p = 0; p < t.ports.size(); ++p) {
      const PortTable& pt = t.ports[p];
      if (next[p] < pt.time_ns.size() && pt.time_ns[next[p]] == now) {
        if (held[p] >= 0)
          for (size_t l = 0; l < pt.lists.size(); ++l)
            row_of[p][l] += pt.lists[l].length[static_cast<size_t>(held[p])];
        held[p] = static_cast<long>(next[p]++);
      }
      for (const Column& c : pt.fixed)
        line += "," + (held[p] < 0 ? std::string()
                                   : format_number(c.number(static_cast<size_t>(held[p]))));
      for (size_t l = 0; l < pt.lists.size(); ++l) {
        const ListTable& lt = pt.lists[l];
        const uint32_t n = held[p] < 0 ? 0 : lt.length[static_cast<size_t>(held[p])];
        for (uint32_t i = 0, max = longest(lt); i < max; ++i)
          for (const Column& c : lt.leaves)
            line += "," + (i < n ? format_number(c.number(row_of[p][l] + i)) : std::string());
      }
    }
    out.line(std::move(line));
  }
}

std::string list_ports(const TraceTables& t) {
  std::string s;
  for (const PortTable& p : t.ports)
    if (!p.lists.empty()) s += (s.empty() ? "" : ", ") + p.port->name;
  return s.empty() ? "none" : s;
}

// The one list a long table holds; SpecError naming the port and what to do if there is none.
const ListTable& long_list(const TraceTables& t, const std::string& file) {
  if (t.ports.size() != 1)
    throw SpecError(
        "--layout long writes the list of one port: name it with --ports PORT (the "
        "ports of " +
        file + " that hold a list: " + list_ports(t) + ")");
  const PortTable& p = t.ports.front();
  if (p.lists.empty())
    throw SpecError("--layout long: port " + p.port->name + " (schema " + p.port->schema +
                    ") holds no list; export it with --layout wide");
  if (p.lists.size() > 1 || !p.fixed.empty()) {
    std::string others;
    for (const Column& f : p.fixed) others += (others.empty() ? "" : ", ") + f.name;
    for (size_t l = 1; l < p.lists.size(); ++l)
      others += (others.empty() ? "" : ", ") + p.lists[l].path;
    throw SpecError("--layout long: port " + p.port->name + " (schema " + p.port->schema +
                    ") holds more than its list " + p.lists.front().path + " (also: " + others +
                    "), which a long table cannot hold; export it with "
                    "--layout wide, or as HDF5 (--hdf5)");
  }
  return p.lists.front();
}

void write_long(const ListTable& l, CsvOut& out) {
  std::string head = "time_ns,index";
  for (const Column& f : l.leaves) head += "," + (f.name.empty() ? std::string("value") : f.name);
  out.line(std::move(head));
  for (size_t row = 0; row < l.time_ns.size(); ++row) {
    std::string line = std::to_string(l.time_ns[row]) + "," + std::to_string(l.index[row]);
    for (const Column& c : l.leaves) line += "," + format_number(c.number(row));
    out.line(std::move(line));
  }
}

}  // namespace

void write_csv(const TraceTables& t, bool long_layout, const std::string& file,
               const std::string& out_path) {
  const ListTable* list = long_layout ? &long_list(t, file) : nullptr;
  CsvOut out(out_path);
  if (list)
    write_long(*list, out);
  else
    write_wide(t, out);
  out.close();
}

}  // namespace tactus::cli
