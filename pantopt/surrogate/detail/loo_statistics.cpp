#include "pantopt/surrogate/detail/loo_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace pantopt::surrogate::detail {

void set_loo_statistics(const Eigen::VectorXd& y, const Eigen::VectorXd& loo_error,
                        const Eigen::VectorXd& loo_variance, FitSummary& summary,
                        const std::vector<bool>& undefined) {
  constexpr double kUndefined = std::numeric_limits<double>::quiet_NaN();
  const std::string kWarningPrefix = "leave-one-out: ";
  const auto is_undefined = [&](Eigen::Index i) {
    return static_cast<std::size_t>(i) < undefined.size() && undefined[static_cast<std::size_t>(i)];
  };
  double press = 0.0, sum = 0.0;
  Eigen::Index defined = 0;
  summary.standardized_loo_residuals.clear();
  for (Eigen::Index i = 0; i < y.size(); ++i) {
    if (is_undefined(i)) {
      summary.standardized_loo_residuals.push_back(kUndefined);
      continue;
    }
    press += loo_error[i] * loo_error[i];
    sum += y[i];
    ++defined;
    summary.standardized_loo_residuals.push_back(
        loo_variance[i] > 0.0 ? loo_error[i] / std::sqrt(loo_variance[i]) : 0.0);
  }
  auto& warnings = summary.warnings;  // a conditioned copy recomputes its own
  warnings.erase(
      std::remove_if(warnings.begin(), warnings.end(),
                     [&](const std::string& w) { return w.rfind(kWarningPrefix, 0) == 0; }),
      warnings.end());
  if (defined == 0) {
    summary.loo_rmse = summary.q2 = kUndefined;
    return;
  }
  const double mean = sum / static_cast<double>(defined);
  double total = 0.0;
  for (Eigen::Index i = 0; i < y.size(); ++i)
    if (!is_undefined(i)) total += (y[i] - mean) * (y[i] - mean);
  // The defined samples all equal (replicates, the rest undefined): against all samples' spread,
  // PRESS scaled to all of them.
  if (!(total > 0.0) && defined < y.size())
    total = (y.array() - y.mean()).square().sum() * static_cast<double>(defined) /
            static_cast<double>(y.size());
  summary.loo_rmse = std::sqrt(press / static_cast<double>(defined));
  summary.q2 = total > 0.0 ? 1.0 - press / total
                           : (press == 0.0 ? 1.0 : -std::numeric_limits<double>::infinity());
  const Eigen::Index left_out = y.size() - defined;
  if (left_out > 0)
    warnings.push_back(kWarningPrefix + std::to_string(left_out) + " of the " +
                       std::to_string(y.size()) +
                       (left_out == 1 ? " samples has" : " samples have") +
                       " no residual (without it, the other samples do not identify the trend: "
                       "e.g. the only sample at a speed); LOO RMSE and Q2 are over the other " +
                       std::to_string(defined));
}

}  // namespace pantopt::surrogate::detail
