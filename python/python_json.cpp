#include "python_json.hpp"

#include <string>
#include <vector>

#include <pybind11/numpy.h>

namespace whipple::python {
namespace {

/// The shape of `value` if it is a rectangular array of numbers (depth >= 1), else empty.
std::vector<py::ssize_t> numeric_shape(const output::Json& value) {
  if (!value.is_array() || value.empty()) return {};
  if (value.front().is_number()) {
    for (const output::Json& item : value)
      if (!item.is_number()) return {};
    return {static_cast<py::ssize_t>(value.size())};
  }
  const std::vector<py::ssize_t> inner = numeric_shape(value.front());
  if (inner.empty()) return {};
  for (const output::Json& item : value)
    if (numeric_shape(item) != inner) return {};
  std::vector<py::ssize_t> shape = {static_cast<py::ssize_t>(value.size())};
  shape.insert(shape.end(), inner.begin(), inner.end());
  return shape;
}

void flatten(const output::Json& value, std::vector<double>& out) {
  if (value.is_number()) {
    out.push_back(value.get<double>());
    return;
  }
  for (const output::Json& item : value) flatten(item, out);
}

}  // namespace

py::object to_python(const output::Json& document) {
  switch (document.type()) {
    case output::Json::value_t::object: {
      py::dict dict;
      for (const auto& [key, item] : document.items()) dict[py::str(key)] = to_python(item);
      return dict;
    }
    case output::Json::value_t::array: {
      const std::vector<py::ssize_t> shape = numeric_shape(document);
      if (!shape.empty()) {
        std::vector<double> values;
        flatten(document, values);
        py::array_t<double> array(shape);
        std::copy(values.begin(), values.end(), array.mutable_data());
        return array;
      }
      py::list list;
      for (const output::Json& item : document) list.append(to_python(item));
      return list;
    }
    case output::Json::value_t::string:
      return py::str(document.get<std::string>());
    case output::Json::value_t::boolean:
      return py::bool_(document.get<bool>());
    case output::Json::value_t::number_integer:
      return py::int_(document.get<long long>());
    case output::Json::value_t::number_unsigned:
      return py::int_(document.get<unsigned long long>());
    case output::Json::value_t::number_float:
      return py::float_(document.get<double>());
    default:
      return py::none();
  }
}

namespace {

/// Deeper than any description or parameter set, and far from the stack's end (a list that
/// contains itself would otherwise recurse without end).
constexpr int kMaxDepth = 100;

output::Json json_at_depth(py::handle value, std::string_view what, int depth) {
  if (depth > kMaxDepth)
    throw py::value_error(std::string(what) + ": nested more than " + std::to_string(kMaxDepth) + " levels deep");
  if (value.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value)) {
    int overflow = 0;
    const long long integer = PyLong_AsLongLongAndOverflow(value.ptr(), &overflow);
    if (overflow == 0) return integer;
    const double number = PyLong_AsDouble(value.ptr());  // beyond 64 bits: as a JSON text of it reads
    if (number == -1.0 && PyErr_Occurred()) {
      PyErr_Clear();
      throw py::value_error(std::string(what) + ": an int too large for a double");
    }
    return number;
  }
  if (py::isinstance<py::float_>(value)) return value.cast<double>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::dict>(value)) {
    output::Json object = output::Json::object();
    for (const auto& [key, item] : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(key))
        throw py::type_error(std::string(what) + ": a key is not a str: " + py::repr(key).cast<std::string>());
      const std::string name = key.cast<std::string>();
      object[name] = json_at_depth(item, std::string(what) + "[" + name + "]", depth + 1);
    }
    return object;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value) || py::isinstance<py::array>(value)) {
    output::Json array = output::Json::array();
    for (const py::handle item : value) array.push_back(json_at_depth(item, what, depth + 1));
    return array;
  }
  // numpy scalars (numpy.float64 is a float; numpy.int64 is not an int)
  if (py::hasattr(value, "dtype") && py::hasattr(value, "item"))
    return json_at_depth(value.attr("item")(), what, depth + 1);
  throw py::type_error(std::string(what) + ": " + py::str(value.get_type().attr("__name__")).cast<std::string>() +
                       " is not a JSON value (dict, list, float, int, bool, str or None)");
}

}  // namespace

output::Json to_json(py::handle value, std::string_view what) { return json_at_depth(value, what, 0); }

}  // namespace whipple::python
