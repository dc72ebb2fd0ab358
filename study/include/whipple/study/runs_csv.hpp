// A study's runs as CSV (`whipple study export`).
#pragma once

#include <string>
#include <vector>

#include "whipple/study/study_records.hpp"

namespace whipple::study {

/// The header: each column of the runs named with its unit (for example "speed [m/s]").
std::string runs_csv_header();

/// One run's line: numbers with 17 significant digits, empty fields for absent values,
/// "nan" for a NaN, text fields quoted (RFC 4180) where they hold a comma, a quote or a line
/// break.
std::string runs_csv_row(const RunRecord& run);

/// The header, then one line per run in the order given.
std::string runs_csv(const std::vector<RunRecord>& runs);

}  // namespace whipple::study
