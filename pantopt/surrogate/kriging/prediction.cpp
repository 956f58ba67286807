#include "pantopt/surrogate/kriging/prediction.hpp"

#include "pantopt/surrogate/detail/polynomial_basis.hpp"
#include "pantopt/surrogate/kriging/kernel.hpp"

namespace pantopt::surrogate::kriging {

StandardPrediction predict_standardised(const Problem& problem, const Factorisation& f,
                                        const Eigen::VectorXd& u) {
  const Eigen::Index n = problem.size();
  const Eigen::Index d = problem.dim();
  const Eigen::VectorXd scaled_u = f.inv_length_scales.cwiseProduct(u);
  Eigen::VectorXd r(n);
  Eigen::MatrixXd r_gradient(n, d);  // d r_i / d u_k
  Eigen::VectorXd h(d);              // allocated once: this loop runs n times per prediction
  for (Eigen::Index i = 0; i < n; ++i) {
    h = scaled_u - f.scaled_points.col(i);
    const CorrelationValue c = correlation(problem.kernel, h.squaredNorm());
    r[i] = c.value;
    r_gradient.row(i) = (2.0 * c.ds) * h.cwiseProduct(f.inv_length_scales).transpose();
  }
  const Eigen::VectorXd basis = detail::polynomial_basis(u, problem.trend_degree);
  const Eigen::MatrixXd basis_jacobian = detail::polynomial_basis_jacobian(u, problem.trend_degree);

  StandardPrediction p;
  p.mean = basis.dot(f.beta) + r.dot(f.alpha);
  p.mean_gradient = basis_jacobian.transpose() * f.beta + r_gradient.transpose() * f.alpha;

  // Products with the stored L^-1 rather than triangular solves: the same rounding, and
  // matrix-vector products run faster.
  const auto inverse_lower = f.inverse_lower.triangularView<Eigen::Lower>();
  const Eigen::VectorXd v = inverse_lower * r;                         // L^-1 r
  const Eigen::VectorXd q = inverse_lower.transpose() * v;             // R^-1 r
  const Eigen::VectorXd w = basis - f.trend_whitened.transpose() * v;  // f - F'R^-1 r
  const Eigen::VectorXd g = f.gram.solve(w);
  const double variance = f.sigma2 * (1.0 - v.squaredNorm() + w.dot(g));
  // d var / d u_k = sigma2 (-2 q' dr_k + 2 g' (df_k - (R^-1 F)' dr_k))
  const Eigen::MatrixXd w_gradient = basis_jacobian - f.trend_solved.transpose() * r_gradient;
  if (variance > 0.0) {
    p.variance = variance;
    p.variance_gradient =
        2.0 * f.sigma2 * (w_gradient.transpose() * g - r_gradient.transpose() * q);
  } else {
    p.variance = 0.0;
    p.variance_gradient = Eigen::VectorXd::Zero(d);
  }
  return p;
}

Eigen::MatrixXd posterior_covariance_standardised(const Problem& problem, const Factorisation& f,
                                                  const Eigen::MatrixXd& points) {
  const Eigen::Index n = problem.size();
  const Eigen::Index m = points.cols();
  const Eigen::MatrixXd scaled = f.inv_length_scales.asDiagonal() * points;
  Eigen::MatrixXd r(n, m);      // correlations with the samples
  Eigen::MatrixXd prior(m, m);  // correlations between the points
  Eigen::MatrixXd basis(f.beta.size(), m);
  for (Eigen::Index j = 0; j < m; ++j) {
    for (Eigen::Index i = 0; i < n; ++i)
      r(i, j) =
          correlation(problem.kernel, (scaled.col(j) - f.scaled_points.col(i)).squaredNorm()).value;
    for (Eigen::Index i = 0; i < m; ++i)
      prior(i, j) =
          correlation(problem.kernel, (scaled.col(j) - scaled.col(i)).squaredNorm()).value;
    basis.col(j) = detail::polynomial_basis(points.col(j), problem.trend_degree);
  }
  const Eigen::MatrixXd v = f.inverse_lower.triangularView<Eigen::Lower>() * r;  // L^-1 r
  const Eigen::MatrixXd w = basis - f.trend_whitened.transpose() * v;            // f - F'R^-1 r
  const Eigen::MatrixXd covariance =
      f.sigma2 * (prior - v.transpose() * v + w.transpose() * f.gram.solve(w));
  return 0.5 * (covariance + covariance.transpose());
}

LeaveOneOut closed_form_loo(const Factorisation& f) {
  const Eigen::MatrixXd projected = f.gram.solve(f.trend_solved.transpose());  // p x n
  const Eigen::VectorXd p_diagonal =
      f.inverse_lower.colwise().squaredNorm().transpose() -
      f.trend_solved.cwiseProduct(projected.transpose()).rowwise().sum();
  LeaveOneOut loo;
  loo.error = f.alpha.cwiseQuotient(p_diagonal);
  loo.variance = f.sigma2 * p_diagonal.cwiseInverse();
  return loo;
}

}  // namespace pantopt::surrogate::kriging
