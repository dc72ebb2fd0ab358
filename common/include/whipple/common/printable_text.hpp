// Text from a file or the command line, made safe to quote in a one-line message.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace whipple {

/// The offset of the first byte of `text` that is not part of well-formed UTF-8 (Unicode
/// 15.0, Table 3-7: no overlong forms, no surrogates, nothing above U+10FFFF), if any.
std::optional<std::size_t> invalid_utf8_at(std::string_view text);

/// `text` with every byte that would break a one-line message shown as an escape: control
/// characters as \n, \r, \t or \xHH (also DEL), and bytes of malformed UTF-8 as \xHH.
/// Well-formed UTF-8 text without control characters is returned unchanged.
std::string printable(std::string_view text);

}  // namespace whipple
