#include "pantopt/surrogate/kriging.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "pantopt/core/error.hpp"
#include "pantopt/surrogate/detail/loo_statistics.hpp"
#include "pantopt/surrogate/detail/polynomial_basis.hpp"
#include "pantopt/surrogate/detail/unit_box.hpp"
#include "pantopt/surrogate/kriging/blas.hpp"
#include "pantopt/surrogate/kriging/conditioning.hpp"
#include "pantopt/surrogate/kriging/hyperparameter_search.hpp"
#include "pantopt/surrogate/kriging/likelihood.hpp"
#include "pantopt/surrogate/kriging/prediction.hpp"
#include "pantopt/surrogate/kriging/subset.hpp"

namespace pantopt::surrogate {

namespace {

int degree_of(TrendKind trend) {
  switch (trend) {
    case TrendKind::constant:
      return 0;
    case TrendKind::linear:
      return 1;
    case TrendKind::quadratic:
      return 2;
  }
  return 0;
}

std::string model_name(const SurrogateOptions& o, NuggetMode nugget) {
  std::string name = "kriging(" + to_string(o.kernel) + ", " + to_string(o.trend) + " trend";
  if (nugget == NuggetMode::fixed) name += ", fixed nugget";
  if (nugget == NuggetMode::estimated) name += ", estimated nugget";
  return name + ")";
}

std::string format(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// Beyond this many samples training uses a designed subset of this size (see kriging.hpp).
constexpr std::size_t kExactFitLimit = 2000;

// A space-filling subset of `size` samples (kriging::maximin_subset in the unit box), so the
// result depends on the data alone.
SampleSet designed_subset(const SampleSet& data, std::size_t size) {
  const detail::UnitBox box(data);
  SampleSet subset(data.dim);
  for (Eigen::Index index : kriging::maximin_subset(box.scale_all(data).transpose(), size)) {
    const auto i = static_cast<std::size_t>(index);
    if (data.noise_scales.empty())
      subset.add(data.row(i), data.outputs[i]);
    else
      subset.add(data.row(i), data.outputs[i], data.noise_scales[i]);
  }
  return subset;
}

// validate(options), its message prefixed "kriging: ".
void validate_kriging(const SurrogateOptions& options) {
  try {
    validate(options);
  } catch (const Error& e) {
    throw Error(std::string("kriging: ") + e.what());
  }
}

}  // namespace

struct Kriging::Impl {
  detail::UnitBox box;
  double y_mean = 0.0;
  double y_sd = 1.0;
  bool constant = false;  // all outputs equal: predict y_mean with zero variance
  kriging::Problem problem;
  kriging::Factorisation factorisation;
  FitSummary summary;
  double noise_variance = 0.0;               // output units squared; 0 without a nugget
  bool length_scale_at_lower_bound = false;  // the search's flag (the selection weighs it)

