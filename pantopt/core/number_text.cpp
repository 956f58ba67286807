#include "pantopt/core/number_text.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace pantopt {

std::optional<double> parse_finite_number(const std::string& text) {
  // Blanks around the number are allowed on both sides ("300, 350" as a list); std::stod alone
  // skipped them before it only, and read hexadecimal ("0x15E", "0x1p3"), no decimal as typed.
  const std::string number = without_blanks(text);
  if (number.empty() || number.find_first_of("xX") != std::string::npos) return std::nullopt;
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(number, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used != number.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::string without_blanks(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  return first == std::string::npos ? std::string()
                                    : text.substr(first, text.find_last_not_of(" \t") + 1 - first);
}

std::string format_compact(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

std::string format_fixed(double value, int decimals) {
  char buffer[400];  // DBL_MAX with 17 decimals fits
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

std::string format_round_trip(double value) {
  // to_chars alone takes the shorter of fixed and scientific ("1e+05", "3e-04"); within the range
  // where nlohmann::json (pantopt's JSON output) writes plain decimals, the fixed one.
  const double magnitude = std::fabs(value);
  const bool plain = magnitude == 0.0 || (magnitude >= 1e-4 && magnitude < 1e15);
  char buffer[64];  // the longest fixed text below 1e15 (0.000xxx, 17 digits) or any shortest one
  const auto [end, error] =
      plain ? std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed)
            : std::to_chars(buffer, buffer + sizeof buffer, value);
  (void)error;
  return std::string(buffer, end);
}

std::string format_command_number(double value) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.15g", value);
  if (std::strtod(buffer, nullptr) != value) std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

std::string format_full_precision(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

}  // namespace pantopt
