// valid_utf8(): text from outside pantopt (the reasons pipelines print on stderr, imported
// tables) made well-formed UTF-8, as JSON and the store's text columns need: every byte that is
// not part of a well-formed UTF-8 sequence (RFC 3629: no overlong forms, no surrogates, nothing
// above U+10FFFF) is written as \xNN, the escape terminal_text() uses for control characters.
// Well-formed text comes back unchanged.
//
// Example:
//   valid_utf8("flow \xff solver");   // "flow \\xff solver"
//   valid_utf8("Δp = 3 Pa");          // unchanged
#pragma once

#include <string>
#include <string_view>

namespace pantopt {

std::string valid_utf8(std::string_view text);

}  // namespace pantopt
