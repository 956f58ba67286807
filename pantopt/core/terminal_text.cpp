#include "pantopt/core/terminal_text.hpp"

#include <cstdio>

namespace pantopt {
namespace {

bool is_control_byte(unsigned char byte) { return byte < 0x20 || byte == 0x7f; }

}  // namespace

bool has_control_character(std::string_view text) {
  for (const char c : text)
    if (is_control_byte(static_cast<unsigned char>(c))) return true;
  return false;
}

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
    if (is_control_byte(byte) && !(keep_newlines && c == '\n')) {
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
