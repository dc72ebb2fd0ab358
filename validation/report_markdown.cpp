#include "whipple/validation/report_markdown.hpp"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "report_cells.hpp"
#include "whipple/common/concat.hpp"

namespace whipple::validation {
namespace {

std::size_t passed(const Section& section) {
  return static_cast<std::size_t>(
      std::count_if(section.checks.begin(), section.checks.end(), [](const Check& c) { return c.pass; }));
}

std::string table_row(const std::vector<std::string>& cells) {
  std::string row = "|";
  for (const std::string& cell : cells) {
    row += ' ';
    row += cell;
    row += " |";
  }
  return row + "\n";
}

std::string table_rule(std::size_t columns) {
  std::string rule = "|";
  for (std::size_t k = 0; k < columns; ++k) rule += " --- |";
  return rule + "\n";
}

std::vector<std::string> check_cells(const Check& c) {
  return {c.quantity,       value_cell(c.paper), value_cell(c.whipple), digits_cell(c.digits), digits_cell(c.threshold),
          pass_cell(c.pass)};
}

std::string overall(const Report& report) {
  std::size_t checks = 0, good = 0;
  for (const Section& s : report.sections) {
    checks += s.checks.size();
    good += passed(s);
  }
  std::string out = pass_cell(report.pass());
  out += ": ";
  out += std::to_string(good);
  out += " of ";
  out += std::to_string(checks);
  out += " checks in ";
  out += std::to_string(report.sections.size());
  out += " sections pass";
  return out;
}

/// The line on the section 8 run's animation page: its link, or why it was not written.
std::string animation_page_markdown(const Report& report) {
  if (!report.animation_page.empty())
    return concat({"The section 8 run as a 3D animation: [", report.animation_page, "](", report.animation_page,
                   ") (a self-contained page: open it in a browser).\n\n"});
  if (!report.animation_page_missing.empty())
    return concat({"The section 8 run's animation page was not written: ", report.animation_page_missing, "\n\n"});
  return "";
}

}  // namespace

std::string summary_markdown(const Report& report) {
  std::string out = table_row({"section", "checks", "passed", "least digits", "result"}) + table_rule(5);
  for (const Section& s : report.sections) {
    out += table_row({s.name, std::to_string(s.checks.size()), std::to_string(passed(s)), digits_cell(s.min_digits()),
                      pass_cell(s.pass())});
  }
  return out;
}

std::string report_markdown(const Report& report) {
  std::string out = "# whipple validate: the paper reproduced\n\n";
  out += "Meijaard, Papadopoulos, Ruina and Schwab (2007), Proc. R. Soc. A 463, 1955-1982.\n\n";
  out += concat({"- date: ", report.date, "\n- whipple version: ", report.whipple_version,
                 "\n- git commit: ", report.commit, "\n- result: ", overall(report), "\n\n"});
  out +=
      "Digits = -log10(|whipple - reference| / max(|reference|, 1)): significant digits for values of "
      "magnitude 1 or more, decimal places for values near 0; for a quantity that should be 0 (a "
      "residual), -log10 of its size. A check passes when its digits reach the threshold.\n\n";
  out += "## Summary\n\n";
  out += summary_markdown(report);
  for (const Section& s : report.sections) {
    out += concat({"\n## ", s.name, "\n\n", s.note, "\n\n"});
    out += table_row({"quantity", "paper", "whipple", "digits", "threshold", "result"}) + table_rule(6);
    for (const Check& c : s.checks) out += table_row(check_cells(c));
  }
  const std::string page = animation_page_markdown(report);
  if (!report.figures.empty() || !page.empty()) {
    out += "\n## Figures\n\n";
    for (const std::string& figure : report.figures) {
      if (figure.ends_with(".png")) out += concat({"![", figure, "](", figure, ")\n\n"});
    }
    out += page;
  }
  if (!report.notes.empty()) {
    out += "\n## Notes and tolerances\n\n";
    for (const std::string& note : report.notes) out += concat({"- ", note, "\n"});
  }
  for (const NamedText& p : report.parameters)
    out += concat({"\n## Parameters: ", p.name, "\n\n```\n", p.text, "```\n"});
  return out;
}

std::string report_text(const Report& report) {
  std::string out;
  char line[512];
  for (const Section& s : report.sections) {
    out += concat({"\n", s.name, "\n"});
    std::snprintf(line, sizeof line, "  %-80s %22s %22s %10s %10s  %s\n", "quantity", "paper", "whipple", "digits",
                  "threshold", "result");
    out += line;
    for (const Check& c : s.checks) {
      std::snprintf(line, sizeof line, "  %-80s %22s %22s %10s %10s  %s\n", c.quantity.c_str(),
                    value_cell(c.paper).c_str(), value_cell(c.whipple).c_str(), digits_cell(c.digits).c_str(),
                    digits_cell(c.threshold).c_str(), pass_cell(c.pass).c_str());
      out += line;
    }
  }
  out += concat({"\n", overall(report), "\n"});
  return out;
}

}  // namespace whipple::validation
