// Numbers and arrays from Python arguments, checked (TypeError for a wrong type or shape,
// ValueError for a number that is not finite or an integer out of range), and Eigen matrices
// as numpy arrays.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <Eigen/Core>

namespace whipple::python {

namespace py = pybind11;

/// The finite numbers of a float or a 1-D array-like (list, tuple, numpy array) of ints or
/// floats (not bools, complex numbers or strings); with `size`, exactly that many and no scalar.
/// @throws py::type_error naming `what`: not such numbers, not 1-D, another size;
///   py::value_error naming `what` for a number that is not finite.
std::vector<double> numbers_argument(py::handle value, std::string_view what,
                                     std::optional<std::size_t> size = std::nullopt);

/// The finite number of a float, an int or a numpy scalar (or 0-d array) of either.
/// @throws py::type_error naming `what` for anything else (a list, a str, an array of one);
///   py::value_error naming `what` for a number that is not finite.
double number_argument(py::handle value, std::string_view what);

/// The value of an int or a numpy integer (not a bool) in [min, max].
/// @throws py::type_error naming `what` for anything else; py::value_error naming `what` and
///   the range for an integer outside it.
long long integer_argument(py::handle value, std::string_view what, long long min, long long max);

/// The same in [0, max] for the unsigned range of a seed.
std::uint64_t unsigned_argument(py::handle value, std::string_view what, std::uint64_t max);

/// The path of a str or an os.PathLike. @throws py::type_error naming `what` otherwise.
std::string path_argument(py::handle value, std::string_view what);

/// A float64 numpy array of the matrix's shape, a copy.
py::array_t<double> to_numpy(const Eigen::MatrixXd& matrix);

/// A 1-D float64 numpy array, a copy.
py::array_t<double> vector_to_numpy(const Eigen::VectorXd& vector);

}  // namespace whipple::python
