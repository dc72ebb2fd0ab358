#include "contact_forces_output.hpp"

#include <cstdio>
#include <utility>

#include "text_format.hpp"

namespace whipple::app {

std::string contact_forces_text(const ContactForces<double>& forces, std::string_view indent) {
  const int label = 9 - static_cast<int>(indent.size());  // the wheel's name, columns unmoved
  const std::string prefix(indent);
  std::string out = prefix + "contact forces [N], in each wheel's heading frame:\n";
  char line[160];
  std::snprintf(line, sizeof line, "%s%-*s %24s %24s %24s\n", prefix.c_str(), label, "", "longitudinal", "lateral",
                "normal");
  out += line;
  for (const auto& [name, F] : {std::pair{"rear", forces.rear}, std::pair{"front", forces.front}}) {
    std::snprintf(line, sizeof line, "%s%-*s %24s %24s %24s\n", prefix.c_str(), label, name,
                  text_number(F.longitudinal).c_str(), text_number(F.lateral).c_str(), text_number(F.normal).c_str());
    out += line;
  }
  return out;
}

}  // namespace whipple::app
