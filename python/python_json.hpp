// Between whipple's JSON documents (whipple/output/) and Python objects: a document becomes
// dicts, lists, floats, ints, bools, str and None, with every rectangular array of numbers a
// numpy array of float64 (a matrix, a list of matrices); and a Python value becomes JSON.
#pragma once

#include <string_view>

#include <pybind11/pybind11.h>

#include "whipple/output/json_text.hpp"

namespace whipple::python {

namespace py = pybind11;

/// The document as Python objects: null is None; a number is the double the document holds
/// (infinite or NaN too, which its text would write as null).
py::object to_python(const output::Json& document);

/// A Python value (dict with str keys, list or tuple, float, int, bool, str, None) as JSON.
/// @throws py::type_error naming `what` for anything else; py::value_error for nesting deeper
///   than 100 levels (a list that contains itself) and an int beyond the range of a double.
output::Json to_json(py::handle value, std::string_view what);

}  // namespace whipple::python