  void fit_constant(const SampleSet& data, FitSummary& s);
};

Kriging::Kriging(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Kriging::Kriging(const Kriging& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}

Kriging& Kriging::operator=(const Kriging& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}

Kriging::~Kriging() = default;

void Kriging::Impl::fit_constant(const SampleSet& data, FitSummary& s) {
  constant = true;
  s.warnings.push_back("kriging: all " + std::to_string(data.size()) + " outputs equal " +
                       format(y_mean) + ": the model predicts this constant with zero variance");
  s.loo_rmse = 0.0;
  s.q2 = 1.0;
  s.standardized_loo_residuals.assign(data.size(), 0.0);
}

// "N outputs from LO to HI", for errors about the data.
std::string output_range(const SampleSet& data) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double y : data.outputs) {
    lo = std::min(lo, y);
    hi = std::max(hi, y);
  }
  return std::to_string(data.size()) + " outputs from " + format(lo) + " to " + format(hi);
}

// Throws unless every number of a fit is finite: values beyond what double arithmetic can square
// (|y| of about 1e154 and more) give an infinite or NaN variance or likelihood. The residuals the
// LOO marked undefined are NaN by design and skipped.
void require_finite_fit(const FitSummary& s, double y_mean, double y_sd, const SampleSet& data,
                        const std::vector<bool>& undefined_loo) {
  bool finite = std::isfinite(y_mean) && std::isfinite(y_sd) && std::isfinite(s.log_likelihood) &&
                std::isfinite(s.loo_rmse) && std::isfinite(s.q2);
  for (const auto& [name, value] : s.hyperparameters) finite = finite && std::isfinite(value);
  for (std::size_t i = 0; i < s.standardized_loo_residuals.size(); ++i)
    finite = finite && (std::isfinite(s.standardized_loo_residuals[i]) ||
                        (i < undefined_loo.size() && undefined_loo[i]));
  if (!finite)
    throw Error("kriging: the fit on " + output_range(data) +
                " has non-finite statistics (variance or likelihood overflow); check the stored "
                "values or rescale the output");
}

KrigingBuilder::KrigingBuilder(const SurrogateOptions& options) : options_(options) {
  validate_kriging(options);
  if (options.choose_kernel || options.nugget == NuggetMode::automatic)
    throw Error("kriging: a KrigingBuilder fits one kernel and one nugget mode, not kernel " +
                kernel_setting(options) + " and nugget " + nugget_setting(options) +
                "; a choice (\"auto\") is a KrigingSelection (make_builder() makes it)");
}

template <class Fit>
std::unique_ptr<Kriging::Impl> Kriging::trained(const SampleSet& data, const Fit& fit) {
  data.check_noise_scales();  // before a designed subset reads them
  if (data.size() <= kExactFitLimit) return fit(data);
  const SampleSet subset = designed_subset(data, kExactFitLimit);
  std::unique_ptr<Impl> impl = fit(subset);
  FitSummary& s = impl->summary;
  const std::string what = "a designed subset of " + std::to_string(subset.size()) + " of " +
                           std::to_string(data.size()) + " samples";
  s.model += " on " + what;
  s.warnings.push_back("kriging: " + std::to_string(data.size()) +
                       " samples exceed the exact-fit limit of " + std::to_string(kExactFitLimit) +
                       ": fitted to " + what +
                       " (greedy maximin in the unit box); the LOO statistics are the subset's");
  return impl;
}

std::unique_ptr<Kriging::Impl> KrigingBuilder::trained(const SampleSet& data) const {
  return Kriging::trained(data,
                          [this](const SampleSet& d) { return Kriging::fit_exact(options_, d); });
}

Kriging KrigingBuilder::train_kriging(const SampleSet& data) const {
  return Kriging(trained(data));
}

std::shared_ptr<const Surrogate> KrigingBuilder::train(const SampleSet& data) const {
  return std::shared_ptr<const Kriging>(new Kriging(trained(data)));
}

KrigingSelection::KrigingSelection(std::vector<KrigingBuilder> candidates)
    : candidates_(std::move(candidates)) {
  if (candidates_.empty()) throw Error("kriging: a model selection needs a candidate");
}

namespace {

std::vector<KrigingBuilder> candidates_of(const SurrogateOptions& requested) {
  validate_kriging(requested);
  std::vector<KernelKind> kernels{requested.kernel};
  if (requested.choose_kernel) kernels = kernel_kinds();
  std::vector<NuggetMode> nuggets{requested.nugget};
  if (requested.nugget == NuggetMode::automatic)
    nuggets = {NuggetMode::none, NuggetMode::estimated};
  std::vector<KrigingBuilder> candidates;
  for (KernelKind kernel : kernels)
    for (NuggetMode nugget : nuggets) {
      SurrogateOptions options = requested;
      options.kernel = kernel;
      options.nugget = nugget;
      options.choose_kernel = false;
      candidates.emplace_back(options);
    }
  return candidates;
}

}  // namespace

KrigingSelection::KrigingSelection(const SurrogateOptions& options)
    : KrigingSelection(candidates_of(options)) {}

// Model selection by likelihood over the candidates; an estimated nugget must earn its extra
// parameter by kNoiseEvidenceLogLik, and so must a length-scale on its lower bound (1 % of the
// input's range: neighbouring samples barely correlated, the model is its trend plus a spike at
// each sample, and its slope between samples means nothing; with noisy samples clustered near a
// root such a fit can tie with a smooth one).
std::unique_ptr<Kriging::Impl> KrigingSelection::trained(const SampleSet& data) const {
  return Kriging::trained(data, [this](const SampleSet& d) {
    std::unique_ptr<Kriging::Impl> best;
    double best_score = -std::numeric_limits<double>::infinity();
    std::string tried;
    for (const KrigingBuilder& candidate : candidates_) {
      std::unique_ptr<Kriging::Impl> fit = Kriging::fit_exact(candidate.options(), d);
      const double log_likelihood = fit->summary.log_likelihood;
      // The nugget actually used: duplicate inputs turn "none" into "estimated".
      const bool with_nugget = fit->problem.nugget == NuggetMode::estimated;
      const double score = log_likelihood - (with_nugget ? kNoiseEvidenceLogLik : 0.0) -
                           (fit->length_scale_at_lower_bound ? kNoiseEvidenceLogLik : 0.0);
      tried += (tried.empty() ? "" : ", ") + fit->summary.model + " " + format(log_likelihood) +
               (fit->length_scale_at_lower_bound ? " (a length-scale on its lower bound)" : "");
      if (score > best_score) {
        best_score = score;
        best = std::move(fit);
      }
    }
    if (!best)  // every candidate's likelihood was NaN or -inf: nothing to choose
      throw Error("kriging: no candidate model has a finite likelihood (" + tried + ") on " +
                  output_range(d) + "; check the stored values or rescale the output");
    best->summary.warnings.push_back("kriging: chose " + best->summary.model +
                                     " by log-likelihood (" + tried + ")");
    return best;
  });
}

Kriging KrigingSelection::train_kriging(const SampleSet& data) const {
  return Kriging(trained(data));
}

std::shared_ptr<const Surrogate> KrigingSelection::train(const SampleSet& data) const {
  return std::shared_ptr<const Kriging>(new Kriging(trained(data)));
}

std::unique_ptr<Kriging::Impl> Kriging::fit_exact(const SurrogateOptions& o,
                                                  const SampleSet& data) {
  auto impl = std::make_unique<Impl>();
  Impl& m = *impl;

  m.box = detail::UnitBox(data);
  const Eigen::MatrixXd u = m.box.scale_all(data);
  const Eigen::Map<const Eigen::VectorXd> y(data.outputs.data(),
                                            static_cast<Eigen::Index>(data.size()));
  const Eigen::Index n = y.size();
  const int degree = degree_of(o.trend);
  const Eigen::Index p = detail::polynomial_basis_size(u.cols(), degree);
  if (n < p + 1)
    throw Error("kriging with a " + to_string(o.trend) + " trend in " + std::to_string(u.cols()) +
                " inputs needs at least " + std::to_string(p + 1) + " points, got " +
                std::to_string(n));
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> trend_qr(
      detail::polynomial_design_matrix(u, degree));
  if (trend_qr.rank() < p)
    throw Error("kriging: the " + std::to_string(detail::count_distinct_rows(u)) +
                " distinct points do not identify the " + std::to_string(p) +
                " coefficients of the " + to_string(o.trend) +
                " trend; use a lower trend or add points that vary every input");

  FitSummary s;
  s.samples = static_cast<std::size_t>(n);
  m.noise_variance = 0.0;
  m.y_mean = y.mean();
  m.y_sd = std::sqrt((y.array() - m.y_mean).square().mean());
  if (!std::isfinite(m.y_mean) || !std::isfinite(m.y_sd))
    throw Error("kriging: the mean or spread of " + output_range(data) +
                " is not finite in double arithmetic; check the stored values or rescale the "
                "output");
  NuggetMode nugget = o.nugget;
  if (!(y.maxCoeff() > y.minCoeff())) {
    s.model = model_name(o, nugget);
    m.fit_constant(data, s);
    m.summary = std::move(s);
    return impl;
  }
  const std::size_t distinct = detail::count_distinct_rows(u);
  if (distinct < static_cast<std::size_t>(n) && nugget == NuggetMode::none) {
    nugget = NuggetMode::estimated;
    s.warnings.push_back("kriging: " + std::to_string(static_cast<std::size_t>(n) - distinct) +
                         " duplicate input points: the nugget is estimated instead of none");
  }
  s.model = model_name(o, nugget);

  const Eigen::VectorXd z = (y.array() - m.y_mean) / m.y_sd;
  m.problem = kriging::make_problem(u, z, o.kernel, degree, nugget, o.nugget_value);
  if (nugget != NuggetMode::none && !data.noise_scales.empty())
    m.problem.noise_scales = Eigen::Map<const Eigen::VectorXd>(data.noise_scales.data(), n);
  const kriging::SearchResult search = kriging::maximise_likelihood(m.problem, o.starts, o.seed);
  m.factorisation = kriging::factorise(m.problem, search.log_params);
  const kriging::Factorisation& f = m.factorisation;

  if (!search.converged)
    s.warnings.push_back("kriging: no likelihood optimisation start converged; kept the best of " +
                         std::to_string(std::max(o.starts, 1)) + " starts");
  s.converged = search.converged;
  if (search.starts_failed > 0)
    s.warnings.push_back("kriging: " + std::to_string(search.starts_failed) +
                         " likelihood starts failed (correlation matrix not positive definite)");
  if (f.jitter > 0.0)
    s.warnings.push_back("kriging: added a jitter of " + format(f.jitter) +
                         " to the correlation diagonal (matrix not positive definite)");
  if (search.length_scale_at_bound)
    s.warnings.push_back("kriging: a length-scale is at its bound [0.01, 10] x input range");
  m.length_scale_at_lower_bound = search.length_scale_at_lower_bound;
  if (search.nugget_at_upper_bound)
    s.warnings.push_back("kriging: the nugget is at its upper bound (output looks like noise)");

  const kriging::LeaveOneOut loo = kriging::closed_form_loo(f);
  detail::set_loo_statistics(y, m.y_sd * loo.error, m.y_sd * m.y_sd * loo.variance, s,
                             loo.undefined);
  // Prediction, LOO and the posterior covariance use L^-1 only: the factor's n^2 doubles go.
  m.factorisation.lower = Eigen::MatrixXd();

  for (Eigen::Index k = 0; k < u.cols(); ++k)
    s.hyperparameters.emplace_back("length_scale[x" + std::to_string(k + 1) + "]",
                                   m.box.range[k] / f.inv_length_scales[k]);
  const double sigma2 = f.sigma2 * m.y_sd * m.y_sd;
  s.hyperparameters.emplace_back("sigma2", sigma2);
  if (nugget != NuggetMode::none) {
    m.noise_variance = f.nugget * sigma2;
    s.hyperparameters.emplace_back("nugget", f.nugget);
    s.hyperparameters.emplace_back("noise_variance", m.noise_variance);
  }
  s.log_likelihood = f.log_likelihood - static_cast<double>(n) * std::log(m.y_sd);
  require_finite_fit(s, m.y_mean, m.y_sd, data, loo.undefined);
  m.summary = std::move(s);
  return impl;
}

Prediction Kriging::predict(const std::vector<double>& x) const {
  const Impl& m = *impl_;
  const Eigen::VectorXd u = m.box.scale(x);
  Prediction p;
  if (m.constant) {
    p.mean = m.y_mean;
    p.mean_gradient.assign(x.size(), 0.0);
    p.variance_gradient.assign(x.size(), 0.0);
    return p;
  }
  const kriging::StandardPrediction s =
      kriging::predict_standardised(m.problem, m.factorisation, u);
  p.mean = m.y_mean + m.y_sd * s.mean;
  p.variance = m.y_sd * m.y_sd * s.variance;
  for (Eigen::Index k = 0; k < u.size(); ++k) {
    p.mean_gradient.push_back(m.y_sd * s.mean_gradient[k] / m.box.range[k]);
    p.variance_gradient.push_back(m.y_sd * m.y_sd * s.variance_gradient[k] / m.box.range[k]);
  }
  return p;
}

BatchPrediction Kriging::predict_batch(const std::vector<double>& points, std::size_t dim,
                                       PredictOutputs outputs) const {
  const Impl& m = *impl_;
  check_batch_shape(points, dim);
  if (static_cast<Eigen::Index>(dim) != m.box.lo.size())
    throw Error("kriging predict_batch: points have " + std::to_string(dim) +
                " inputs, the model has " + std::to_string(m.box.lo.size()));
  const Eigen::Index d = static_cast<Eigen::Index>(dim);
  const Eigen::Index count = static_cast<Eigen::Index>(points.size() / dim);
  const Eigen::Map<const Eigen::MatrixXd> raw(points.data(), d, count);
  BatchPrediction b;
  b.dim = dim;
  const std::size_t size = static_cast<std::size_t>(count);
  const bool variance = outputs != PredictOutputs::mean;
  const bool gradients = outputs == PredictOutputs::with_gradients;
  if (m.constant) {
    b.mean.assign(size, m.y_mean);
    if (variance) b.variance.assign(size, 0.0);
    if (gradients) {
      b.mean_gradient.assign(size * dim, 0.0);
      b.variance_gradient.assign(size * dim, 0.0);
    }
    return b;
  }
  const Eigen::MatrixXd u =
      (raw.colwise() - m.box.lo).array().colwise() / m.box.range.array();  // d x count
  const kriging::StandardBatch s =
      kriging::predict_batch_standardised(m.problem, m.factorisation, u, outputs, 2);
  b.mean.resize(size);
  Eigen::Map<Eigen::VectorXd>(b.mean.data(), count) = m.y_mean + m.y_sd * s.mean.array();
  const double y_var = m.y_sd * m.y_sd;
  if (variance) {
    b.variance.resize(size);
    Eigen::Map<Eigen::VectorXd>(b.variance.data(), count) = y_var * s.variance;
  }
  if (gradients) {
    b.mean_gradient.resize(size * dim);
    b.variance_gradient.resize(size * dim);
    const Eigen::ArrayXd per_raw = m.box.range.array().inverse();
    Eigen::Map<Eigen::MatrixXd>(b.mean_gradient.data(), d, count) =
        (m.y_sd * s.mean_gradient).array().colwise() * per_raw;
    Eigen::Map<Eigen::MatrixXd>(b.variance_gradient.data(), d, count) =
        (y_var * s.variance_gradient).array().colwise() * per_raw;
  }
  return b;
}

std::vector<double> Kriging::posterior_covariance(
    const std::vector<std::vector<double>>& points) const {
  const Impl& m = *impl_;
  const Eigen::Index count = static_cast<Eigen::Index>(points.size());
  const Eigen::Index dim = m.box.lo.size();
  Eigen::MatrixXd u(dim, count);
  for (Eigen::Index j = 0; j < count; ++j) {
    const auto& x = points[static_cast<std::size_t>(j)];
    if (static_cast<Eigen::Index>(x.size()) != dim)
      throw Error("kriging posterior_covariance: point " + std::to_string(j + 1) + " has " +
                  std::to_string(x.size()) + " inputs, the model has " + std::to_string(dim));
    u.col(j) = m.box.scale(x);
  }
  std::vector<double> result(static_cast<std::size_t>(count * count), 0.0);
  if (m.constant || count == 0) return result;
  const Eigen::MatrixXd c =
      kriging::posterior_covariance_standardised(m.problem, m.factorisation, u);
  for (Eigen::Index i = 0; i < count; ++i)
    for (Eigen::Index j = 0; j < count; ++j)
      result[static_cast<std::size_t>(i * count + j)] = m.y_sd * m.y_sd * c(i, j);
  return result;
}

std::string Kriging::linear_algebra() { return kriging::linear_algebra(); }

FitSummary Kriging::summary() const { return impl_->summary; }

double Kriging::noise_variance() const { return impl_->noise_variance; }

Kriging Kriging::conditioned_on(const SampleSet& extra, bool refactorise) const {
  const Impl& m = *impl_;
  const Eigen::Index dim = m.box.lo.size();
  if (static_cast<Eigen::Index>(extra.dim) != dim)
    throw Error("kriging conditioned_on: samples of " + std::to_string(extra.dim) +
                " inputs, the model has " + std::to_string(dim));
  // The points get the model's own noise (scale 1), the believer's use.
  if (!extra.noise_scales.empty())
    throw Error("kriging conditioned_on: points with noise scales are not supported");
  Kriging result(*this);
  if (extra.size() == 0) return result;
  if (m.constant) {
    for (double y : extra.outputs)
      if (y != m.y_mean)
        throw Error("kriging conditioned_on: a constant model cannot be conditioned on " +
                    format(y) + " (it predicts " + format(m.y_mean) + "); fit the data again");
    return result;
  }
  const Eigen::Index count = static_cast<Eigen::Index>(extra.size());
  Eigen::MatrixXd u(count, dim);
  Eigen::VectorXd z(count);
  for (Eigen::Index i = 0; i < count; ++i) {
    u.row(i) = m.box.scale(extra.row(static_cast<std::size_t>(i))).transpose();
    z[i] = (extra.outputs[static_cast<std::size_t>(i)] - m.y_mean) / m.y_sd;
  }
  kriging::Conditioned c = kriging::condition(m.problem, m.factorisation, u, z, refactorise);
  Impl& r = *result.impl_;
  r.problem = std::move(c.problem);
  r.factorisation = std::move(c.factorisation);
  FitSummary& s = r.summary;
  s.samples = static_cast<std::size_t>(r.problem.size());
  const kriging::LeaveOneOut loo = kriging::closed_form_loo(r.factorisation);
  const Eigen::VectorXd y = (m.y_mean + m.y_sd * r.problem.z.array()).matrix();
  detail::set_loo_statistics(y, m.y_sd * loo.error, m.y_sd * m.y_sd * loo.variance, s,
                             loo.undefined);
  s.log_likelihood =
      r.factorisation.log_likelihood - static_cast<double>(r.problem.size()) * std::log(m.y_sd);
  s.warnings.push_back("kriging: conditioned on " + std::to_string(count) +
                       " more samples with the hyperparameters held");
  return result;
}

}  // namespace pantopt::surrogate
