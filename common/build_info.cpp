#include "whipple/common/build_info.hpp"

#include <ctime>

#include "whipple/common/version.hpp"

namespace whipple {

std::string whipple_version() { return WHIPPLE_VERSION; }

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  ::gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

}  // namespace whipple
