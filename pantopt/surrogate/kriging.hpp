// Kriging: universal kriging (Gaussian-process regression with a polynomial trend) with an
// anisotropic Matern-5/2 or Gaussian correlation and an optional nugget. Inputs are scaled to the
// unit box and outputs standardised internally; the length-scales (and nugget) maximise the
// concentrated log-likelihood (L-BFGS, several starts, analytic gradients; above 400 samples the
// starts run on a designed subset of 250 and one search at full size continues from the best,
// from 1000 samples by way of a second subset of 500: kriging/hyperparameter_search.hpp).
// A Kriging is a fitted model, made by a KrigingBuilder (one kernel, one nugget mode) or a
// KrigingSelection (the likeliest of several KrigingBuilders' fits); it is a copyable value.
//
// Example:
//   #include "pantopt/surrogate/surrogate_options.hpp"
//   SampleSet data(1);                        // uplift (N) over the baffle angle (deg)
//   for (double angle_deg : {-17.0, -8.0, 0.0, 8.0, 17.0}) data.add({angle_deg}, 40.0 + angle_deg);
//   SurrogateOptions options;                 // Matern-5/2, constant trend, no nugget, 5 starts
//   options.trend = TrendKind::linear;
//   const KrigingBuilder builder(options);    // throws pantopt::Error on invalid options
//   Kriging model = builder.train_kriging(data);  // throws pantopt::Error on unusable data
//   Prediction p = model.predict({4.75});     // mean, universal-kriging variance, gradients in x
//   BatchPrediction b = model.predict_batch({-4.0, 0.0, 4.0}, 1, PredictOutputs::mean);
//   FitSummary s = model.summary();           // length_scale[x1] (raw units), sigma2, LOO, Q2
//   std::vector<double> c = model.posterior_covariance({{4.0}, {5.0}});  // 2 x 2, row-major
//   options.nugget = NuggetMode::automatic;   // without and with an estimated nugget: the likelier
//   std::shared_ptr<const Surrogate> chosen = KrigingSelection(options).train(data);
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

#include "pantopt/surrogate/builder.hpp"
#include "pantopt/surrogate/surrogate.hpp"
#include "pantopt/surrogate/surrogate_options.hpp"

namespace pantopt::surrogate {

class KrigingBuilder;
class KrigingSelection;

// A fitted Kriging model (made by KrigingBuilder or KrigingSelection).
class Kriging : public Surrogate {
 public:
  Kriging(const Kriging& other);
  Kriging& operator=(const Kriging& other);
  ~Kriging() override;

  Prediction predict(const std::vector<double>& x) const override;
  // Matrix products over blocks of points, on up to two threads when the work is large (see
  // surrogate.hpp); agrees with predict() to rounding.
  BatchPrediction predict_batch(const std::vector<double>& points, std::size_t dim,
                                PredictOutputs outputs) const override;
  FitSummary summary() const override;
  double noise_variance() const override;
  // The joint posterior covariance of the model's latent function at the points (raw inputs, each
  // of the data's dimension), in output units squared: n x n, row-major (element (i, j) at
  // i * n + j). Its diagonal is predict().variance (up to rounding; predict() clamps a negative
  // rounding residue to 0); symmetric and positive semi-definite up to rounding; all zero for a
  // constant model. For sampling joint posterior paths. Throws pantopt::Error for a point of the
  // wrong dimension.
  std::vector<double> posterior_covariance(const std::vector<std::vector<double>>& points) const;
  // A copy conditioned on more samples with every hyperparameter of this fit held (length-scales,
  // nugget, process variance, input box and output scaling), as in a kriging-believer step: the
  // trend coefficients and weights are those of the enlarged data, by an incremental Cholesky
  // update (O(n^2 m)); refactorise = true builds the same model from a new factorisation. Its
  // summary keeps this fit's hyperparameters, with the samples and LOO of the enlarged data.
  // Throws pantopt::Error for a sample of the wrong dimension, for a constant model given other
  // values, or when a new point repeats one without a nugget.
  Kriging conditioned_on(const SampleSet& extra, bool refactorise = false) const;
  // The kernels that factorise the correlation matrix ("Eigen", or OpenBLAS's LAPACK for large
  // n when built with it), for benchmark reports.
  static std::string linear_algebra();

 private:
  friend class KrigingBuilder;
  friend class KrigingSelection;
  struct Impl;
  explicit Kriging(std::unique_ptr<Impl> impl);
  // The exact fit of one kernel and nugget mode (at most the exact-fit limit of samples).
  static std::unique_ptr<Impl> fit_exact(const SurrogateOptions& options, const SampleSet& data);
  // fit_exact() or a selection (fit: SampleSet -> unique_ptr<Impl>) on the data, or on a designed
  // subset above the exact-fit limit; defined and used in kriging.cpp only.
  template <class Fit>
  static std::unique_ptr<Impl> trained(const SampleSet& data, const Fit& fit);
  std::unique_ptr<Impl> impl_;
};

// Fits one kernel and one nugget mode (none, fixed or estimated; SurrogateOptions::kind is
// ignored). Throws pantopt::Error at construction when the options break validate()'s rule or
// ask for a choice (kernel "auto", nugget automatic: a KrigingSelection).
class KrigingBuilder : public SurrogateBuilder {
 public:
  explicit KrigingBuilder(const SurrogateOptions& options = SurrogateOptions());
  const SurrogateOptions& options() const { return options_; }
  // Either succeeds with finite statistics (likelihood, hyperparameters, LOO) or throws
  // pantopt::Error naming the data's range: outputs whose spread overflows double arithmetic
  // (about 1e154 and more), too few points for the trend, points that do not identify it.
  Kriging train_kriging(const SampleSet& data) const;
  std::shared_ptr<const Surrogate> train(const SampleSet& data) const override;

 private:
  std::unique_ptr<Kriging::Impl> trained(const SampleSet& data) const;
  SurrogateOptions options_;
};

// Model selection by likelihood: fits every candidate and keeps the highest score, the
// log-likelihood minus kNoiseEvidenceLogLik for a candidate that used an estimated nugget (an
// estimated nugget must earn its extra parameter; duplicate inputs turn "none" into "estimated")
// and minus kNoiseEvidenceLogLik again for one with a length-scale on its lower bound (1 % of
// the input's range: a near-white-noise fit whose slope between samples means nothing);
// ties go to the earlier candidate. The model says what it chose in a warning ("kriging: chose
// ... by log-likelihood (each candidate's model and log-likelihood)"). Above the exact-fit limit
// every candidate is fitted to the same designed subset.
class KrigingSelection : public SurrogateBuilder {
 public:
  // Throws pantopt::Error when there is no candidate.
  explicit KrigingSelection(std::vector<KrigingBuilder> candidates);
  // The candidates of options' choices: every kernel of kernel_kinds() when choose_kernel
  // (outer), nugget none then estimated when the nugget is automatic (inner); the options' own
  // kernel or nugget otherwise. Throws pantopt::Error when the options break validate()'s rule.
  explicit KrigingSelection(const SurrogateOptions& options);
  const std::vector<KrigingBuilder>& candidates() const { return candidates_; }
  // Throws pantopt::Error as a candidate's fit does, or when no candidate has a finite
  // likelihood.
  Kriging train_kriging(const SampleSet& data) const;
  std::shared_ptr<const Surrogate> train(const SampleSet& data) const override;

 private:
  std::unique_ptr<Kriging::Impl> trained(const SampleSet& data) const;
  std::vector<KrigingBuilder> candidates_;
};

}  // namespace pantopt::surrogate
