// Speed proposal: in a campaign over several speeds, which candidate evaluation pair (an angle at
// one of the requested speeds) would locate the open optima best. The one model over angle and
// speed shares every pair among the speeds, so with noisy evaluations a pair at the highest
// speed, where the mismatch D = U_down - U_up is steepest, can locate the optimum at a low speed
// better than a pair there.
//
// For a candidate c and a target t (an optimum still open: its angle, speed and slope D'), a new
// pair at c would shrink the posterior variance of D at t, direction by direction (the two
// directions' models are independent), by cov_d(t, c)^2 / (var_d(c) + noise_d(c)), in N^2, from
// the models' joint posterior covariance (SpeedModels::uplift_covariance) and the noise variance
// of an evaluation at c's speed; over D'^2 that is the shrinkage of the root's variance (delta
// method, deg^2). root_variance_reductions() sums it over the targets, per candidate.
//
// Example:
//   #include "pantopt/core/evaluation_csv.hpp"
//   const SpeedModels models = fit_speed_models(read_evaluations_csv("uplift.csv"), {});
//   const std::vector<RootTarget> open = {{4.8, 250.0, 2.1}, {4.7, 300.0, 3.0}};
//   const std::vector<AngleAtSpeed> candidates = {{4.8, 250.0}, {4.6, 400.0}};
//   auto gains = root_variance_reductions(models, open, candidates);  // deg^2, one per candidate
#pragma once

#include <optional>
#include <vector>

#include "pantopt/doe/speed_model.hpp"

namespace pantopt::doe {

struct AngleAtSpeed {
  double angle_deg = 0.0;
  double speed_kmh = 0.0;
};

// An optimum still to be located: the estimate and the mismatch's slope there.
struct RootTarget {
  double angle_deg = 0.0;
  double speed_kmh = 0.0;
  double slope_N_per_deg = 0.0;  // dD/d angle at the estimate; a target with 0 adds nothing
};

// Per candidate, the sum over the targets of the expected shrinkage of the root variance (deg^2)
// from one more evaluation pair there. Empty when a direction's model gives no joint covariance
// (least squares).
std::optional<std::vector<double>> root_variance_reductions(
    const SpeedModels& models, const std::vector<RootTarget>& targets,
    const std::vector<AngleAtSpeed>& candidates);

}  // namespace pantopt::doe
