// whipple's exceptions as Python's: refused input (ErrorKind::input: a bad parameter, option,
// file) is ValueError, a computation that could not be completed is RuntimeError; the message
// is the one the whipple command prints.
#include "bindings.hpp"
#include "whipple/common/error.hpp"

namespace whipple::python {

void bind_errors(py::module_&) {
  py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const Error& error) {
      PyErr_SetString(error.kind() == ErrorKind::input ? PyExc_ValueError : PyExc_RuntimeError, error.what());
    }
  });
}

}  // namespace whipple::python
