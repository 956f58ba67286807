#include "pantopt/core/json_numbers.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace pantopt {
namespace {

// Non-finite numbers become strings starting with this marker (a control character no pipeline
// writes in a name), so that nlohmann::json, which follows the JSON grammar, accepts them.
constexpr char kNonFinite[] = "\x01non-finite:";

bool is_word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

bool is_number_char(char c) {
  return std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.' ||
         c == 'e' || c == 'E';
}

// The length of the number at text[i] when it is beyond the range of a double (1e400, which the
// JSON grammar allows and a double cannot hold), else 0.
std::size_t overflowing_number_length(std::string_view text, std::size_t i) {
  const char c = text[i];
  if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '-')) return 0;
  if (i > 0 && (is_word_char(text[i - 1]) || text[i - 1] == '.')) return 0;
  std::size_t end = i + 1;
  while (end < text.size() && is_number_char(text[end])) ++end;
  const std::string token(text.substr(i, end - i));
  char* parsed_end = nullptr;
  errno = 0;
  const double value = std::strtod(token.c_str(), &parsed_end);
  const bool whole = parsed_end == token.c_str() + token.size();
  return whole && errno == ERANGE && std::isinf(value) ? token.size() : 0;
}

// `number` as the marked string value (kNonFinite, written as JSON escapes it).
std::string marked(std::string_view number) {
  return "\"\\u0001non-finite:" + std::string(number) + "\"";
}

}  // namespace

std::string mark_non_finite(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      out += c;
      if (c == '\\' && i + 1 < text.size()) {
        out += text[++i];
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    if (c == '"') {
      in_string = true;
      out += c;
      continue;
    }
    if (const std::size_t length = overflowing_number_length(text, i)) {
      out += marked(text.substr(i, length));
      i += length - 1;
      continue;
    }
    bool replaced = false;
    for (std::string_view token : {"-Infinity", "Infinity", "NaN"}) {
      const bool starts = text.compare(i, token.size(), token) == 0;
      const bool bounded_before = i == 0 || !is_word_char(text[i - 1]);
      const bool bounded_after =
          i + token.size() >= text.size() || !is_word_char(text[i + token.size()]);
      if (starts && bounded_before && bounded_after) {
        out += marked(token);
        i += token.size() - 1;
        replaced = true;
        break;
      }
    }
    if (!replaced) out += c;
  }
  return out;
}

std::optional<std::string> non_finite_number(std::string_view value) {
  const std::string_view marker = kNonFinite;
  if (value.substr(0, marker.size()) != marker) return std::nullopt;
  return std::string(value.substr(marker.size()));
}

bool beyond_double_range(std::string_view number) {
  return !number.empty() && std::isdigit(static_cast<unsigned char>(number.back()));
}

}  // namespace pantopt
