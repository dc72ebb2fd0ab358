// What a long computation run with the GIL released needs from Python: the first Python
// exception raised in its callbacks (an inputs function, Ctrl-C), kept and raised again when
// the computation returns, and the poll that turns Ctrl-C into that exception; and the
// library's warning lines as Python warnings.
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>

namespace whipple::python {

namespace py = pybind11;

/// The first Python exception of a computation's callbacks. Touched only with the GIL held.
class PythonError {
 public:
  /// Keeps the exception of Python's error indicator (clearing it) if none is kept yet, and
  /// clears it otherwise.
  void keep();
  bool kept() const { return error_.has_value(); }
  /// Raises the kept exception, if any.
  void raise();

 private:
  std::optional<py::error_already_set> error_;
};

/// Polls Python's signal handlers (Ctrl-C: KeyboardInterrupt) at most every 50 ms, taking the
/// GIL only then; true when one raised, its exception kept in `error`, and when the
/// interpreter is shutting down.
struct InterruptPoll {
  std::shared_ptr<PythonError> error;
  std::chrono::steady_clock::time_point next = std::chrono::steady_clock::now();

  bool operator()();
};

/// One UserWarning (warnings.warn) for each line, with the GIL held.
/// @throws py::error_already_set if the warnings filter turns one into an error
void warn_each(const std::vector<std::string>& warnings);

}  // namespace whipple::python
