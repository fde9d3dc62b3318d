// A trace read whole into tables, laid out by each port's schema (schema.h, SchemaNode): the
// numbers outside any list are the port's fixed leaves, one row per sample; each list (a
// port that is a list, or a list field of a struct) is a long table, one row per element.
// `tactus trace export` (CSV, HDF5) and `tactus plot` read traces through it (docs/traces.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "components/kernel/trace.h"

namespace tactus::cli {

// One number of a row: its flattened name (value.h, Field) and its schema scalar type.
struct Leaf {
  std::string name, scalar;
};

// A list inside a port: `path` is its field ("contacts"; "" when the port is the list itself);
// its leaves are named relative to one element ("p_m[0]", "depth_m", "" for a scalar).
struct ListTable {
  std::string path;
  std::vector<Leaf> leaves;
  std::vector<uint32_t> length;  // per sample of the port: the list's length then
  std::vector<int64_t> time_ns;  // per element row: its sample's time
  std::vector<uint32_t> index;   // per element row: its index in the list
  std::vector<double> values;    // row-major: rows x leaves.size()
  // The flattened name of element `i`'s leaf `k` ("contacts[2].depth_m"), as value.h names it.
  std::string element_name(uint32_t i, size_t k) const;
};

struct PortTable {
  const TracePort* port = nullptr;
  std::vector<Leaf> fixed;       // the leaves outside any list, in schema order
  std::vector<ListTable> lists;  // in schema order
  std::vector<int64_t> time_ns;  // the port's samples: the instants it was recorded at
  std::vector<double> values;    // row-major: samples x fixed.size()
};

struct TraceTables {
  TraceHeader header;
  std::vector<int64_t> instants_ns;  // every instant of the trace
  std::vector<PortTable> ports;      // the selected ones, in the order asked for
  // For each port of `header`: its position in `ports`, or -1 if not selected.
  std::vector<int> selected;
};

// Reads the whole trace. `ports` empty = every port. SpecError naming the port and what to do
// if one is not in the trace, holds text, or a list inside a list (no table holds those);
// SpecError with the file if a value does not match its schema. A note on standard error if
// the trace ends early (a fault, a signal, a cut-off file).
TraceTables read_tables(const std::string& file, const std::vector<std::string>& ports);

// The note on standard error when `r` ended without its end record; nothing if it ended well.
void note_ending(const TraceReader& r, uint64_t instants);

}  // namespace tactus::cli
