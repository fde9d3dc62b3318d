// `tactus trace export`: a trace as CSV (wide, or long for a list port) or HDF5
// (docs/traces.md). Every number of every selected port is written, or the export is refused
// with a SpecError naming the port and what to do.
#pragma once

#include <string>
#include <vector>

#include "tools/tactus/trace_table.h"

namespace tactus::cli {

struct ExportArgs {
  std::string file;                // the trace (or journal)
  std::vector<std::string> ports;  // "" = every port
  bool csv = false, hdf5 = false;  // neither: from the extension of `out`
  std::string layout = "wide";     // CSV: wide | long
  std::string out;                 // "" or "-" = standard output (CSV only)
};
int trace_export(const ExportArgs& args);

// CSV of `t` to `out` ("" = standard output); `long_layout`: the one list of the one port.
void write_csv(const TraceTables& t, bool long_layout, const std::string& file,
               const std::string& out);
// HDF5 of `t` to `out` (docs/traces.md, "HDF5").
void write_hdf5(const TraceTables& t, const std::string& out);

}  // namespace tactus::cli
