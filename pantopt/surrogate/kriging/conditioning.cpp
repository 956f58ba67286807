#include "pantopt/surrogate/kriging/conditioning.hpp"

#include <cmath>
#include <string>

#include "pantopt/core/error.hpp"
#include "pantopt/surrogate/detail/polynomial_basis.hpp"
#include "pantopt/surrogate/kriging/kernel.hpp"

namespace pantopt::surrogate::kriging {
namespace {

Problem enlarged(const Problem& problem, const Eigen::MatrixXd& extra_points,
                 const Eigen::VectorXd& extra_z) {
  const Eigen::Index n = problem.size(), m = extra_points.rows(), d = problem.dim();
  if (extra_points.cols() != d || extra_z.size() != m)
    throw Error("kriging: conditioning points of " + std::to_string(extra_points.cols()) +
                " inputs and " + std::to_string(extra_z.size()) + " outputs for " +
                std::to_string(m) + " points, the model has " + std::to_string(d) + " inputs");
  Problem p = problem;
  p.points.conservativeResize(d, n + m);
  p.points.rightCols(m) = extra_points.transpose();
  p.z.conservativeResize(n + m);
  p.z.tail(m) = extra_z;
  const Eigen::MatrixXd extra_trend =
      detail::polynomial_design_matrix(extra_points, problem.trend_degree);
  p.trend.conservativeResize(n + m, problem.trend.cols());
  p.trend.bottomRows(m) = extra_trend;
  // The new points get the noise of scale 1 (the model's noise_variance()).
  if (problem.noise_scales.size() > 0) {
    p.noise_scales.conservativeResize(n + m);
    p.noise_scales.tail(m).setOnes();
  }
  return p;
}

// Correlations between the scaled columns a (d x na) and b (d x nb).
Eigen::MatrixXd cross_correlation(KernelKind kernel, const Eigen::MatrixXd& a,
                                  const Eigen::MatrixXd& b) {
  Eigen::MatrixXd k(a.cols(), b.cols());
  for (Eigen::Index j = 0; j < b.cols(); ++j)
    for (Eigen::Index i = 0; i < a.cols(); ++i)
      k(i, j) = correlation(kernel, (a.col(i) - b.col(j)).squaredNorm()).value;
  return k;
}

// Below this squared pivot (correlation units) a new point repeats what the model knows.
constexpr double kSmallestNewPivot2 = 1e-12;

// Cholesky factor of `matrix`; its pivots from row `first_new` on must exceed kSmallestNewPivot2.
Eigen::MatrixXd cholesky_or_throw(const Eigen::MatrixXd& matrix, Eigen::Index first_new) {
  Eigen::LLT<Eigen::MatrixXd> llt(matrix);
  const auto new_pivots = llt.matrixLLT().diagonal().tail(matrix.rows() - first_new);
  if (llt.info() != Eigen::Success || !(new_pivots.array().square() > kSmallestNewPivot2).all())
    throw Error(
        "kriging: conditioning on a point that repeats (or nearly repeats) one of the model's "
        "makes the correlation matrix singular (hyperparameters held: no nugget to absorb it)");
  return llt.matrixL();
}

// Trend coefficients, weights and log-likelihood of the enlarged data from its factor and
// inverse factor, sigma2 held.
void finish(const Problem& p, const Eigen::VectorXd& z_whitened, Factorisation& f) {
  const Eigen::MatrixXd& inverse_factor = f.inverse_lower;
  const auto inverse_lower = inverse_factor.triangularView<Eigen::Lower>();
  f.gram.compute(f.trend_whitened.transpose() * f.trend_whitened);
  if (f.gram.info() != Eigen::Success)
    throw Error("kriging: the points do not identify the " + std::to_string(p.trend.cols()) +
                " trend coefficients");
  f.beta = f.gram.solve(f.trend_whitened.transpose() * z_whitened);
  const Eigen::VectorXd residual_whitened = z_whitened - f.trend_whitened * f.beta;
  f.alpha = inverse_lower.transpose() * residual_whitened;
  f.trend_solved = inverse_lower.transpose() * f.trend_whitened;
  const double nd = static_cast<double>(p.size());
  // log det R from L^-1 alone (the fit keeps no L): diag(L^-1) = 1 / diag(L).
  const double log_det = -2.0 * f.inverse_lower.diagonal().array().log().sum();
  f.log_likelihood = -0.5 * (nd * std::log(2.0 * M_PI * f.sigma2) +
                             residual_whitened.squaredNorm() / f.sigma2 + log_det);
}

}  // namespace

Conditioned condition(const Problem& problem, const Factorisation& f,
                      const Eigen::MatrixXd& extra_points, const Eigen::VectorXd& extra_z,
                      bool refactorise) {
  Conditioned c{enlarged(problem, extra_points, extra_z), f};
  const Problem& p = c.problem;
  Factorisation& g = c.factorisation;
  const Eigen::Index n = problem.size(), m = extra_points.rows(), total = p.size();
  g.scaled_points = f.inv_length_scales.asDiagonal() * p.points;
  const double diagonal = f.nugget + f.jitter;
  if (refactorise) {
    Eigen::MatrixXd r = cross_correlation(p.kernel, g.scaled_points, g.scaled_points);
    if (p.noise_scales.size() > 0)
      r.diagonal().array() += f.nugget * p.noise_scales.array() + f.jitter;
    else
      r.diagonal().array() += diagonal;
    g.inverse_lower = inverse_of_lower(cholesky_or_throw(r, n));
    g.lower = Eigen::MatrixXd();  // as a fit leaves it: L^-1 only
    const Eigen::MatrixXd& inverse_factor = g.inverse_lower;
    const auto inverse_lower = inverse_factor.triangularView<Eigen::Lower>();
    g.trend_whitened = inverse_lower * p.trend;
    finish(p, inverse_lower * p.z, g);
    return c;
  }
  const Eigen::MatrixXd old_scaled = f.scaled_points;
  const Eigen::MatrixXd new_scaled = g.scaled_points.rightCols(m);
  const auto old_inverse = f.inverse_lower.triangularView<Eigen::Lower>();
  const Eigen::MatrixXd v = old_inverse * cross_correlation(p.kernel, old_scaled, new_scaled);
  Eigen::MatrixXd schur = cross_correlation(p.kernel, new_scaled, new_scaled);
  schur.diagonal().array() += diagonal;
  schur.noalias() -= v.transpose() * v;
  const Eigen::MatrixXd l22 = cholesky_or_throw(schur, 0);
  const Eigen::MatrixXd l22_inverse = inverse_of_lower(l22);

  g.lower = Eigen::MatrixXd();  // as a fit leaves it: L^-1 only
  g.inverse_lower = Eigen::MatrixXd::Zero(total, total);
  g.inverse_lower.topLeftCorner(n, n) = old_inverse;
  // [A 0; B C]^-1 = [A^-1 0; -C^-1 B A^-1  C^-1]
  g.inverse_lower.bottomLeftCorner(m, n) =
      -(l22_inverse * (v.transpose() * Eigen::MatrixXd(old_inverse)));
  g.inverse_lower.bottomRightCorner(m, m) = l22_inverse;

  const Eigen::VectorXd old_z_whitened = old_inverse * problem.z;
  Eigen::VectorXd z_whitened(total);
  z_whitened.head(n) = old_z_whitened;
  z_whitened.tail(m) = l22_inverse * (extra_z - v.transpose() * old_z_whitened);
  g.trend_whitened.resize(total, p.trend.cols());
  g.trend_whitened.topRows(n) = f.trend_whitened;
  g.trend_whitened.bottomRows(m) =
      l22_inverse * (p.trend.bottomRows(m) - v.transpose() * f.trend_whitened);
  finish(p, z_whitened, g);
  return c;
}

}  // namespace pantopt::surrogate::kriging
