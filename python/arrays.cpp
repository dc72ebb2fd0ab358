#include "arrays.hpp"

#include <cmath>
#include <string>

#include "whipple/common/concat.hpp"
#include "whipple/common/number_text.hpp"

namespace whipple::python {
namespace {

std::string type_name(py::handle value) { return py::str(value.get_type().attr("__name__")).cast<std::string>(); }

/// `value` as numpy sees it, if it is an array of ints or floats (not bools, complex numbers,
/// strings or objects).
py::array real_array(py::handle value, const std::string& name) {
  const auto refuse = [&] { return py::type_error(concat({name, ": expected numbers, got ", type_name(value)})); };
  if (py::isinstance<py::str>(value) || py::isinstance<py::bytes>(value) || value.is_none()) throw refuse();
  py::array array = py::array::ensure(value);
  if (!array) {
    // numpy could not make an array of it; anything but its own refusal (Ctrl-C, memory) goes on
    if (!PyErr_ExceptionMatches(PyExc_TypeError) && !PyErr_ExceptionMatches(PyExc_ValueError))
      throw py::error_already_set();
    PyErr_Clear();
    throw refuse();
  }
  const char kind = array.dtype().kind();
  if (kind != 'i' && kind != 'u' && kind != 'f') throw refuse();
  return array;
}

}  // namespace

std::vector<double> numbers_argument(py::handle value, std::string_view what, std::optional<std::size_t> size) {
  const std::string name(what);
  const auto array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(real_array(value, name));
  if (!array) throw py::error_already_set();
  if (array.ndim() > 1 || (size && array.ndim() != 1))
    throw py::type_error(
        concat({name, ": expected ", size ? std::to_string(*size) + " numbers" : "a number or a 1-D array",
                ", got an array of ", std::to_string(array.ndim()), " dimensions"}));
  std::vector<double> numbers(array.data(), array.data() + array.size());
  if (size && numbers.size() != *size)
    throw py::type_error(
        concat({name, ": expected ", std::to_string(*size), " numbers, got ", std::to_string(numbers.size())}));
  for (double x : numbers)
    if (!std::isfinite(x)) throw py::value_error(concat({name, ": ", format_exact(x), " is not a finite number"}));
  return numbers;
}

double number_argument(py::handle value, std::string_view what) {
  const std::string name(what);
  if (real_array(value, name).ndim() != 0)
    throw py::type_error(concat({name, ": expected a number, got ", type_name(value)}));
  return numbers_argument(value, what).front();
}

namespace {
/// `value` as a Python int in [min, max] (range: "[min, max]" for the message).
py::int_ integer_in(py::handle value, std::string_view what, const py::int_& min, const py::int_& max) {
  const std::string name(what);
  if (py::isinstance<py::bool_>(value) || !py::hasattr(value, "__index__"))  // a float has no __index__
    throw py::type_error(concat({name, ": expected an integer, got ", type_name(value)}));
  const py::int_ integer = py::reinterpret_steal<py::int_>(PyNumber_Index(value.ptr()));
  if (!integer) throw py::error_already_set();
  const auto text = [](const py::int_& i) { return py::str(py::handle(i)).cast<std::string>(); };
  if (integer < min || integer > max)
    throw py::value_error(
        concat({name, ": ", text(integer), " is not an integer in [", text(min), ", ", text(max), "]"}));
  return integer;
}
}  // namespace

long long integer_argument(py::handle value, std::string_view what, long long min, long long max) {
  return integer_in(value, what, py::int_(min), py::int_(max)).cast<long long>();
}

std::uint64_t unsigned_argument(py::handle value, std::string_view what, std::uint64_t max) {
  return integer_in(value, what, py::int_(0), py::int_(max)).cast<std::uint64_t>();
}

std::string path_argument(py::handle value, std::string_view what) {
  if (!py::isinstance<py::str>(value) && !py::hasattr(value, "__fspath__"))
    throw py::type_error(concat({std::string(what), ": expected a path (str or os.PathLike), got ", type_name(value)}));
  py::object path = py::module_::import("os").attr("fspath")(value);
  if (!py::isinstance<py::str>(path))
    throw py::type_error(concat({std::string(what), ": expected a path as str, got ", type_name(path)}));
  return path.cast<std::string>();
}

py::array_t<double> vector_to_numpy(const Eigen::VectorXd& vector) {
  py::array_t<double> array(vector.size());
  std::copy(vector.data(), vector.data() + vector.size(), array.mutable_data());
  return array;
}

py::array_t<double> to_numpy(const Eigen::MatrixXd& matrix) {
  py::array_t<double> array({matrix.rows(), matrix.cols()});
  auto view = array.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < matrix.rows(); ++i)
    for (Eigen::Index j = 0; j < matrix.cols(); ++j) view(i, j) = matrix(i, j);
  return array;
}

}  // namespace whipple::python
