#include "pantopt/surrogate/detail/loo_statistics.hpp"

#include <cmath>
#include <limits>

namespace pantopt::surrogate::detail {

void set_loo_statistics(const Eigen::VectorXd& y, const Eigen::VectorXd& loo_error,
                        const Eigen::VectorXd& loo_variance, FitSummary& summary) {
  const double press = loo_error.squaredNorm();
  const double total = (y.array() - y.mean()).square().sum();
  summary.loo_rmse = std::sqrt(press / static_cast<double>(y.size()));
  summary.q2 = total > 0.0 ? 1.0 - press / total
                           : (press == 0.0 ? 1.0 : -std::numeric_limits<double>::infinity());
  summary.standardized_loo_residuals.clear();
  for (Eigen::Index i = 0; i < y.size(); ++i)
    summary.standardized_loo_residuals.push_back(
        loo_variance[i] > 0.0 ? loo_error[i] / std::sqrt(loo_variance[i]) : 0.0);
}

}  // namespace pantopt::surrogate::detail
