// Which samples of a run the animation page holds: all of them up to kMaxPageSamples, else
// every k-th (k the least stride that brings them within the limit) and always the last, which
// for a run that fell is its event at the exact time (whipple/simulation/simulation.hpp), so
// that a page stays small (docs/animation.md, "Size") and its end is the run's.
#pragma once

#include <cstddef>
#include <vector>

namespace whipple::animation {

/// The most samples a page holds: a 60 s run at the default output step of 0.01 s, whole.
inline constexpr std::size_t kMaxPageSamples = 6001;

/// The indices of the kept samples of a run of `count`, increasing: 0, k, 2k, ... and
/// count - 1; at most `limit` (>= 2) of them.
std::vector<std::size_t> page_sample_indices(std::size_t count, std::size_t limit = kMaxPageSamples);

}  // namespace whipple::animation
