// HTML for Jupyter's _repr_html_: escaped text and tables (html.hpp).
#include "html.hpp"

#include "whipple/common/concat.hpp"

namespace whipple::python {

std::string html_text(std::string_view text) {
  std::string out;
  out.reserve(text.size() + text.size() / 16);
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

namespace {

std::string row(const std::vector<std::string>& cells, std::string_view tag) {
  std::string out = "<tr>";
  for (const std::string& cell : cells) out += concat({"<", tag, ">", html_text(cell), "</", tag, ">"});
  return out + "</tr>";
}

}  // namespace

std::string html_table(std::string_view caption, const std::vector<std::string>& head,
                       const std::vector<std::vector<std::string>>& rows) {
  std::string out =
      concat({"<table><caption>", html_text(caption), "</caption><thead>", row(head, "th"), "</thead><tbody>"});
  for (const std::vector<std::string>& cells : rows) out += row(cells, "td");
  return out + "</tbody></table>";
}

}  // namespace whipple::python
