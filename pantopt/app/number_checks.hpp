// Validators for CLI options with a one-line reason: numbers (CLI11's own PositiveNumber and
// NonNegativeNumber print the largest double in full), speeds, and text checked by its own
// parser (parsed_by); and the grids of plausible values that sweep's --speeds and predict's
// --angles give (parse_plausible_grid). The number validators allow blanks around the number
// and pass it on without them: give them with transform() (check() drops the change, and CLI11's
// conversion to double then refuses a trailing blank).
//
// Example:
//   #include "pantopt/core/design_point.hpp"
//   CLI::App app{"pantopt"};
//   double tolerance_deg = 0.05;
//   app.add_option("--tolerance", tolerance_deg)->transform(positive_number());
//   double robust_k = 0.0;
//   app.add_option("--robust", robust_k)->transform(number_from_to(0.0, 10.0));
//   const PlausibleGrid angles{"angles", "an angle", angle_out_of_range, 1000, "e.g. -5,0,5"};
//   std::vector<double> grid = parse_plausible_grid("-1:1:0.5", angles);  // -1 .. 1, 5 values
#pragma once

#include <CLI/CLI.hpp>
#include <cstddef>
#include <string>
#include <vector>

#include "pantopt/core/error.hpp"

namespace pantopt::app {

CLI::Validator positive_number();                              // > 0
CLI::Validator positive_number_up_to(double highest);          // 0 < value <= highest
CLI::Validator number_from_to(double lowest, double highest);  // lowest <= value <= highest
CLI::Validator speed_number();  // a plausible speed in km/h (core's speed_out_of_range)
// A campaign to select by its name: an empty name selects none (it would read as no option).
CLI::Validator campaign_name();

// An option checked as it is parsed (a usage error, exit status 2) by its own parser `parse`
// (any callable taking the text), whose pantopt::Error is the reason:
//   app.add_option("--window", text)->check(parsed_by(ContactWindow::parse, "contact window"));
template <typename Parse>
CLI::Validator parsed_by(Parse parse, const std::string& name) {
  return CLI::Validator(
      [parse](std::string& text) {
        try {
          parse(text);
          return std::string();
        } catch (const Error& e) {
          return std::string(e.what());
        }
      },
      "", name);
}

// A grid of values as MIN:MAX:STEP or a list (core's parse_number_list()), each checked by a
// plausibility rule of core/design_point.hpp.
struct PlausibleGrid {
  std::string values;  // "angles": "more than 1000 angles"
  std::string value;   // "an angle": "an angle must be within +/-90 deg, got 1e+308"
  std::string (*out_of_range)(double);  // angle_out_of_range, speed_out_of_range
  std::size_t max_count;
  std::string expected;  // "MIN:MAX:STEP in deg ... or a list of angles, e.g. -5,0,5"
};

// The grid's values; throws pantopt::Error "'TEXT': <reason>; expected <grid.expected>" (the text
// quoted by core's quoted_value()) for a text that is no grid, has too many values, an
// implausible one or one given twice, to be prefixed with the option's name (parsed_by does so).
std::vector<double> parse_plausible_grid(const std::string& text, const PlausibleGrid& grid);

}  // namespace pantopt::app
