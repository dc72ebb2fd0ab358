#include "whipple/animation/page_samples.hpp"

#include "whipple/common/check.hpp"

namespace whipple::animation {

std::vector<std::size_t> page_sample_indices(std::size_t count, std::size_t limit) {
  WHIPPLE_THROW_UNLESS(limit >= 2, "page_sample_indices: limit must be at least 2");
  std::vector<std::size_t> kept;
  if (count == 0) return kept;
  if (count == 1) return {0};
  // With stride k the samples 0, k, ..., k floor((count - 2) / k) and the last make
  // floor((count - 2) / k) + 2 of them, within the limit for k > (count - 2) / (limit - 1).
  const std::size_t stride = (count - 2) / (limit - 1) + 1;
  for (std::size_t i = 0; i + 1 < count; i += stride) kept.push_back(i);
  kept.push_back(count - 1);
  return kept;
}

}  // namespace whipple::animation
