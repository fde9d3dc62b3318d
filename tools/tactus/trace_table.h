// A trace read whole into tables, laid out by each port's schema (schema.h, SchemaNode): the
// leaves outside any list are the port's fixed columns, one row per sample; each list (a
// port that is a list, or a list field of a struct) is a long table, one row per element.
// Columns keep their schema's type (the values' canonical bytes) or hold text. The one reader
// of traces into tables: `tactus trace export` (CSV, HDF5) and `tactus plot` read numbers
// through read_tables(file, ports) (docs/traces.md), the Python module's read_trace typed
// columns and text through read_tables(file, request) (docs/python.md).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "components/kernel/trace.h"

namespace tactus::cli {

// One column: a number leaf (schema scalar `scalar`, each row's value in its canonical bytes)
// or text (`scalar` ""). `name` is the leaf's flattened name (value.h, Field) relative to its
// table: "p_m[0]", "depth_m"; "" for a port or list element that is one scalar or text.
struct Column {
  std::string name, scalar;
  size_t size = 0;                // numbers: the bytes of one row
  std::vector<uint8_t> bytes;     // numbers: rows x size
  std::vector<std::string> text;  // text: one per row
  // Row `row`'s number as a double (read_scalar).
  double number(size_t row) const;
};

// A list inside a port: `path` is its field ("contacts"; "" when the port is the list itself);
// its leaves are named relative to one element.
struct ListTable {
  std::string path;
  std::vector<Column> leaves;
  std::vector<uint32_t> length;  // per sample of the port: the list's length then
  std::vector<int64_t> time_ns;  // per element row: its sample's time
  std::vector<uint32_t> index;   // per element row: its index in the list
  // The flattened name of element `i`'s leaf `k` ("contacts[2].depth_m"), as value.h names it.
  std::string element_name(uint32_t i, size_t k) const;
};

struct PortTable {
  const TracePort* port = nullptr;
  std::vector<Column> fixed;     // the leaves outside any list, in schema order
  std::vector<ListTable> lists;  // in schema order
  std::vector<int64_t> time_ns;  // the port's samples: the instants it was recorded at
};

struct TraceTables {
  TraceHeader header;
  std::vector<int64_t> instants_ns;  // every instant of the trace
  std::vector<PortTable> ports;      // the selected ones, in the order asked for
  // For each port of `header`: its position in `ports`, or -1 if not selected.
  std::vector<int> selected;
  // How the trace ended (TraceReader): its end record, a fault, or cut off at a byte offset.
  std::optional<TraceReader::Footer> footer;
  std::optional<std::string> fault;
  std::optional<uint64_t> cut_off;
};

struct TableRequest {
  std::vector<std::string> ports;  // the ports to read, by name; empty = every port in order
  bool text = false;               // text leaves as text columns; false: refused
  // The message of the SpecError refusing what no table holds in port `p` at `path` (inside
  // a list, relative to its element): a list inside a list (`nested`), or text if not `text`.
  std::function<std::string(const TracePort& p, bool nested, const std::string& path)> refuse;
};

// Reads the whole trace. SpecError "--ports: 'x' is not in FILE; it holds: ..." for a port
// not in the trace; SpecError by `refuse` before any instant is read; DecodeError if a value
// does not match its schema; SpecError from TraceReader if the file is damaged.
TraceTables read_tables(const std::string& file, const TableRequest& request);

// The command line's tables (`ports` empty = every port): no text, refused naming the port and
// what to do (as a list inside a list); SpecError with the file if a value does not match its
// schema. A note on standard error if the trace ends early (a fault, a signal, a cut-off file).
TraceTables read_tables(const std::string& file, const std::vector<std::string>& ports);

// The note on standard error when `r` ended without its end record; nothing if it ended well.
void note_ending(const TraceReader& r, uint64_t instants);

}  // namespace tactus::cli
