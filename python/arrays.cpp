#include "python/arrays.hpp"

#include <cmath>
#include <string>

#include "whipple/common/concat.hpp"
#include "whipple/common/number_text.hpp"

namespace whipple::python {
namespace {

std::string type_name(py::handle value) { return py::str(value.get_type().attr("__name__")).cast<std::string>(); }

}  // namespace

std::vector<double> numbers_argument(py::handle value, std::string_view what, std::optional<std::size_t> size) {
  const std::string name(what);
  if (py::isinstance<py::str>(value) || py::isinstance<py::bytes>(value) || value.is_none())
    throw py::type_error(concat({name, ": expected numbers, got ", type_name(value)}));
  auto array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!array) {
    PyErr_Clear();
    throw py::type_error(concat({name, ": expected numbers, got ", type_name(value)}));
  }
  if (array.ndim() > 1 || (size && array.ndim() != 1))
    throw py::type_error(concat({name, ": expected ", size ? std::to_string(*size) + " numbers" : "a number or a 1-D array",
                                 ", got an array of ", std::to_string(array.ndim()), " dimensions"}));
  std::vector<double> numbers(array.data(), array.data() + array.size());
  if (size && numbers.size() != *size)
    throw py::type_error(concat({name, ": expected ", std::to_string(*size), " numbers, got ", std::to_string(numbers.size())}));
  for (double x : numbers)
    if (!std::isfinite(x)) throw py::value_error(concat({name, ": ", format_exact(x), " is not a finite number"}));
  return numbers;
}

double number_argument(py::handle value, std::string_view what) {
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value) ||
      (py::isinstance<py::array>(value) && value.cast<py::array>().ndim() != 0))
    throw py::type_error(concat({std::string(what), ": expected a number, got ", type_name(value)}));
  return numbers_argument(value, what).front();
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
