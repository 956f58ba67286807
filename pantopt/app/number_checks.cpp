#include "pantopt/app/number_checks.hpp"

#include <string>

#include "pantopt/core/design_point.hpp"
#include "pantopt/core/number_text.hpp"

namespace pantopt::app {
namespace {

CLI::Validator number_at_least(double lower, bool strict, const std::string& description) {
  return CLI::Validator(
      [=](const std::string& text) {
        const auto value = parse_finite_number(text);
        if (!value) return "'" + text + "' is not a number";
        if (strict ? !(*value > lower) : !(*value >= lower))
          return "'" + text + "' must be " + description;
        return std::string();
      },
      description);
}

}  // namespace

CLI::Validator positive_number() { return number_at_least(0.0, true, "positive"); }
CLI::Validator non_negative_number() { return number_at_least(0.0, false, "zero or positive"); }

CLI::Validator speed_number() {
  return CLI::Validator(
      [](const std::string& text) {
        const auto value = parse_finite_number(text);
        if (!value) return "'" + text + "' is not a number";
        const std::string out_of_range = speed_out_of_range(*value);
        return out_of_range.empty() ? out_of_range : "the speed " + out_of_range;
      },
      "km/h");
}

}  // namespace pantopt::app
