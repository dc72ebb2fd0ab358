#include "python_error.hpp"

#include <utility>

namespace whipple::python {

void PythonError::keep() {
  if (error_) {
    PyErr_Clear();
  } else {
    error_.emplace();
  }
}

void PythonError::raise() {
  if (!error_) return;
  py::error_already_set error = std::move(*error_);
  error_.reset();
  throw error;
}

bool InterruptPoll::operator()() {
  const auto now = std::chrono::steady_clock::now();
  if (now < next) return false;
  next = now + std::chrono::milliseconds(50);
  if (_Py_IsFinalizing()) return true;  // a daemon thread's interpreter is gone: stop, no GIL to take
  py::gil_scoped_acquire acquire;
  if (PyErr_CheckSignals() == 0) return false;
  error->keep();
  return true;
}

void warn_each(const std::vector<std::string>& warnings) {
  if (warnings.empty()) return;
  const py::object warn = py::module_::import("warnings").attr("warn");
  for (const std::string& warning : warnings) warn(warning);
}

}  // namespace whipple::python
