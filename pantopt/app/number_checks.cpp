#include "pantopt/app/number_checks.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "pantopt/core/design_point.hpp"
#include "pantopt/core/number_text.hpp"
#include "pantopt/core/speed.hpp"
#include "pantopt/core/speed_table.hpp"
#include "pantopt/core/terminal_text.hpp"

namespace pantopt::app {
namespace {

// A finite number above `lower` (or at it, unless strict) and at most `upper`, which
// `description` says ("positive", "from 0 to 10").
CLI::Validator number_within(double lower, bool strict, double upper,
                             const std::string& description) {
  return CLI::Validator(
      [=](std::string& text) {
        const auto value = parse_finite_number(text);
        if (!value) return quoted_value(text) + " is not a number";
        // CLI11's conversion to double after this check refuses a trailing blank, which
        // parse_finite_number allows: the value goes on without them (transform() keeps it).
        text = without_blanks(text);
        if (!(strict ? *value > lower : *value >= lower) || !(*value <= upper))
          return quoted_value(text) + " must be " + description;
        return std::string();
      },
      description);
}

}  // namespace

CLI::Validator positive_number() {
  return number_within(0.0, true, std::numeric_limits<double>::infinity(), "positive");
}

CLI::Validator positive_number_up_to(double highest) {
  return number_within(0.0, true, highest, "positive, at most " + format_compact(highest));
}

CLI::Validator number_from_to(double lowest, double highest) {
  return number_within(lowest, false, highest,
                       "from " + format_compact(lowest) + " to " + format_compact(highest));
}

CLI::Validator campaign_name() {
  return CLI::Validator(
      [](std::string& name) {
        return name.empty() ? std::string(
                                  "an empty name selects no campaign: give the "
                                  "campaign's name, or leave the option out")
                            : std::string();
      },
      "NAME");
}

CLI::Validator speed_number() {
  return CLI::Validator(
      [](std::string& text) {
        const auto value = parse_finite_number(text);
        if (!value) return quoted_value(text) + " is not a number";
        text = without_blanks(text);  // as number_within() does
        const std::string out_of_range = speed_out_of_range(*value);
        return out_of_range.empty() ? out_of_range : "the speed " + out_of_range;
      },
      "km/h");
}

std::vector<double> parse_plausible_grid(const std::string& text, const PlausibleGrid& grid) {
  const auto bad = [&](const std::string& why) {
    return Error(quoted_value(text) + ": " + why + "; expected " + grid.expected);
  };
  std::vector<double> values;
  try {
    values = parse_number_list(text, grid.max_count, grid.values);
  } catch (const Error& e) {
    throw bad(e.what());
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::string out_of_range = grid.out_of_range(values[i]);
    if (!out_of_range.empty()) throw bad(grid.value + " " + out_of_range);
    // A list's (a MIN:MAX:STEP grid never repeats one); within 1e-6 one value, as the store
    // takes speeds within kSpeedToleranceKmh for one.
    for (std::size_t j = 0; j < i; ++j)
      if (std::abs(values[j] - values[i]) <= kSpeedToleranceKmh)
        throw bad(values[j] == values[i] ? format_round_trip(values[j]) + " is given twice"
                                         : format_round_trip(values[i]) + " repeats " +
                                               format_round_trip(values[j]) + " (within 1e-06)");
  }
  return values;
}

}  // namespace pantopt::app
