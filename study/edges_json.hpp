// The boundary's edges as the JSON text the database and the MPI rows carry:
// [{"low": 0.5, "high": 0.501, "at_low": "recovered", "at_high": "lifted"}, ...], each push
// in the shortest form that reads back as the same double.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "whipple/study/study_records.hpp"

namespace whipple::study {

std::string edges_json(const std::vector<BoundaryEdge>& edges);

/// @throws std::invalid_argument saying what is wrong with `text`.
std::vector<BoundaryEdge> edges_from_json(const std::string& text);

}  // namespace whipple::study
