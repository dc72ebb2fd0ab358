// report.json: every number of the report, machine-readable.
#pragma once

#include <string>

#include "whipple/validation/report.hpp"

namespace whipple::validation {

/// {"whipple_version", "commit", "date", "pass", "sections": [{"name", "note", "pass",
///  "checks": [{"quantity", "paper", "whipple", "digits", "threshold", "pass"}]}],
///  "figures": [file names], "notes": [...]}; "paper" is null where the paper prints no
/// value, "whipple" null where whipple could not compute it. Numbers round-trip exactly.
std::string report_json(const Report& report);

}  // namespace whipple::validation
