#include "pantopt/doe/stop_reason.hpp"

#include "pantopt/core/number_text.hpp"

namespace pantopt::doe {

std::string to_string(StopReason reason) {
  switch (reason) {
    case StopReason::verified:
      return "verified";
    case StopReason::verified_least_violating:
      return "verified-least-violating";
    case StopReason::budget_spent:
      return "budget-spent";
    case StopReason::nothing_left_to_evaluate:
      return "nothing-left-to-evaluate";
    case StopReason::proposals_already_evaluated:
      return "proposals-already-evaluated";
    case StopReason::too_many_failures:
      return "too-many-failures";
  }
  return "unknown";
}

std::string stop_message(StopReason reason, double verified_angle_deg, int max_evaluations) {
  switch (reason) {
    case StopReason::verified:
      return "verified: evaluated at " + std::to_string(verified_angle_deg) + " deg";
    case StopReason::verified_least_violating:
      return "verified: evaluated at " + std::to_string(verified_angle_deg) +
             " deg (least-violating angle)";
    case StopReason::budget_spent:
      return "evaluation budget of " + std::to_string(max_evaluations) +
             " spent before the optimum was verified";
    case StopReason::nothing_left_to_evaluate:
      return "no angle left to evaluate: the surrogates are certain everywhere, "
             "but the estimate is not verified";
    case StopReason::proposals_already_evaluated:
      return "the proposed angles were all evaluated already";
    case StopReason::too_many_failures:
      return "stopped: too many evaluations failed; fix the pipeline, then run again with "
             "--retry-failed";
  }
  return "unknown stop reason";
}

std::string feasibility_uncertain_note(double explore_deg) {
  return "; no evaluated angle keeps the contact force in its window, but the unexplored angle " +
         format_compact(explore_deg) + " deg might (the infeasibility is not shown)";
}

}  // namespace pantopt::doe
