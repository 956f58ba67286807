#include "pantopt/surrogate/surrogate.hpp"

#include <string>

#include "pantopt/core/error.hpp"

namespace pantopt::surrogate {

void check_batch_shape(const std::vector<double>& points, std::size_t dim) {
  if (dim == 0 || points.size() % dim != 0)
    throw Error("predict_batch: " + std::to_string(points.size()) +
                " coordinates are not a whole number of points of dimension " +
                std::to_string(dim));
}

BatchPrediction Surrogate::predict_batch(const std::vector<double>& points, std::size_t dim,
                                         PredictOutputs outputs) const {
  check_batch_shape(points, dim);
  const std::size_t m = points.size() / dim;
  BatchPrediction b;
  b.dim = dim;
  b.mean.reserve(m);
  if (outputs != PredictOutputs::mean) b.variance.reserve(m);
  std::vector<double> x(dim);
  for (std::size_t i = 0; i < m; ++i) {
    x.assign(points.begin() + static_cast<std::ptrdiff_t>(i * dim),
             points.begin() + static_cast<std::ptrdiff_t>((i + 1) * dim));
    const Prediction p = predict(x);
    b.mean.push_back(p.mean);
    if (outputs == PredictOutputs::mean) continue;
    b.variance.push_back(p.variance);
    if (outputs != PredictOutputs::with_gradients) continue;
    const auto take = [&](const std::vector<double>& g, std::vector<double>& to) {
      if (g.size() == dim)
        to.insert(to.end(), g.begin(), g.end());
      else
        to.insert(to.end(), dim, 0.0);
    };
    take(p.mean_gradient, b.mean_gradient);
    take(p.variance_gradient, b.variance_gradient);
  }
  return b;
}

}  // namespace pantopt::surrogate
