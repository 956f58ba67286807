// terminal_text(): text from outside pantopt (campaign names of a store, reasons pipelines print,
// file names) made safe to print on a terminal: every control character (below 0x20, and 0x7f) is
// written as \xNN, so a newline cannot forge a line of output and an escape sequence cannot
// recolour or retitle the terminal. Bytes of 0x80 and above (UTF-8) are kept as they are.
// quoted_value(): a value from outside pantopt (a table's cell, an option's text) as an error
// message quotes it: in single quotes, escaped as by terminal_text() (so a NUL byte, \x00, no
// longer ends the message), and cut short when long, so that a 200 KB cell cannot flood it.
// has_control_character(): whether terminal_text() would escape a byte of the text (the rule
// for campaign names: a name with a newline or escape is refused, in campaign files and imports).
//
// Example:
//   const std::string shown = terminal_text("ok\x1b[2J\nforged");  // "ok\x1b[2J\x0aforged"
//   const std::string lines = terminal_text("one\ntwo", true);     // newlines kept
//   const bool refused = has_control_character("a\nb");  // true
//   const std::string cell = quoted_value(std::string("4\0.75", 5));  // "'4\x00.75'"
//   const std::string big = quoted_value(std::string(200000, '9'));
//   // "'999...999...' (200000 bytes)": the first 60 bytes
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace pantopt {

// With keep_newlines, '\n' is kept (for multi-line messages); every other control byte is escaped.
std::string terminal_text(std::string_view text, bool keep_newlines = false);

// Whether `text` holds a control character (a byte below 0x20, or 0x7f).
bool has_control_character(std::string_view text);

// The escape terminal_text() writes for one byte: "\xNN" (also valid_utf8()'s, utf8_text.hpp).
std::string escaped_byte(unsigned char byte);

// Values of more than this many bytes are quoted by their first kQuotedValueMaxBytes (cut back to
// the start of a UTF-8 character) and their size.
inline constexpr std::size_t kQuotedValueMaxBytes = 60;

// "'text'" with terminal_text(text); a longer value "'<first bytes>...' (N bytes)".
std::string quoted_value(std::string_view text);

}  // namespace pantopt
