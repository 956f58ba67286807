// Batch proposal: the next angles a campaign evaluates (in both directions), asked of the fitted
// direction models; the campaign evaluates them, refits and asks again (ask/tell).
//
// First the estimate itself (the verification candidate, and a secant-like step towards the zero
// of D = U_down - U_up), unless an evaluated angle lies within 0.2 tolerance of it. One at a time
// (batch 1), when the estimate was evaluated already: the maximum of the contour criterion on D
// over a 2001-point grid of the angle bounds, at least 0.2 tolerance from every evaluated angle.
// A batch (batch > 1) stays near the root, within kRootWindowSd root sd (at least kRootWindowSd
// tolerances) of the estimate, by the root's posterior sd s = sd(D) / |D'| at the estimate:
//  - pinned (s within what the verification rule accepts, accepted_root_sd_deg()): the
//    estimate alone, or the one best angle near it when it was evaluated already;
//  - otherwise up to `batch` angles, each the criterion's maximum near the root on models
//    conditioned on their own mean at the angles proposed so far (kriging believer; a Kriging
//    model keeps its hyperparameters, Kriging::conditioned_on; another model, or
//    BelieverUpdate::refit, is trained again by DirectionModels::builder, and without a builder
//    the batch stops there), at least a tolerance from each other and 0.2 tolerance from every
//    evaluated angle.
// Empty: nothing left to learn on the grid.
//
// Example:
//   #include "pantopt/core/evaluation_csv.hpp"
//   const DirectionModels models =
//       fit_direction_models(read_evaluations_csv("uplift_350kmh.csv"), 350.0, {});
//   const std::vector<double> evaluated = {-17.0, 0.0, 17.0};
//   ProposalSettings settings{-17.0, 17.0, {}, RefineCriterion::expected_feasibility, 0.05, 2};
//   std::vector<double> next = propose_angles(models, 4.8, evaluated, settings);  // 4.8 first
#pragma once

#include <vector>

#include "pantopt/doe/contour_criterion.hpp"
#include "pantopt/doe/direction_models.hpp"
#include "pantopt/doe/mismatch_model.hpp"

namespace pantopt::doe {

// How a believer pick conditions the models on the angles proposed before it.
enum class BelieverUpdate {
  held_hyperparameters,  // Kriging: incremental Cholesky update, hyperparameters held (default)
  refactorise,           // Kriging: the same model from a new factorisation (for checking)
  refit,                 // a new fit, hyperparameters searched again (as before 2026-12-17)
};

// A batch's picks lie within this many root sd (or tolerances, if more) of the estimate.
inline constexpr double kRootWindowSd = 3.0;

struct ProposalSettings {
  double angle_min_deg = -17.0;
  double angle_max_deg = 17.0;
  std::vector<double> extra_inputs;  // after the angle in each surrogate's input vector
  RefineCriterion criterion = RefineCriterion::expected_feasibility;
  double tolerance_deg = 0.05;
  int batch = 1;  // at most this many angles (the campaign caps it by the budget left)
  BelieverUpdate believer = BelieverUpdate::held_hyperparameters;
};

// The root's posterior at the estimate by the delta method: sd(D) / |D'| and the noise floor
// sd(D noise) / |D'| (both infinite where |D'| < 1e-9 N/deg).
struct RootPosterior {
  double sd_deg = 0.0;
  double noise_floor_deg = 0.0;
};
RootPosterior root_posterior(const MismatchModel& mismatch, double estimate_deg);

// evaluated_deg: every angle evaluated so far (failed ones included), in any order.
std::vector<double> propose_angles(const DirectionModels& models, double estimate_deg,
                                   const std::vector<double>& evaluated_deg,
                                   const ProposalSettings& settings);

}  // namespace pantopt::doe
