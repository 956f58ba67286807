// StopReason: why a campaign stopped, as a code beside the sentence `pantopt run` prints.
//
// Example:
//   #include <iostream>
//   const StopReason stop = StopReason::budget_spent;  // CampaignResult::stop
//   std::cout << to_string(stop) << ": " << stop_message(stop, 0.0, 30) << "\n";
//   // "evaluation budget of 30 spent before the optimum was verified"
#pragma once

#include <string>

namespace pantopt::doe {

enum class StopReason {
  verified,                     // an evaluated angle verifies the estimate
  verified_least_violating,     // no angle satisfies the window; the least-violating one verified
  budget_spent,                 // max_evaluations reached before the estimate was verified
  nothing_left_to_evaluate,     // the criterion vanishes everywhere, the estimate is not verified
  proposals_already_evaluated,  // every proposed angle had been evaluated already
  too_many_failures,            // the failed fraction of the latest evaluations passed the limit
};

// A short machine-readable name: "verified", "verified-least-violating", "budget-spent",
// "nothing-left-to-evaluate", "proposals-already-evaluated", "too-many-failures".
std::string to_string(StopReason reason);

// The sentence for people, e.g. "verified: evaluated at 4.730656 deg (least-violating angle)" or
// "evaluation budget of 30 spent before the optimum was verified". verified_angle_deg is used by
// the verified reasons only, max_evaluations by budget_spent only.
std::string stop_message(StopReason reason, double verified_angle_deg, int max_evaluations);

// What an unverified stop adds when its last check left the infeasibility unshown (verdict
// feasibility_uncertain): "; no evaluated angle keeps the contact force in its window, but the
// unexplored angle 12.5 deg might (the infeasibility is not shown)".
std::string feasibility_uncertain_note(double explore_deg);

}  // namespace pantopt::doe
