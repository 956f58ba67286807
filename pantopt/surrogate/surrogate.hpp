// Surrogate: the interface every metamodel of pantopt implements (polynomial least squares,
// Kriging). One model maps a continuous input vector (the baffle angle, later also the speed) to
// one output (an uplift in N).
//
// A Surrogate is a fitted model: a builder (builder.hpp) trains it from a sample set, and it only
// answers const queries (no refit; share one by std::shared_ptr<const Surrogate>):
//
// Example:
//   #include "pantopt/surrogate/builder.hpp"
//   SampleSet data(1);
//   for (double angle_deg : {-17.0, 0.0, 17.0}) data.add({angle_deg}, 10.0 + 3.0 * angle_deg);
//   std::shared_ptr<const Surrogate> model = make_builder(SurrogateOptions{})->train(data);
//   Prediction p = model->predict({4.75});            // mean, variance and their gradients in x
//   FitSummary s = model->summary();                  // hyperparameters, LOO RMSE, Q2, warnings
//   BatchPrediction b = model->predict_batch({-5.0, 0.0, 5.0}, 1, PredictOutputs::mean_variance);
//
// predict() is const and thread-compatible; the gradients are with respect to the raw (unscaled)
// inputs, in output units per input unit. predict_batch() predicts at many points in one call (a
// row-major matrix, one point of the model's dimension per row) with only the outputs asked for;
// Kriging does it with matrix products (one pass over the cross-correlations, one triangular
// product for the variances), far faster than predict() point by point.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "pantopt/surrogate/sample_set.hpp"

namespace pantopt::surrogate {

struct Prediction {
  double mean = 0.0;
  double variance = 0.0;  // >= 0; for least squares the variance of the fitted mean
  std::vector<double> mean_gradient;
  std::vector<double> variance_gradient;
};

// What predict_batch() computes: each level adds to the one before it.
enum class PredictOutputs { mean, mean_variance, with_gradients };

// Results at m points. mean: m values; variance: m values (>= 0) unless only the mean was asked
// for; mean_gradient and variance_gradient: m x dim, row-major (point i's gradient in
// [i * dim, (i + 1) * dim)), only with PredictOutputs::with_gradients.
struct BatchPrediction {
  std::size_t dim = 0;
  std::vector<double> mean;
  std::vector<double> variance;
  std::vector<double> mean_gradient;
  std::vector<double> variance_gradient;
  std::size_t size() const { return mean.size(); }
};

struct FitSummary {
  std::string model;  // "kriging(matern52, constant trend)", "linear", ...
  std::vector<std::pair<std::string, double>> hyperparameters;
  double log_likelihood = 0.0;  // concentrated log-likelihood (Kriging only)
  double loo_rmse = 0.0;
  double q2 = 0.0;  // 1 - PRESS / total sum of squares
  // NaN where a sample has no leave-one-out residual (without it, the trend is not identified).
  std::vector<double> standardized_loo_residuals;
  std::size_t samples = 0;
  bool converged = true;
  std::vector<std::string> warnings;  // jitter added, nugget estimated at its bound, ...
};

// Throws pantopt::Error unless points.size() is a whole multiple of dim (dim > 0).
void check_batch_shape(const std::vector<double>& points, std::size_t dim);

class Surrogate {
 public:
  virtual ~Surrogate() = default;
  virtual Prediction predict(const std::vector<double>& x) const = 0;
  // points: row-major, points.size() a multiple of the model's input dimension `dim`. The default
  // calls predict() per point; throws pantopt::Error when points.size() is not a multiple of dim.
  virtual BatchPrediction predict_batch(const std::vector<double>& points, std::size_t dim,
                                        PredictOutputs outputs) const;
  virtual FitSummary summary() const = 0;
  // Variance of the noise the fit attributes to the observations (output units squared): the
  // Kriging nugget times the process variance; 0 for a model that interpolates or does not say.
  virtual double noise_variance() const { return 0.0; }
};

}  // namespace pantopt::surrogate
