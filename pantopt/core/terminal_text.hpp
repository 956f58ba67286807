// terminal_text(): text from outside pantopt (campaign names of a store, reasons pipelines print,
// file names) made safe to print on a terminal: every control character (below 0x20, and 0x7f) is
// written as \xNN, so a newline cannot forge a line of output and an escape sequence cannot
// recolour or retitle the terminal. Bytes of 0x80 and above (UTF-8) are kept as they are.
//
// Example:
//   const std::string shown = terminal_text("ok\x1b[2J\nforged");  // "ok\x1b[2J\x0aforged"
//   const std::string lines = terminal_text("one\ntwo", true);     // newlines kept
#pragma once

#include <string>
#include <string_view>

namespace pantopt {

// With keep_newlines, '\n' is kept (for multi-line messages); every other control byte is escaped.
std::string terminal_text(std::string_view text, bool keep_newlines = false);

}  // namespace pantopt
