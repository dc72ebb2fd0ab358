// The guard every SUNDIALS callback (IDA's) runs its C++ body in: no exception
// ever crosses into C. SUNDIALS' convention: 0 ok, > 0 recoverable (IDA retries with a
// smaller step), < 0 stop.
#pragma once

#include <exception>
#include <stdexcept>
#include <string>

namespace whipple {

/// Thrown by a residual or right-hand side to ask its integrator (IDA, or the explicit one of
/// erk_integrator.hpp) for a retry with a smaller step (e.g. a state where the model cannot
/// be evaluated, reached by a too-long step).
class RecoverableCallbackError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Holds the first exception a callback caught, for the caller of IDA to report.
struct CallbackErrorSlot {
  std::exception_ptr error;  ///< first unrecoverable exception caught, or null
};

/// The message of a caught exception (as what() gives it).
inline std::string exception_text(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "unknown exception";
  }
}

/// How a call that advances an integrator ended.
enum class AdvanceOutcome {
  reached,  ///< arrived at the requested time (or took the requested step)
  root,     ///< stopped at a root of the root function (roots_found() says which)
  failed,   ///< the integrator gave up (failure_message() has its message)
};

/// Runs `body` (returning void) and maps its outcome to a SUNDIALS return code:
/// 0 on success, 1 on RecoverableCallbackError, -1 on any other exception (stored in `slot`).
template <class Body>
int guarded_callback(CallbackErrorSlot& slot, Body&& body) noexcept {
  try {
    body();
    return 0;
  } catch (const RecoverableCallbackError&) {
    return 1;
  } catch (...) {
    if (!slot.error) slot.error = std::current_exception();
    return -1;
  }
}

}  // namespace whipple
