// Validators for CLI options with a one-line reason: numbers (CLI11's own PositiveNumber and
// NonNegativeNumber print the largest double in full), speeds, and text checked by its own
// parser (parsed_by).
//
// Example:
//   CLI::App app{"pantopt"};
//   double tolerance_deg = 0.05;
//   app.add_option("--tolerance", tolerance_deg)->check(positive_number());
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "pantopt/core/error.hpp"

namespace pantopt::app {

CLI::Validator positive_number();      // > 0
CLI::Validator non_negative_number();  // >= 0
CLI::Validator speed_number();         // a plausible speed in km/h (core's speed_out_of_range)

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

}  // namespace pantopt::app
