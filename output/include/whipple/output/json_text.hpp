// whipple's JSON documents as text (the `whipple` command's --json output): every
// floating-point number with 17 significant digits (enough to round-trip any double), keys in
// insertion order.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace whipple::output {

using Json = nlohmann::ordered_json;

/// Serializes `value` with two-space indentation; floats as %.17g, non-finite ones as null.
std::string to_json_text(const Json& value);

}  // namespace whipple::output
