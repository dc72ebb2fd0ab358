// The one base of every exception whipple throws on purpose. Its kind tells a caller whether
// the input was refused (a bad parameter, option, file or output path: the command line's
// exit status 2) or a computation could not be completed on valid input. Every message is one
// line: whatever it quotes (a file's bytes, a path) is made printable (printable_text.hpp).
#pragma once

#include <stdexcept>
#include <string>

#include "whipple/common/printable_text.hpp"

namespace whipple {

enum class ErrorKind {
  input,        ///< the input breaks a documented rule; the message names source, field and rule
  computation,  ///< valid input, but a numerical method did not deliver (no bracket, no convergence)
};

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, const std::string& message) : std::runtime_error(printable(message)), kind_(kind) {}
  ErrorKind kind() const { return kind_; }

 private:
  ErrorKind kind_;
};

/// An input-kind error with a message only: the base of the typed input errors.
class InputError : public Error {
 public:
  explicit InputError(const std::string& message) : Error(ErrorKind::input, message) {}
};

/// A computation-kind error with a message only.
class ComputationError : public Error {
 public:
  explicit ComputationError(const std::string& message) : Error(ErrorKind::computation, message) {}
};

}  // namespace whipple
