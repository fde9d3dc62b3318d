// A trace file (kernel/trace.h) as tables of numpy columns, one per port: a row per instant
// the port was recorded, `time_ns` then the port's fields flattened ("x", "p_m[2]",
// "status.light"; "value" for a scalar). A list (a variable-length port such as world.contacts)
// is a long table: a row per element, `time_ns`, `index` (the element's position in the list),
// then the element's fields. A port that is only a list (or a struct of one list) is that long
// table; a port with fields besides its lists keeps them in its own table and each list is
// the table "PORT.FIELD". A list inside a list is refused, naming the port: nothing is cut.
// The tables are read by the command line's reader (tools/tactus/trace_table.h), typed.
#pragma once

#include <string>

#include <pybind11/pybind11.h>

namespace tactus::python {

// {"tables": [(name, [(column, numpy array), ...]), ...], "ports": {port: {type, schema,
// unit, frame, tables}}, "header": {...}, "footer": {...} or None}; SpecError (a bad file)
// or DecodeError as the kernel raises them.
pybind11::dict read_trace_tables(const std::string& path);

}  // namespace tactus::python
