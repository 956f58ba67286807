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

}  // namespace

std::vector<std::string> active_constraints(const EqualisationFunctions& functions,
                                            const AngleState& state) {
  const EqualisationProblem& problem = functions.problem();
  std::vector<std::string> active;
  for (int d : {kDown, kUp}) {
    const double contact = functions.contact_N(state, d);
    const std::string name = direction_name(d) + " contact";
    if (std::abs(contact - problem.window.min_N) <= kActiveToleranceN) {
      active.push_back(name + " >= " + format("%g", problem.window.min_N) + " N");
    }
    if (std::abs(contact - problem.window.max_N) <= kActiveToleranceN) {
      active.push_back(name + " <= " + format("%g", problem.window.max_N) + " N");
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

std::vector<std::string> broken_limits(const EqualisationFunctions& functions,
                                       const AngleState& state) {
  const WindowLimits& window = functions.problem().window;
  std::vector<std::string> broken;
  for (int d : {kDown, kUp}) {
    const double contact = functions.contact_N(state, d);
    const std::string head = direction_name(d) + " contact " + format("%.1f", contact) + " N ";
    if (window.min_N - contact > kFeasibilityToleranceN) {
      broken.push_back(head + "< " + format("%g", window.min_N) + " N by " +
                       format("%.3g", window.min_N - contact) + " N");
    }
    if (contact - window.max_N > kFeasibilityToleranceN) {
      broken.push_back(head + "> " + format("%g", window.max_N) + " N by " +
                       format("%.3g", contact - window.max_N) + " N");
    }
  }
  return broken;
}

}  // namespace pantopt::optimize::detail
