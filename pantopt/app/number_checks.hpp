// Validators for numeric CLI options with a one-line reason (CLI11's own PositiveNumber and
// NonNegativeNumber print the largest double in full).
//
// Example:
//   CLI::App app{"pantopt"};
//   double tolerance_deg = 0.05;
//   app.add_option("--tolerance", tolerance_deg)->check(positive_number());
#pragma once

#include <CLI/CLI.hpp>

namespace pantopt::app {

CLI::Validator positive_number();      // > 0
CLI::Validator non_negative_number();  // >= 0

}  // namespace pantopt::app
