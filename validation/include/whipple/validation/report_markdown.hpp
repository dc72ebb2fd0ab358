// report.md and the terminal tables: the same sections, in Markdown and in plain text.
#pragma once

#include <string>

#include "whipple/validation/report.hpp"

namespace whipple::validation {

/// The summary: one Markdown table row per section (checks, least digits, PASS/FAIL); the
/// text the README shows.
std::string summary_markdown(const Report& report);

/// report.md: the date, version, commit, the summary, each section's table with its note,
/// the figures, the notes and the parameters used.
std::string report_markdown(const Report& report);

/// The tables for the terminal, one per section, and the overall result.
std::string report_text(const Report& report);

}  // namespace whipple::validation
