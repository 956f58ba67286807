// Numbers as short text, both ways.
// parse_finite_number: the whole of `text`, blanks around it aside, as a finite decimal double,
// or nothing ("12abc", "", "nan", "1e999", "0x15E" give nothing; " 350 " gives 350). For
// command-line values and short settings, where std::stod alone would accept a number followed by
// garbage or throw.
//
// Example:
//   std::optional<double> v = parse_finite_number("-17");   // -17.0
//   std::string exact = format_round_trip(0.1);             // "0.1"
//   std::string message = format_compact(129.04123);        // "129.041"
#pragma once

#include <optional>
#include <string>

namespace pantopt {

std::optional<double> parse_finite_number(const std::string& text);

// `text` without the blanks (spaces, tabs) around it: what parse_finite_number reads.
std::string without_blanks(const std::string& text);

// `value` with up to 6 significant digits and no trailing zeros ("%g"): for messages.
std::string format_compact(double value);

// `value` with `decimals` digits after the point ("%.3f" for 3: "0.047"): for sds and angles in
// progress lines and stop sentences, which read alike.
std::string format_fixed(double value, int decimals);

// The shortest text that reads back as the same double, in plain decimals from 1e-4 to below 1e15
// as pantopt's JSON output writes them ("4.75", "0.1", "100000", "0.0003"; outside: "1e-07",
// "1e+15"): for tables a program reads back (CSV).
std::string format_round_trip(double value);

// "%.15g", or "%.17g" when that does not read back as the same double ("4.75", "0.0001",
// "0.33333333333333331"): the numbers of a pipeline's command line, whose text may name its files
// and caches, so it stays as it has always been.
std::string format_command_number(double value);

// "%.17g": 17 significant digits, which read back exactly; for canonical texts that are hashed
// into fingerprints, whose bytes must stay the same from release to release.
std::string format_full_precision(double value);

}  // namespace pantopt
