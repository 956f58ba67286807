#include "pantopt/doe/mismatch_model.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace pantopt::doe {

MismatchModel::MismatchModel(const surrogate::Surrogate& down, const surrogate::Surrogate& up,
                             std::vector<double> extra_inputs)
    : down_(down), up_(up), extra_inputs_(std::move(extra_inputs)) {}

std::vector<double> MismatchModel::input(double angle_deg) const {
  std::vector<double> x{angle_deg};
  x.insert(x.end(), extra_inputs_.begin(), extra_inputs_.end());
  return x;
}

MismatchPrediction MismatchModel::predict(double angle_deg) const {
  const auto x = input(angle_deg);
  const auto pd = down_.predict(x);
  const auto pu = up_.predict(x);
  return {pd.mean - pu.mean, std::sqrt(std::max(0.0, pd.variance + pu.variance)),
          pd.mean_gradient[0] - pu.mean_gradient[0]};
}

double MismatchModel::noise_sd_N() const {
  return std::sqrt(down_.noise_variance() + up_.noise_variance());
}

}  // namespace pantopt::doe
