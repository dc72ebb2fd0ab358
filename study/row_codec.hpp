// A study's row as text and back, exactly (numbers in nlohmann's shortest round-trip form,
// infinities and NaN as text): what MPI ranks send to rank 0.
#pragma once

#include <string>

#include "worker_pool.hpp"

namespace whipple::study {

std::string encode_row(const Row& row);

/// @throws ComputationError for text encode_row did not write.
Row decode_row(const std::string& text);

}  // namespace whipple::study
