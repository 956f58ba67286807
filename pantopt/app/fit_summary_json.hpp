// JSON and text forms of a surrogate's FitSummary, for `pantopt fit` and the store's fits table.
//
// Example:
//   #include <iostream>
//   surrogate::FitSummary summary;  // from Surrogate::summary()
//   nlohmann::json document = to_json(summary);
//   print_fit_summary(std::cout, "downstream", summary);
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>

#include "pantopt/surrogate/surrogate.hpp"

namespace pantopt::app {

nlohmann::json to_json(const surrogate::FitSummary& summary);
void print_fit_summary(std::ostream& out, const std::string& title,
                       const surrogate::FitSummary& summary);

}  // namespace pantopt::app
