#include "pantopt/app/number_checks.hpp"

#include <cmath>
#include <string>

namespace pantopt::app {
namespace {

CLI::Validator number_at_least(double lower, bool strict, const std::string& description) {
  return CLI::Validator(
      [=](const std::string& text) {
        std::size_t used = 0;
        double value = 0.0;
        try {
          value = std::stod(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used == 0 || used != text.size() || !std::isfinite(value))
          return "'" + text + "' is not a number";
        if (strict ? !(value > lower) : !(value >= lower))
          return "'" + text + "' must be " + description;
        return std::string();
      },
      description);
}

}  // namespace

CLI::Validator positive_number() { return number_at_least(0.0, true, "positive"); }
CLI::Validator non_negative_number() { return number_at_least(0.0, false, "zero or positive"); }

}  // namespace pantopt::app
