// "Did you mean ...?" for unknown names in parameter files.
#pragma once

#include <span>
#include <string_view>

namespace whipple {

/// The candidate closest to `name` by edit distance (Levenshtein, insert/delete/substitute
/// cost 1), comparing case-insensitively first and case-sensitively to break ties, so that
/// "irxx" suggests "IRxx". The first such candidate if several tie. `candidates` not empty.
std::string_view nearest_name(std::string_view name, std::span<const std::string_view> candidates);

}  // namespace whipple
