// A study's runs as CSV (`whipple study export`).
#pragma once

#include <string>
#include <vector>

#include "whipple/study/study_records.hpp"

namespace whipple::study {

/// The run rows as CSV: a header naming each column with its unit (for example
/// "speed [m/s]"), then one row per run in index order, numbers with 17 significant digits,
/// empty fields for absent values, "nan" for a NaN, text fields quoted (RFC 4180) where they
/// hold a comma, a quote or a line break.
std::string runs_csv(const std::vector<RunRecord>& runs);

}  // namespace whipple::study
