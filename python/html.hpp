// HTML for Jupyter's _repr_html_ (docs/python.md, "In Jupyter"): text escaped for an element or
// a double-quoted attribute, and tables of such text.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace whipple::python {

/// `text` as HTML character data or inside a double-quoted attribute: &, <, > and " spelt as
/// character references (HTML Living Standard, "Writing HTML documents": no ambiguous
/// ampersand, no tag opened, no attribute value ended).
std::string html_text(std::string_view text);

/// A <table> with `caption`, the header cells `head` and the rows of `rows`, every cell text
/// escaped by html_text.
std::string html_table(std::string_view caption, const std::vector<std::string>& head,
                       const std::vector<std::vector<std::string>>& rows);

}  // namespace whipple::python
