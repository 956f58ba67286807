#include "pantopt/surrogate/kriging/likelihood.hpp"

#include <cmath>
#include <exception>
#include <string>
#include <thread>

#include "pantopt/core/error.hpp"
#include "pantopt/surrogate/detail/polynomial_basis.hpp"
#include "pantopt/surrogate/kriging/kernel.hpp"

namespace pantopt::surrogate::kriging {

namespace {

constexpr double kFirstJitter = 1e-10;
constexpr double kLargestJitter = 1e-4;
constexpr double kSmallestSigma2 = 1e-14;  // standardised units: an exact fit of the trend
constexpr Eigen::Index kBlock = 64;
constexpr Eigen::Index kSmallestParallel = 256;  // below this, a second thread costs more

// Runs first() and second(), on two threads when parallel. Each writes its own data only, and
// every element is computed by the same operations as on one thread: results are bit-identical.
template <class First, class Second>
void run_pair(bool parallel, First&& first, Second&& second) {
  if (!parallel) {
    first();
    second();
    return;
  }
  std::exception_ptr error;
  std::thread thread([&]() {
    try {
      first();
    } catch (...) {
      error = std::current_exception();
    }
  });
  try {
    second();
  } catch (...) {
    thread.join();
    throw;
  }
  thread.join();
  if (error) std::rethrow_exception(error);
}

// Column split of a strict lower triangle of size n into two halves of equal area.
Eigen::Index balanced_column_split(Eigen::Index n) {
  return static_cast<Eigen::Index>(static_cast<double>(n) * (1.0 - std::sqrt(0.5)));
}

// f(j) for each column j of an n x n lower triangle, on `threads` (1 or 2) threads.
template <class Column>
void for_each_column(Eigen::Index n, int threads, Column&& f) {
  const bool parallel = threads > 1 && n >= kSmallestParallel;
  const Eigen::Index split = parallel ? balanced_column_split(n) : n;
  run_pair(
      parallel,
      [&]() {
        for (Eigen::Index j = split; j < n; ++j) f(j);
      },
      [&]() {
        for (Eigen::Index j = 0; j < split; ++j) f(j);
      });
}

// Lower triangle of R = C + diagonal I (the strict upper triangle is left as it is).
void fill_correlation(const Problem& problem, const Eigen::MatrixXd& scaled, double diagonal,
                      Eigen::MatrixXd& r, int threads) {
  const Eigen::Index n = problem.size();
  for_each_column(n, threads, [&](Eigen::Index j) {
    r(j, j) = 1.0 + diagonal;
    for (Eigen::Index i = j + 1; i < n; ++i)
      r(i, j) = correlation(problem.kernel, (scaled.col(i) - scaled.col(j)).squaredNorm()).value;
  });
}

// In place: lower triangle of l := l^-1 (l lower triangular; the strict upper triangle is neither
// read nor written). With two threads, the products are split by rows, the solves by columns.
void invert_lower(Eigen::Ref<Eigen::MatrixXd> l, int threads) {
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
  const bool parallel = threads > 1 && n2 >= kSmallestParallel;
  invert_lower(a, threads);  // [A 0; B C]^-1 = [A^-1 0; -C^-1 B A^-1  C^-1]
  Eigen::MatrixXd product(n2, n1);
  const Eigen::Index rows = n2 / 2, cols = n1 / 2;
  run_pair(
      parallel,
      [&]() {
        product.topRows(rows).noalias() = b.topRows(rows) * a.triangularView<Eigen::Lower>();
      },
      [&]() {
        product.bottomRows(n2 - rows).noalias() =
            b.bottomRows(n2 - rows) * a.triangularView<Eigen::Lower>();
      });
  run_pair(
      parallel, [&]() { c.triangularView<Eigen::Lower>().solveInPlace(product.leftCols(cols)); },
      [&]() { c.triangularView<Eigen::Lower>().solveInPlace(product.rightCols(n1 - cols)); });
  b = -product;
  invert_lower(c, threads);
}

// In place: lower triangle of w := w' w for w lower triangular (LAPACK's dlauum; the strict
// upper triangle is neither read nor written). Each block is overwritten only after its last use;
// with two threads, the blocks (1,1) and (2,*) of the result are computed side by side.
void lower_gram(Eigen::Ref<Eigen::MatrixXd> w, int threads) {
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
  // [W11 0; W21 W22]' [W11 0; W21 W22] = [W11'W11 + W21'W21  .; W22'W21  W22'W22]
  Eigen::MatrixXd w22_w21;
  run_pair(
      threads > 1 && n2 >= kSmallestParallel,
      [&]() {
        lower_gram(w11, 1);
        w11.selfadjointView<Eigen::Lower>().rankUpdate(w21.transpose());
      },
      [&]() {
        w22_w21.noalias() = w22.triangularView<Eigen::Lower>().transpose() * w21;
        lower_gram(w22, 1);
      });
  w21 = w22_w21;
}

Factorisation factorise_impl(const Problem& problem, const Eigen::VectorXd& log_params,
                             int threads) {
  const Eigen::Index n = problem.size();
  const Eigen::Index d = problem.dim();
  if (log_params.size() != problem.num_parameters())
    throw Error("kriging: " + std::to_string(log_params.size()) + " hyperparameters given, " +
                std::to_string(problem.num_parameters()) + " expected");
  Factorisation f;
  f.inv_length_scales = (-log_params.head(d)).array().exp();
  f.nugget = problem.nugget_of(log_params);
  const Eigen::MatrixXd scaled = f.inv_length_scales.asDiagonal() * problem.points;

  f.lower.resize(n, n);
  fill_correlation(problem, scaled, f.nugget, f.lower, threads);
  for (;;) {
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>, Eigen::Lower> llt(f.lower);
    if (llt.info() == Eigen::Success) break;
    f.jitter = f.jitter == 0.0 ? kFirstJitter : 10.0 * f.jitter;
    if (f.jitter > kLargestJitter)
      throw Error(
          "kriging: the correlation matrix is not positive definite even with a jitter of " +
          std::to_string(kLargestJitter) + " (duplicate points? try a nugget)");
    fill_correlation(problem, scaled, f.nugget + f.jitter, f.lower, threads);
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
  Factorisation f = factorise_impl(problem, log_params, 1);
  f.inverse_lower = inverse_of_lower(f.lower);
  return f;
}

Eigen::MatrixXd inverse_of_lower(const Eigen::MatrixXd& lower) {
  Eigen::MatrixXd w = lower.triangularView<Eigen::Lower>();
  invert_lower(w, 1);
  return w;
}

Eigen::MatrixXd inverse_from_cholesky(const Eigen::MatrixXd& lower) {
  Eigen::MatrixXd inverse = lower.triangularView<Eigen::Lower>();
  invert_lower(inverse, 1);
  lower_gram(inverse, 1);
  return inverse;
}

LikelihoodValue concentrated_log_likelihood(const Problem& problem,
                                            const Eigen::VectorXd& log_params, bool with_gradient,
                                            int threads) {
  Factorisation f = factorise_impl(problem, log_params, threads);
  LikelihoodValue result;
  result.value = f.log_likelihood;
  result.jitter = f.jitter;
  if (!with_gradient) return result;

  // d ll / d p = 1/2 tr((a a' - R^-1) dR/dp), a = alpha / sigma. R^-1 overwrites the Cholesky
  // factor, then the pair weights overwrite R^-1 below the diagonal: one n x n matrix in all.
  // dR/dlog theta_k = dk/ds * (-2 h_k^2) is rebuilt from the scaled distances.
  const Eigen::Index n = problem.size();
  const Eigen::Index d = problem.dim();
  Eigen::MatrixXd& inverse = f.lower;
  invert_lower(inverse, threads);
  lower_gram(inverse, threads);
  const Eigen::VectorXd a = f.alpha / std::sqrt(f.sigma2);
  const Eigen::MatrixXd scaled = f.inv_length_scales.asDiagonal() * problem.points;
  result.gradient = Eigen::VectorXd::Zero(problem.num_parameters());
  if (problem.nugget == NuggetMode::estimated)
    result.gradient[d] = 0.5 * f.nugget * (a.squaredNorm() - inverse.diagonal().sum());
  Eigen::MatrixXd& weight = inverse;
  for_each_column(n, threads, [&](Eigen::Index j) {
    for (Eigen::Index i = j + 1; i < n; ++i) {
      // The same expression as in fill_correlation: bit-identical dk/ds. Both triangles
      // (factor 2) times 1/2, and d k / d log theta_k = dk/ds * (-2 h_k^2).
      const double dk_ds =
          correlation(problem.kernel, (scaled.col(i) - scaled.col(j)).squaredNorm()).ds;
      weight(i, j) = -2.0 * (a[i] * a[j] - inverse(i, j)) * dk_ds;
    }
  });
  Eigen::VectorXd theta_gradient = Eigen::VectorXd::Zero(d);  // summed in one fixed order
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = j + 1; i < n; ++i)
      theta_gradient += weight(i, j) * (scaled.col(i) - scaled.col(j)).cwiseAbs2();
  result.gradient.head(d) = theta_gradient;
  return result;
}

}  // namespace pantopt::surrogate::kriging
