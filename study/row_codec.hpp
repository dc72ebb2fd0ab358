// A study's rows as bytes and back, exactly (every double's 8 bytes as they are): what MPI
// ranks send to rank 0, the rows of a chunk one after another. The bytes are in the machine's
// own order and layout: the ranks of a study run the same whipple build on one architecture.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "worker_pool.hpp"

namespace whipple::study {

/// `row` appended to `bytes`.
void append_row(const Row& row, std::string& bytes);

/// Every row of `bytes` (rows append_row wrote, one after another) appended to `rows`.
/// @throws ComputationError for bytes append_row did not write.
void decode_rows(std::string_view bytes, std::vector<Row>& rows);

}  // namespace whipple::study
