#include "nearest_name.hpp"

#include <algorithm>
#include <cassert>
#include <cctype>
#include <cstddef>
#include <functional>
#include <numeric>
#include <utility>
#include <vector>

namespace whipple {

namespace {

template <typename Equal>
std::size_t edit_distance(std::string_view a, std::string_view b, Equal equal) {
  // One row of the dynamic-programming table at a time.
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitute = diagonal + (equal(a[i - 1], b[j - 1]) ? 0 : 1);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitute});
    }
  }
  return row[b.size()];
}

bool same_letter(char x, char y) {
  return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
}

}  // namespace

std::string_view nearest_name(std::string_view name, std::span<const std::string_view> candidates) {
  assert(!candidates.empty());  // the callers pass fixed tables of accepted names
  const auto cost = [&](std::string_view candidate) {
    return std::pair{edit_distance(name, candidate, same_letter),
                     edit_distance(name, candidate, std::equal_to<char>{})};
  };
  return *std::min_element(candidates.begin(), candidates.end(),
                           [&](std::string_view x, std::string_view y) { return cost(x) < cost(y); });
}

}  // namespace whipple
