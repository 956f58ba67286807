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

std::vector<MismatchPrediction> MismatchModel::predict_all(
    const std::vector<double>& angles_deg) const {
  const std::size_t dim = 1 + extra_inputs_.size();
  std::vector<double> points;
  points.reserve(angles_deg.size() * dim);
  for (double angle : angles_deg) {
    const auto x = input(angle);
    points.insert(points.end(), x.begin(), x.end());
  }
  const auto outputs = surrogate::PredictOutputs::with_gradients;
  const surrogate::BatchPrediction pd = down_.predict_batch(points, dim, outputs);
  const surrogate::BatchPrediction pu = up_.predict_batch(points, dim, outputs);
  std::vector<MismatchPrediction> result(angles_deg.size());
  for (std::size_t i = 0; i < angles_deg.size(); ++i)
    result[i] = {pd.mean[i] - pu.mean[i], std::sqrt(std::max(0.0, pd.variance[i] + pu.variance[i])),
                 pd.mean_gradient[i * dim] - pu.mean_gradient[i * dim]};
  return result;
}

double MismatchModel::noise_sd_N() const {
  return std::sqrt(down_.noise_variance() + up_.noise_variance());
}

}  // namespace pantopt::doe
