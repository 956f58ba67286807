// Numbers as short text, both ways.
// parse_finite_number: the whole of `text` as a finite double, or nothing ("12abc", "", "nan",
// "1e999" give nothing). For command-line values and short settings, where std::stod alone would
// accept a number followed by garbage or throw.
//
//   std::optional<double> v = parse_finite_number("-17");   // -17.0
#pragma once

#include <optional>
#include <string>

namespace pantopt {

std::optional<double> parse_finite_number(const std::string& text);

// `value` with up to 6 significant digits and no trailing zeros ("%g"): for messages.
std::string format_compact(double value);

}  // namespace pantopt
