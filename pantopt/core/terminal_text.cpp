#include "pantopt/core/terminal_text.hpp"

#include <cstdio>

namespace pantopt {

std::string escaped_byte(unsigned char byte) {
  char escaped[5];
  std::snprintf(escaped, sizeof escaped, "\\x%02x", byte);
  return escaped;
}

std::string terminal_text(std::string_view text, bool keep_newlines) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if ((byte < 0x20 && !(keep_newlines && c == '\n')) || byte == 0x7f) {
      out += escaped_byte(byte);
    } else {
      out += c;
    }
  }
  return out;
}

std::string quoted_value(std::string_view text) {
  if (text.size() <= kQuotedValueMaxBytes) return "'" + terminal_text(text) + "'";
  std::size_t cut = kQuotedValueMaxBytes;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xc0) == 0x80) --cut;
  return "'" + terminal_text(text.substr(0, cut)) + "...' (" + std::to_string(text.size()) +
         " bytes)";
}

}  // namespace pantopt
