// Kriging: universal kriging (Gaussian-process regression with a polynomial trend) with an
// anisotropic Matern-5/2 or Gaussian correlation and an optional nugget. Inputs are scaled to the
// unit box and outputs standardised internally; the length-scales (and nugget) maximise the
// concentrated log-likelihood (L-BFGS, several starts, analytic gradients; above 400 samples the
// starts run on a designed subset of 250 and one search at full size continues from the best).
//
// Example:
//   #include "pantopt/surrogate/surrogate_options.hpp"
//   SampleSet data(1);                        // uplift (N) over the baffle angle (deg)
//   for (double angle_deg : {-17.0, -8.0, 0.0, 8.0, 17.0}) data.add({angle_deg}, 40.0 + angle_deg);
//   SurrogateOptions options;                 // Matern-5/2, constant trend, no nugget, 5 starts
//   options.trend = TrendKind::linear;
//   Kriging model(options);
//   model.fit(data);                          // throws pantopt::Error on unusable data
//   Prediction p = model.predict({4.75});     // mean, universal-kriging variance, gradients in x
//   BatchPrediction b = model.predict_batch({-4.0, 0.0, 4.0}, 1, PredictOutputs::mean);
//   FitSummary s = model.summary();           // length_scale[x1] (raw units), sigma2, LOO, Q2
//   std::vector<double> c = model.posterior_covariance({{4.0}, {5.0}});  // 2 x 2, row-major
//
// Duplicate inputs switch the nugget from none to estimated (with a warning); constant outputs
// give a model predicting that constant with zero variance (with a warning). The nugget tau is
// relative to the process variance: the noise variance is tau * sigma2 ("noise_variance").
//
// Size: up to 2000 samples the fit is exact (memory about 3 n^2 doubles at the peak). Beyond 2000
// it fits an exact Kriging to a designed subset of 2000 samples (greedy maximin in the unit box:
// space-filling, repeats dropped) and says so in the model name ("... on a designed subset of
// 2000 of 20000 samples") and in a warning; predictions then ignore the other samples.
// With the data's noise scales s_i (SampleSet::noise_scales) a nugget (fixed or estimated) gives
// sample i the noise variance tau * s_i * sigma2 (R + tau diag(s) in the likelihood, its gradient,
// the fit and leave-one-out); noise_variance() stays tau * sigma2 (scale 1) and predictions and
// posterior_covariance() stay those of the latent function. Without a nugget the scales are
// ignored; empty scales take exactly the homoscedastic code path.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "pantopt/surrogate/surrogate.hpp"
#include "pantopt/surrogate/surrogate_options.hpp"

namespace pantopt::surrogate {

class Kriging : public Surrogate {
 public:
  explicit Kriging(const SurrogateOptions& options = SurrogateOptions());
  Kriging(const Kriging& other);
  Kriging& operator=(const Kriging& other);
  ~Kriging() override;

  // Either succeeds with finite statistics (likelihood, hyperparameters, LOO) or throws
  // pantopt::Error naming the data's range: outputs whose spread overflows double arithmetic
  // (about 1e154 and more), or no candidate of the model selection with a finite likelihood.
  void fit(const SampleSet& data) override;
  Prediction predict(const std::vector<double>& x) const override;
  // Matrix products over blocks of points, on up to two threads when the work is large (see
  // surrogate.hpp); agrees with predict() to rounding.
  BatchPrediction predict_batch(const std::vector<double>& points, std::size_t dim,
                                PredictOutputs outputs) const override;
  FitSummary summary() const override;
  std::unique_ptr<Surrogate> clone() const override;
  double noise_variance() const override;
  // The joint posterior covariance of the model's latent function at the points (raw inputs, each
  // of the data's dimension), in output units squared: n x n, row-major (element (i, j) at
  // i * n + j). Its diagonal is predict().variance (up to rounding; predict() clamps a negative
  // rounding residue to 0); symmetric and positive semi-definite up to rounding; all zero for a
  // constant model. For sampling joint posterior paths. Throws pantopt::Error before fit() or for
  // a point of the wrong dimension.
  std::vector<double> posterior_covariance(const std::vector<std::vector<double>>& points) const;
  // A copy conditioned on more samples with every hyperparameter of this fit held (length-scales,
  // nugget, process variance, input box and output scaling), as in a kriging-believer step: the
  // trend coefficients and weights are those of the enlarged data, by an incremental Cholesky
  // update (O(n^2 m)); refactorise = true builds the same model from a new factorisation. Its
  // summary keeps this fit's hyperparameters, with the samples and LOO of the enlarged data.
  // Throws pantopt::Error before fit(), for a sample of the wrong dimension, for a constant model
  // given other values, or when a new point repeats one without a nugget.
  Kriging conditioned_on(const SampleSet& extra, bool refactorise = false) const;
  // The kernels that factorise the correlation matrix ("Eigen", or OpenBLAS's LAPACK for large
  // n when built with it), for benchmark reports.
  static std::string linear_algebra();

 private:
  void fit_selected(const SampleSet& data);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pantopt::surrogate
