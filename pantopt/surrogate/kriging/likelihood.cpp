#include "pantopt/surrogate/kriging/likelihood.hpp"

#include <cmath>
#include <string>

#include "pantopt/core/error.hpp"
#include "pantopt/surrogate/detail/polynomial_basis.hpp"
#include "pantopt/surrogate/kriging/kernel.hpp"

namespace pantopt::surrogate::kriging {

namespace {

constexpr double kFirstJitter = 1e-10;
constexpr double kLargestJitter = 1e-4;
constexpr double kSmallestSigma2 = 1e-14;  // standardised units: an exact fit of the trend
constexpr Eigen::Index kBlock = 64;
// Lower triangle of R = C + diagonal I (the strict upper triangle is left as it is).
void fill_correlation(const Problem& problem, const Eigen::MatrixXd& scaled, double diagonal,
                      Eigen::MatrixXd& r) {
  const Eigen::Index n = problem.size();
  for (Eigen::Index j = 0; j < n; ++j) {
    r(j, j) = 1.0 + diagonal;
    for (Eigen::Index i = j + 1; i < n; ++i)
      r(i, j) = correlation(problem.kernel, (scaled.col(i) - scaled.col(j)).squaredNorm()).value;
  }
}

// In place: lower triangle of l := l^-1 (l lower triangular; the strict upper triangle is neither
// read nor written).
void invert_lower(Eigen::Ref<Eigen::MatrixXd> l) {
  const Eigen::Index n = l.rows();
  if (n <= kBlock) {
    Eigen::MatrixXd inverse = Eigen::MatrixXd::Identity(n, n);
    l.triangularView<Eigen::Lower>().solveInPlace(inverse);
    l.triangularView<Eigen::Lower>() = inverse;
    return;
  }
  const Eigen::Index n1 = n / 2, n2 = n - n1;
  auto a = l.topLeftCorner(n1, n1);
  auto b = l.bottomLeftCorner(n2, n1);
  auto c = l.bottomRightCorner(n2, n2);
  invert_lower(a);  // [A 0; B C]^-1 = [A^-1 0; -C^-1 B A^-1  C^-1]
  Eigen::MatrixXd product = b * a.triangularView<Eigen::Lower>();
  c.triangularView<Eigen::Lower>().solveInPlace(product);
  b = -product;
  invert_lower(c);
}

// In place: lower triangle of w := w' w for w lower triangular (LAPACK's dlauum; the strict
// upper triangle is neither read nor written). Each block is overwritten only after its last use.
void lower_gram(Eigen::Ref<Eigen::MatrixXd> w) {
  const Eigen::Index n = w.rows();
  if (n <= kBlock) {
    const Eigen::MatrixXd lower = w.triangularView<Eigen::Lower>();
    w.triangularView<Eigen::Lower>() = lower.transpose() * lower;
    return;
  }
  const Eigen::Index n1 = n / 2, n2 = n - n1;
  auto w11 = w.topLeftCorner(n1, n1);
  auto w21 = w.bottomLeftCorner(n2, n1);
  auto w22 = w.bottomRightCorner(n2, n2);
  lower_gram(w11);  // [W11 0; W21 W22]' [W11 0; W21 W22] = [W11'W11 + W21'W21  .; W22'W21  W22'W22]
  w11.selfadjointView<Eigen::Lower>().rankUpdate(w21.transpose());
  w21 = w22.triangularView<Eigen::Lower>().transpose() * w21;  // Eigen evaluates via a temporary
  lower_gram(w22);
}

Factorisation factorise_impl(const Problem& problem, const Eigen::VectorXd& log_params) {
  const Eigen::Index n = problem.size();
  const Eigen::Index d = problem.dim();
  if (log_params.size() != problem.num_parameters())
    throw Error("kriging: " + std::to_string(log_params.size()) + " hyperparameters given, " +
                std::to_string(problem.num_parameters()) + " expected");
  Factorisation f;
  f.inv_length_scales = (-log_params.head(d)).array().exp();
  f.nugget = problem.nugget_of(log_params);
  f.scaled_points = f.inv_length_scales.asDiagonal() * problem.points;

  f.lower.resize(n, n);
  fill_correlation(problem, f.scaled_points, f.nugget, f.lower);
  for (;;) {
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>, Eigen::Lower> llt(f.lower);
    if (llt.info() == Eigen::Success) break;
    f.jitter = f.jitter == 0.0 ? kFirstJitter : 10.0 * f.jitter;
    if (f.jitter > kLargestJitter)
      throw Error(
          "kriging: the correlation matrix is not positive definite even with a jitter of " +
          std::to_string(kLargestJitter) + " (duplicate points? try a nugget)");
    fill_correlation(problem, f.scaled_points, f.nugget + f.jitter, f.lower);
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
    case NuggetMode::automatic:  // resolved by Kriging::fit into none or estimated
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
  for (Eigen::Index j = 0, k = 0; j < n; ++j) {
    if (j == i) continue;
    p.points.col(k) = problem.points.col(j);
    p.z[k] = problem.z[j];
    p.trend.row(k) = problem.trend.row(j);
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
  if (problem.nugget == NuggetMode::estimated)
    result.gradient[d] = 0.5 * f.nugget * (a.squaredNorm() - inverse.diagonal().sum());
  Eigen::VectorXd theta_gradient = Eigen::VectorXd::Zero(d);
  Eigen::VectorXd h(d), h2(d);
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = j + 1; i < n; ++i) {
      // The same distance as in fill_correlation: bit-identical dk/ds. Both triangles
      // (factor 2) times 1/2, and d k / d log theta_k = dk/ds * (-2 h_k^2).
      h = scaled.col(i) - scaled.col(j);
      const double dk_ds = correlation(problem.kernel, h.squaredNorm()).ds;
      h2 = h.cwiseAbs2();
      theta_gradient += (-2.0 * (a[i] * a[j] - inverse(i, j)) * dk_ds) * h2;
    }
  }
  result.gradient.head(d) = theta_gradient;
  return result;
}

}  // namespace pantopt::surrogate::kriging
