#include "pantopt/optimize/detail/limit_report.hpp"

#include <cmath>
#include <cstdio>

#include "pantopt/core/direction.hpp"

namespace pantopt::optimize::detail {

namespace {

std::string format(const char* spec, double value) {
  char text[64];
  std::snprintf(text, sizeof text, spec, value);
  return text;
}

std::string direction_name(int direction) { return to_string(static_cast<Direction>(direction)); }

// "downstream contact", or with robust_k = 2 "downstream contact - 2 sd" (sign "-" for the lower
// limit, "+" for the upper).
std::string window_function_name(const EqualisationFunctions& functions, int direction,
                                 const char* sign) {
  const std::string name = direction_name(direction) + " contact";
  if (!functions.robust()) return name;
  return name + " " + sign + " " + format("%g", functions.problem().robust_k) + " sd";
}

// "" or " (robust K=2)".
std::string robust_note(const EqualisationFunctions& functions) {
  if (!functions.robust()) return "";
  return " (robust K=" + format("%g", functions.problem().robust_k) + ")";
}

}  // namespace

std::vector<std::string> active_constraints(const EqualisationFunctions& functions,
                                            const AngleState& state) {
  const EqualisationProblem& problem = functions.problem();
  const std::string note = robust_note(functions);
  std::vector<std::string> active;
  for (int d : {kDown, kUp}) {
    if (std::abs(functions.lower_contact_N(state, d) - problem.window.min_N) <= kActiveToleranceN) {
      active.push_back(window_function_name(functions, d, "-") +
                       " >= " + format("%g", problem.window.min_N) + " N" + note);
    }
    if (std::abs(functions.upper_contact_N(state, d) - problem.window.max_N) <= kActiveToleranceN) {
      active.push_back(window_function_name(functions, d, "+") +
                       " <= " + format("%g", problem.window.max_N) + " N" + note);
    }
  }
  if (std::abs(state.angle_deg - problem.angle_min_deg) <= kActiveToleranceDeg) {
    active.push_back("angle >= " + format("%g", problem.angle_min_deg) + " deg");
  }
  if (std::abs(state.angle_deg - problem.angle_max_deg) <= kActiveToleranceDeg) {
    active.push_back("angle <= " + format("%g", problem.angle_max_deg) + " deg");
  }
  return active;
}

std::vector<BrokenLimit> broken_limits(const EqualisationFunctions& functions,
                                       const AngleState& state) {
  const WindowLimits& window = functions.problem().window;
  const std::string note = robust_note(functions);
  std::vector<BrokenLimit> broken;
  for (int d : {kDown, kUp}) {
    const double lower = functions.lower_contact_N(state, d);
    const double upper = functions.upper_contact_N(state, d);
    const Direction direction = static_cast<Direction>(d);
    if (window.min_N - lower > kFeasibilityToleranceN) {
      const double by_N = window.min_N - lower;
      broken.push_back({direction, WindowSide::min, lower, window.min_N, by_N,
                        window_function_name(functions, d, "-") + " " + format("%.1f", lower) +
                            " N < " + format("%g", window.min_N) + " N by " + format("%.3g", by_N) +
                            " N" + note});
    }
    if (upper - window.max_N > kFeasibilityToleranceN) {
      const double by_N = upper - window.max_N;
      broken.push_back({direction, WindowSide::max, upper, window.max_N, by_N,
                        window_function_name(functions, d, "+") + " " + format("%.1f", upper) +
                            " N > " + format("%g", window.max_N) + " N by " + format("%.3g", by_N) +
                            " N" + note});
    }
  }
  return broken;
}

}  // namespace pantopt::optimize::detail
