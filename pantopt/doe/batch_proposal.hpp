// Batch proposal: the next angles a campaign evaluates (in both directions), asked of the fitted
// direction models; the campaign evaluates them, refits and asks again (ask/tell).
//
// First the estimate itself (the verification candidate, and a secant-like step towards the zero
// of D = U_down - U_up), unless an evaluated angle lies within 0.2 tolerance of it; then, up to
// `batch` angles, the maxima of the contour criterion on D over a 2001-point grid of the angle
// bounds, each at least 0.2 tolerance from every evaluated or proposed angle, with kriging-believer
// updates (the models refitted with their own mean at the angles proposed so far). When a believer
// refit is so sure of itself that the criterion vanishes everywhere, the batch is filled from the
// fitted models, a tolerance away from what is proposed. Empty: nothing left to learn on the grid.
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

namespace pantopt::doe {

struct ProposalSettings {
  double angle_min_deg = -17.0;
  double angle_max_deg = 17.0;
  std::vector<double> extra_inputs;  // after the angle in each surrogate's input vector
  RefineCriterion criterion = RefineCriterion::expected_feasibility;
  double tolerance_deg = 0.05;
  int batch = 1;  // at most this many angles (the campaign caps it by the budget left)
};

// evaluated_deg: every angle evaluated so far (failed ones included), in any order.
std::vector<double> propose_angles(const DirectionModels& models, double estimate_deg,
                                   const std::vector<double>& evaluated_deg,
                                   const ProposalSettings& settings);

}  // namespace pantopt::doe
