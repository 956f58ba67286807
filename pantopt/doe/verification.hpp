// Verification: is a surrogate estimate of the equalisation angle confirmed by an angle evaluated
// in both directions? The campaign stops on a verified estimate; the answer is the evaluated angle.
//
//  - feasible estimate: the evaluated angle c nearest to it must lie within tolerance and, unless
//    a window limit is active, inside the window as the answer there is reported
//    (EqualisationSolver::at; the nearest such angle), with the
//    mismatch over the slope at c within tolerance too (unless a window limit is active, where
//    the mismatch need not vanish): the evaluated mismatch, or with noisy evaluations (a Kriging
//    nugget) the surrogates' denoised one there, over the smaller of the surrogates' slope at c
//    and the evaluated secant slope from c to the nearest other evaluated angle at least the
//    tolerance away across which the surrogates' slope keeps its sign, the secant's sign the
//    same and its noise under a quarter of it (the surrogates' slope may be borrowed from other
//    speeds or a trend); and the root's sd within half the tolerance (two sds within it), or
//    within half the noise floor sd(D noise) / |D'| when that is larger, since no evaluation pair
//    pins the zero more precisely than its own noise (in a campaign over several speeds, whose one
//    model averages the pairs of every speed, the smallest floor over its speeds: floor_deg);
//  - no angle satisfies the window: the least violation may sit on a plateau (a saturated
//    direction) where its angle is ill-defined, so the evaluated angle of least evaluated
//    violation is verified when that violation is within tol x slope + 2 noise sd of the
//    surrogates' least violation, and when at no angle farther than tol from every evaluated
//    pair the violation could, within 2 sd of the surrogates' means, lie below the evaluated
//    least violation less that slack (else the design has not shown it: a design that misses
//    the feasible band leaves the surrogates unsure beyond it; explore_deg is then the angle of
//    least such optimistic violation).
//
// Example:
//   #include <iostream>
//   #include "pantopt/core/evaluation_csv.hpp"
//   #include "pantopt/doe/direction_models.hpp"
//   const std::vector<Evaluation> evaluations = read_evaluations_csv("uplift_350kmh.csv");
//   const DirectionModels models = fit_direction_models(evaluations, 350.0, {});
//   const optimize::EqualisationProblem equalisation;
//   const auto& down = models.model(Direction::downstream);
//   const auto& up = models.model(Direction::upstream);
//   const optimize::Optimum estimate = optimize::EqualisationSolver(equalisation, down, up).run();
//   const MismatchModel mismatch(down, up, equalisation.extra_inputs);
//   Verification v = verify(estimate, evaluated_pairs(evaluations), mismatch, equalisation, 0.05);
//   if (v.verified()) std::cout << *v.angle_deg << " deg, " << v.uplifts_N[0] << " N\n";
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "pantopt/core/evaluation.hpp"
#include "pantopt/doe/mismatch_model.hpp"
#include "pantopt/optimize/equalisation.hpp"

namespace pantopt::doe {

// Evaluated uplifts {downstream, upstream} (N) by angle, for angles that succeeded in both
// directions.
using EvaluatedPairs = std::map<double, std::array<double, 2>>;
EvaluatedPairs evaluated_pairs(const std::vector<Evaluation>& evaluations);

// Which test decided (the first that failed, or verified).
enum class VerificationVerdict {
  verified,
  nothing_evaluated,         // no angle was evaluated in both directions
  candidate_too_far,         // feasible: the nearest evaluated angle lies beyond tolerance
  candidate_outside_window,  // feasible, no limit active: each angle within tolerance breaks it
  mismatch_too_large,        // feasible: its mismatch over the slope exceeds tolerance
  root_sd_too_large,         // feasible: the root's sd exceeds the accepted sd
  violation_above_least,     // infeasible: the evaluated least violation exceeds the accepted
  feasibility_uncertain,     // infeasible: at an unexplored angle the violation may be less,
                             // by the surrogates' uncertainty (explore_deg)
};

struct Verification {
  VerificationVerdict verdict = VerificationVerdict::nothing_evaluated;
  std::optional<double> angle_deg;            // the verified, evaluated angle; empty: not verified
  std::array<double, 2> uplifts_N{0.0, 0.0};  // evaluated there {downstream, upstream}
  // When verified: |c - estimate| or the mismatch over the slope at c (the smaller of the
  // surrogates' and the evaluated secant slope), whichever is larger (infeasible: |c - estimate|).
  // Also set, for the angle checked, by mismatch_too_large and root_sd_too_large.
  double error_deg = 0.0;
  // A feasible estimate's evaluated angle c that the mismatch and root sd tests examined
  // (verified or not); none when they did not run (and for an infeasible estimate).
  std::optional<double> checked_deg;
  double noise_floor_deg = 0.0;  // sd(noise of D) / |D'| at the estimate (0 without a nugget)
  // max(tolerance, floor_deg) / 2: the root sd accepted, with floor_deg this estimate's noise
  // floor or, floor_given, the floor_deg given to verify() (a campaign over several speeds)
  double accepted_sd_deg = 0.0;
  double floor_deg = 0.0;
  bool floor_given = false;
  // feasibility_uncertain: the unexplored angle where the window is most nearly met within the
  // surrogates' uncertainty (the next one to evaluate), else none.
  std::optional<double> explore_deg;

  bool verified() const { return angle_deg.has_value(); }
};

// The root sd a verification accepts: max(tolerance, noise floor) / 2, two sds within the
// tolerance, or within the noise floor when that is larger (no evaluation pair pins the zero more
// precisely than its own noise). The batch proposal calls a root this precise pinned.
double accepted_root_sd_deg(double tolerance_deg, double noise_floor_deg);

// What an unverified stop adds to its sentence about its last check (v of estimate): why that
// check did not verify, with its numbers, e.g. "; the last check: the root sd 0.047 deg is above
// the 0.039 deg accepted (half the noise floor 0.077 deg, larger than the tolerance)"; the
// feasibility_uncertain verdict gives feasibility_uncertain_note(); empty when v is verified.
std::string unverified_note(const Verification& v, const optimize::Optimum& estimate,
                            double tolerance_deg);

// floor_deg: the noise floor whose half the root sd may reach; none: this estimate's own.
Verification verify(const optimize::Optimum& estimate, const EvaluatedPairs& pairs,
                    const MismatchModel& mismatch,
                    const optimize::EqualisationProblem& equalisation, double tolerance_deg,
                    std::optional<double> floor_deg = std::nullopt);

// The floor a campaign over several speeds verifies each speed with: the smallest positive one
// of the speeds' floors (0 when none has one: interpolating fits).
double smallest_noise_floor_deg(const std::vector<double>& floors_deg);

// sd(noise of D) / |D'| at the angle (deg; 0 without a nugget or on a flat mismatch): how
// precisely one evaluation pair there locates the zero of D.
double noise_floor_deg(const MismatchModel& mismatch, double angle_deg);

}  // namespace pantopt::doe
