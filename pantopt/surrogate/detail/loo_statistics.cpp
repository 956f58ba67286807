#include "pantopt/surrogate/detail/loo_statistics.hpp"

#include <cmath>
#include <limits>
#include <string>

namespace pantopt::surrogate::detail {

void set_loo_statistics(const Eigen::VectorXd& y, const Eigen::VectorXd& loo_error,
                        const Eigen::VectorXd& loo_variance, FitSummary& summary) {
  constexpr double kUndefined = std::numeric_limits<double>::quiet_NaN();
  double press = 0.0;
  Eigen::Index defined = 0;
  summary.standardized_loo_residuals.clear();
  for (Eigen::Index i = 0; i < y.size(); ++i) {
    if (std::isnan(loo_error[i])) {
      summary.standardized_loo_residuals.push_back(kUndefined);
      continue;
    }
    press += loo_error[i] * loo_error[i];
    ++defined;
    summary.standardized_loo_residuals.push_back(
        loo_variance[i] > 0.0 ? loo_error[i] / std::sqrt(loo_variance[i]) : 0.0);
  }
  // Over the samples with a residual: the mean squared LOO error against the data's variance.
  const double total = (y.array() - y.mean()).square().sum();
  const double mean_press = defined > 0 ? press / static_cast<double>(defined) : 0.0;
  summary.loo_rmse = std::sqrt(mean_press);
  summary.q2 = total > 0.0 ? 1.0 - mean_press * static_cast<double>(y.size()) / total
                           : (mean_press == 0.0 ? 1.0 : -std::numeric_limits<double>::infinity());
  const Eigen::Index undefined = y.size() - defined;
  if (undefined > 0)
    summary.warnings.push_back(
        std::to_string(undefined) + " of the " + std::to_string(y.size()) +
        (undefined == 1 ? " samples has" : " samples have") +
        " no leave-one-out residual (without it, the other samples do not identify the trend: "
        "e.g. the only sample at a speed); LOO RMSE and Q2 are over the other " +
        std::to_string(defined));
}

}  // namespace pantopt::surrogate::detail
