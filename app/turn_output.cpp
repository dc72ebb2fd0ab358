#include "turn_output.hpp"

#include <cmath>
#include <string>

#include "text_format.hpp"
#include "usage_error.hpp"
#include "whipple/common/concat.hpp"

namespace whipple::app {

void throw_usage_error(std::string_view command, const TurnRequestError& error, std::span<const OptionName> options) {
  const std::string_view message = error.what();
  for (const auto& [quantity, option] : options) {
    if (message.starts_with(quantity)) throw UsageError(concat({command, " ", option, ": ", message}));
  }
  throw UsageError(concat({command, ": ", message}));
}

std::string complex_text(std::complex<double> z) {
  return concat({text_number(z.real()), std::signbit(z.imag()) ? " - " : " + ", text_number(std::abs(z.imag())), "i"});
}

}  // namespace whipple::app
