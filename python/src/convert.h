// Port values between their canonical bytes and Python objects, by schema (kernel/schema.h):
// a struct is a dict, a fixed array or list of scalars a 1-D numpy array of the scalar's dtype,
// another array or list a Python list, text a str, a scalar an int, float or bool.
#pragma once

#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "components/kernel/bytes.h"
#include "components/kernel/schema.h"

namespace tactus::python {

// numpy's dtype string for a schema scalar ("f64" -> "<f8", "bool" -> "?").
std::string dtype_of(const std::string& scalar);
// A 1-D numpy array of `n` elements of the schema scalar `scalar`, uninitialised.
pybind11::array scalar_array(const std::string& scalar, size_t n);
// Bytes read from `r` as laid out by `n`; DecodeError if they are not one such value.
pybind11::object to_python(const SchemaNode& n, ByteReader& r);
// `obj` written as laid out by `n`; ValueError or TypeError naming `path` (the field, "" for
// the whole value) and what was expected.
void from_python(const SchemaNode& n, pybind11::handle obj, const std::string& path, ByteWriter& w);

}  // namespace tactus::python
