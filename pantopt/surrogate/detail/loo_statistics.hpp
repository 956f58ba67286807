// LOO statistics (internal): fills a FitSummary's leave-one-out fields from the LOO errors
// y_i - y_hat_(-i) and their predicted variances, for every surrogate alike.
//
//   set_loo_statistics(y, loo_error, loo_variance, summary);  // loo_rmse, q2, standardised
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "pantopt/surrogate/surrogate.hpp"

namespace pantopt::surrogate::detail {

// q2 = 1 - PRESS / sum (y - mean y)^2; 1 when both are 0 (constant data predicted exactly).
// Standardised residuals are error / sqrt(variance), 0 where the variance is 0. Samples marked
// undefined (the other samples do not identify the trend; empty: none) get a NaN residual and are
// left out of PRESS, the RMSE and Q2 (all three over the other samples), with a warning
// ("leave-one-out: ..."; one replaces any such warning already in summary). With every sample
// undefined, loo_rmse and q2 are NaN.
void set_loo_statistics(const Eigen::VectorXd& y, const Eigen::VectorXd& loo_error,
                        const Eigen::VectorXd& loo_variance, FitSummary& summary,
                        const std::vector<bool>& undefined = {});

}  // namespace pantopt::surrogate::detail
