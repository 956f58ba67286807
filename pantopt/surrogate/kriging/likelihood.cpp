#include "pantopt/surrogate/kriging/likelihood.hpp"

#include <array>
#include <cmath>
#include <string>

#include "pantopt/core/error.hpp"
#include "pantopt/surrogate/detail/polynomial_basis.hpp"
#include "pantopt/surrogate/kriging/blas.hpp"
#include "pantopt/surrogate/kriging/kernel.hpp"
#include "pantopt/surrogate/kriging/two_threads.hpp"

namespace pantopt::surrogate::kriging {

namespace {

constexpr double kFirstJitter = 1e-10;
constexpr double kLargestJitter = 1e-4;
constexpr double kSmallestSigma2 = 1e-14;  // standardised units: an exact fit of the trend
// Below this many samples the pair loops run on one thread (a thread start costs about as much
// as 50,000 pairs).
constexpr Eigen::Index kThreadedPairs = 300;

// Calls body(begin, end) on column ranges of the strict lower triangle of an n x n matrix: on two
// threads with about half of the pairs each when n is large, else once over all columns. The
// caller reduces per-range results in range order, so results do not depend on the scheduling.
template <class Body>
void for_lower_columns(Eigen::Index n, const Body& body) {
  if (n < kThreadedPairs) {
    body(Eigen::Index{0}, n, 0);
    return;
  }
  // Columns [0, split) hold n (n - 1) / 4 of the pairs: split = n (1 - 1/sqrt 2).
  const Eigen::Index split = static_cast<Eigen::Index>(static_cast<double>(n) * 0.29289);
  run_on_two_threads([&] { body(Eigen::Index{0}, split, 0); }, [&] { body(split, n, 1); });
}

// Squared scaled distances between sample j and samples j+1..n-1 (samples: n x d).
void squared_distances_below(const Eigen::MatrixXd& samples, Eigen::Index j, Eigen::ArrayXd& s) {
  const Eigen::Index n = samples.rows();
  const Eigen::Index len = n - j - 1;
  s = (samples.col(0).tail(len).array() - samples(j, 0)).square();
  for (Eigen::Index k = 1; k < samples.cols(); ++k)
    s += (samples.col(k).tail(len).array() - samples(j, k)).square();
}

// Lower triangle of R = C + nugget diag(s) + jitter I, s the noise scales (all 1 when empty; the
// strict upper triangle is left as it is); samples: n x d scaled points.
void fill_correlation(const Problem& problem, const Eigen::MatrixXd& samples, double nugget,
                      double jitter, Eigen::MatrixXd& r) {
  const Eigen::Index n = problem.size();
  const bool scaled_noise = problem.noise_scales.size() > 0;
  for_lower_columns(n, [&](Eigen::Index begin, Eigen::Index end, int) {
    Eigen::ArrayXd s;
    for (Eigen::Index j = begin; j < end; ++j) {
      // The noise terms summed first: empty scales give exactly 1 + (nugget + jitter).
      r(j, j) = 1.0 + ((scaled_noise ? nugget * problem.noise_scales[j] : nugget) + jitter);
      if (j + 1 == n) continue;
      squared_distances_below(samples, j, s);
      Eigen::Map<Eigen::ArrayXd> column(r.col(j).data() + j + 1, n - j - 1);
      correlations(problem.kernel, s, column, nullptr);
    }
  });
}

Factorisation factorise_impl(const Problem& problem, const Eigen::VectorXd& log_params) {
  const Eigen::Index n = problem.size();
  const Eigen::Index d = problem.dim();
  if (problem.noise_scales.size() != 0 && problem.noise_scales.size() != n)
    throw Error("kriging: " + std::to_string(problem.noise_scales.size()) + " noise scales for " +
                std::to_string(n) + " samples");
  if (log_params.size() != problem.num_parameters())
    throw Error("kriging: " + std::to_string(log_params.size()) + " hyperparameters given, " +
                std::to_string(problem.num_parameters()) + " expected");
  Factorisation f;
  f.inv_length_scales = (-log_params.head(d)).array().exp();
  f.nugget = problem.nugget_of(log_params);
  f.scaled_points = f.inv_length_scales.asDiagonal() * problem.points;

  const Eigen::MatrixXd samples = f.scaled_points.transpose();
  f.lower.resize(n, n);
  fill_correlation(problem, samples, f.nugget, 0.0, f.lower);
  for (;;) {
    if (cholesky_lower(f.lower)) break;
    f.jitter = f.jitter == 0.0 ? kFirstJitter : 10.0 * f.jitter;
    if (f.jitter > kLargestJitter)
      throw Error(
          "kriging: the correlation matrix is not positive definite even with a jitter of " +
          std::to_string(kLargestJitter) + " (duplicate points? try a nugget)");
    fill_correlation(problem, samples, f.nugget, f.jitter, f.lower);
  }
  const Eigen::MatrixXd& lower = f.lower;
  const auto l = lower.triangularView<Eigen::Lower>();

  f.trend_whitened = l.solve(problem.trend);
  const Eigen::VectorXd z_whitened = l.solve(problem.z);
  f.gram.compute(f.trend_whitened.transpose() * f.trend_whitened);
  if (f.gram.info() != Eigen::Success)
    throw Error("kriging: the points do not identify the " + std::to_string(problem.trend.cols()) +
                " trend coefficients");
  f.beta = f.gram.solve(f.trend_whitened.transpose() * z_whitened);
  const Eigen::VectorXd residual_whitened = z_whitened - f.trend_whitened * f.beta;
  f.sigma2 = std::max(residual_whitened.squaredNorm() / static_cast<double>(n), kSmallestSigma2);
  f.alpha = l.transpose().solve(residual_whitened);
  f.trend_solved = l.transpose().solve(f.trend_whitened);

  const double log_det = 2.0 * f.lower.diagonal().array().log().sum();
  const double nd = static_cast<double>(n);
  f.log_likelihood = -0.5 * (nd * std::log(2.0 * M_PI * f.sigma2) + nd + log_det);
  return f;
}

}  // namespace

double Problem::nugget_of(const Eigen::VectorXd& log_params) const {
  switch (nugget) {
    case NuggetMode::none:
      return 0.0;
    case NuggetMode::fixed:
      return fixed_nugget;
    case NuggetMode::estimated:
      return std::exp(log_params[dim()]);
    case NuggetMode::automatic:  // resolved by KrigingSelection into none and estimated
      break;
  }
  return 0.0;
}

Problem make_problem(const Eigen::MatrixXd& points, const Eigen::VectorXd& z, KernelKind kernel,
                     int trend_degree, NuggetMode nugget, double fixed_nugget) {
  Problem p;
  p.points = points.transpose();
  p.z = z;
  p.trend = detail::polynomial_design_matrix(points, trend_degree);
  p.trend_degree = trend_degree;
  p.kernel = kernel;
  p.nugget = nugget;
  p.fixed_nugget = fixed_nugget;
  return p;
}

Problem without_sample(const Problem& problem, Eigen::Index i) {
  const Eigen::Index n = problem.size();
  Problem p = problem;
  p.points.resize(problem.dim(), n - 1);
  p.z.resize(n - 1);
  p.trend.resize(n - 1, problem.trend.cols());
  if (problem.noise_scales.size() > 0) p.noise_scales.resize(n - 1);
  for (Eigen::Index j = 0, k = 0; j < n; ++j) {
    if (j == i) continue;
    p.points.col(k) = problem.points.col(j);
    p.z[k] = problem.z[j];
    p.trend.row(k) = problem.trend.row(j);
    if (problem.noise_scales.size() > 0) p.noise_scales[k] = problem.noise_scales[j];
    ++k;
  }
  return p;
}

Factorisation factorise(const Problem& problem, const Eigen::VectorXd& log_params) {
  Factorisation f = factorise_impl(problem, log_params);
  f.inverse_lower = inverse_of_lower(f.lower);
  return f;
}

Eigen::MatrixXd inverse_of_lower(const Eigen::MatrixXd& lower) {
  Eigen::MatrixXd w = lower.triangularView<Eigen::Lower>();
  invert_lower(w);
  return w;
}

Eigen::MatrixXd inverse_from_cholesky(const Eigen::MatrixXd& lower) {
  Eigen::MatrixXd inverse = lower.triangularView<Eigen::Lower>();
  invert_lower(inverse);
  lower_gram(inverse);
  return inverse;
}

LikelihoodValue concentrated_log_likelihood(const Problem& problem,
                                            const Eigen::VectorXd& log_params, bool with_gradient) {
  Factorisation f = factorise_impl(problem, log_params);
  LikelihoodValue result;
  result.value = f.log_likelihood;
  result.jitter = f.jitter;
  if (!with_gradient) return result;

  // d ll / d p = 1/2 tr((a a' - R^-1) dR/dp), a = alpha / sigma. R^-1 overwrites the Cholesky
  // factor (one n x n matrix in all, no copy per parameter), and dR/dlog theta_k =
  // dk/ds * (-2 h_k^2) is rebuilt from the scaled distances in the same pass over the pairs.
  const Eigen::Index n = problem.size();
  const Eigen::Index d = problem.dim();
  Eigen::MatrixXd& inverse = f.lower;
  invert_lower(inverse);
  lower_gram(inverse);
  const Eigen::VectorXd a = f.alpha / std::sqrt(f.sigma2);
  const Eigen::MatrixXd& scaled = f.scaled_points;
  result.gradient = Eigen::VectorXd::Zero(problem.num_parameters());
  // d R / d log tau = tau diag(s): 1/2 tau (sum_i s_i a_i^2 - sum_i s_i (R^-1)_ii).
  if (problem.nugget == NuggetMode::estimated) {
    if (problem.noise_scales.size() > 0)
      result.gradient[d] =
          0.5 * f.nugget *
          (problem.noise_scales.dot(a.cwiseAbs2()) - problem.noise_scales.dot(inverse.diagonal()));
    else
      result.gradient[d] = 0.5 * f.nugget * (a.squaredNorm() - inverse.diagonal().sum());
  }
  // Both triangles (factor 2) times 1/2, and d k / d log theta_k = dk/ds * (-2 h_k^2); per
  // column j: sum over i > j of weight_i h_ik^2, weight_i = -2 (a_i a_j - R^-1_ij) dk/ds.
  const Eigen::MatrixXd samples = scaled.transpose();
  std::array<Eigen::VectorXd, 2> partial{Eigen::VectorXd::Zero(d), Eigen::VectorXd::Zero(d)};
  for_lower_columns(n, [&](Eigen::Index begin, Eigen::Index end, int part) {
    Eigen::ArrayXd s, value, ds, weight;
    Eigen::VectorXd& sum = partial[static_cast<std::size_t>(part)];
    for (Eigen::Index j = begin; j < end && j + 1 < n; ++j) {
      const Eigen::Index len = n - j - 1;
      squared_distances_below(samples, j, s);
      value.resize(len);
      correlations(problem.kernel, s, value, &ds);
      weight = -2.0 * (a[j] * a.tail(len).array() - inverse.col(j).tail(len).array()) * ds;
      for (Eigen::Index k = 0; k < d; ++k)
        sum[k] += (weight * (samples.col(k).tail(len).array() - samples(j, k)).square()).sum();
    }
  });
  const Eigen::VectorXd theta_gradient = partial[0] + partial[1];
  result.gradient.head(d) = theta_gradient;
  return result;
}

}  // namespace pantopt::surrogate::kriging
