#include "whipple/output/json_text.hpp"

#include <algorithm>
#include <cmath>

#include "whipple/common/number_text.hpp"

namespace whipple::output {
namespace {

std::string number_text(double x) {
  if (!std::isfinite(x)) return "null";  // JSON has no NaN or infinity
  return format_exact(x);
}

void write(const Json& value, int depth, std::string& out) {
  const std::string indent(2 * (depth + 1), ' ');
  const std::string closing_indent(2 * depth, ' ');
  switch (value.type()) {
    case Json::value_t::object: {
      if (value.empty()) {
        out += "{}";
        return;
      }
      out += "{\n";
      bool first = true;
      for (const auto& [key, item] : value.items()) {
        if (!first) out += ",\n";
        first = false;
        out += indent + Json(key).dump() + ": ";
        write(item, depth + 1, out);
      }
      out += "\n" + closing_indent + "}";
      return;
    }
    case Json::value_t::array: {
      if (value.empty()) {
        out += "[]";
        return;
      }
      // Arrays of numbers (matrix rows, eigenvalue lists) stay on one line.
      const bool flat =
          std::all_of(value.begin(), value.end(), [](const Json& e) { return e.is_number() || e.is_null(); });
      out += flat ? "[" : "[\n";
      bool first = true;
      for (const auto& item : value) {
        if (!first) out += flat ? ", " : ",\n";
        first = false;
        if (!flat) out += indent;
        write(item, depth + 1, out);
      }
      out += flat ? "]" : "\n" + closing_indent + "]";
      return;
    }
    case Json::value_t::number_float:
      out += number_text(value.get<double>());
      return;
    default:
      out += value.dump();  // strings (escaped), integers, booleans, null
  }
}

}  // namespace

std::string to_json_text(const Json& value) {
  std::string out;
  write(value, 0, out);
  out += '\n';
  return out;
}

}  // namespace whipple::output
