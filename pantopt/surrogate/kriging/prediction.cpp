#include "pantopt/surrogate/kriging/prediction.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "pantopt/surrogate/detail/polynomial_basis.hpp"
#include "pantopt/surrogate/kriging/blas.hpp"
#include "pantopt/surrogate/kriging/cross_correlation.hpp"
#include "pantopt/surrogate/kriging/kernel.hpp"
#include "pantopt/surrogate/kriging/two_threads.hpp"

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
  // P_ii = (R^-1)_ii - (its trend part) is a difference: below this fraction of (R^-1)_ii it is
  // rounding, and sample i alone identifies part of the trend.
  constexpr double kUnidentifiedFraction = 1e-9;
  const Eigen::MatrixXd projected = f.gram.solve(f.trend_solved.transpose());  // p x n
  const Eigen::VectorXd inverse_diagonal = f.inverse_lower.colwise().squaredNorm().transpose();
  const Eigen::VectorXd p_diagonal =
      inverse_diagonal - f.trend_solved.cwiseProduct(projected.transpose()).rowwise().sum();
  LeaveOneOut loo;
  loo.error = f.alpha.cwiseQuotient(p_diagonal);
  loo.variance = f.sigma2 * p_diagonal.cwiseInverse();
  loo.undefined.assign(static_cast<std::size_t>(p_diagonal.size()), false);
  for (Eigen::Index i = 0; i < p_diagonal.size(); ++i)
    if (std::isfinite(p_diagonal[i]) && std::isfinite(inverse_diagonal[i]) &&
        p_diagonal[i] <= kUnidentifiedFraction * inverse_diagonal[i]) {
      loo.undefined[static_cast<std::size_t>(i)] = true;
      loo.error[i] = loo.variance[i] = std::numeric_limits<double>::quiet_NaN();
    }
  return loo;
}

}  // namespace pantopt::surrogate::kriging

namespace pantopt::surrogate::kriging {

namespace {

constexpr Eigen::Index kBatchBlock = 128;
// Below this many kernel evaluations (points x samples) one thread does it all: starting a
// thread costs about as much as 50,000 evaluations.
constexpr double kThreadedWork = 4e5;

// The mean alone: per point, sum_i alpha_i k(u, x_i) without storing the correlations. Points
// are handed out kMeanBlock at a time from `next`, so a thread slowed by other work on the machine
// takes fewer of them instead of holding up the other.
constexpr Eigen::Index kMeanBlock = 64;

void predict_means(const Problem& problem, const Factorisation& f, const Eigen::MatrixXd& points,
                   const Eigen::MatrixXd& samples, std::atomic<Eigen::Index>& next,
                   StandardBatch& out) {
  const auto n = static_cast<std::size_t>(problem.size());
  const auto d = static_cast<std::size_t>(problem.dim());
  const Eigen::Index m = points.cols();
  Eigen::VectorXd u(problem.dim()), scaled_u(problem.dim());
  for (Eigen::Index begin = next.fetch_add(kMeanBlock); begin < m;
       begin = next.fetch_add(kMeanBlock)) {
    const Eigen::Index end = std::min(begin + kMeanBlock, m);
    for (Eigen::Index j = begin; j < end; ++j) {
      u = points.col(j);
      scaled_u = f.inv_length_scales.cwiseProduct(u);
      // A constant trend's basis is (1): its dot with beta is beta_0, without building it.
      const double trend = problem.trend_degree == 0
                               ? f.beta[0]
                               : detail::polynomial_basis(u, problem.trend_degree).dot(f.beta);
      out.mean[j] = trend + correlation_dot(problem.kernel, samples.data(), n, d, scaled_u.data(),
                                            f.alpha.data());
    }
  }
}

// Mean and variance (and their gradients), by blocks of kBatchBlock points.
void predict_columns(const Problem& problem, const Factorisation& f, const Eigen::MatrixXd& points,
                     const Eigen::MatrixXd& samples, PredictOutputs outputs, Eigen::Index begin,
                     Eigen::Index end, StandardBatch& out) {
  const Eigen::Index n = problem.size();
  const Eigen::Index d = problem.dim();
  const bool gradients = outputs == PredictOutputs::with_gradients;
  const auto inverse_lower = f.inverse_lower.triangularView<Eigen::Lower>();
  Eigen::ArrayXd dr(n);
  Eigen::VectorXd scaled_u(d);
  Eigen::MatrixXd r, dk, w, g, q;
  for (Eigen::Index j0 = begin; j0 < end; j0 += kBatchBlock) {
    const Eigen::Index b = std::min(kBatchBlock, end - j0);
    r.resize(n, b);
    if (gradients) dk.resize(n, b);
    Eigen::MatrixXd basis(f.beta.size(), b);
    for (Eigen::Index jj = 0; jj < b; ++jj) {
      const Eigen::Index j = j0 + jj;
      scaled_u = f.inv_length_scales.cwiseProduct(points.col(j));
      correlation_column(problem.kernel, samples.data(), static_cast<std::size_t>(n),
                         static_cast<std::size_t>(d), scaled_u.data(), r.col(jj).data(),
                         gradients ? dk.col(jj).data() : nullptr);
      basis.col(jj) = detail::polynomial_basis(points.col(j), problem.trend_degree);
    }
    out.mean.segment(j0, b) = basis.transpose() * f.beta + r.transpose() * f.alpha;
    multiply_lower(f.inverse_lower, r);  // L^-1 r, in place: r is not needed after the mean
    const Eigen::MatrixXd& v = r;
    w = basis;
    w.noalias() -= f.trend_whitened.transpose() * v;  // f - F'R^-1 r
    g = f.gram.solve(w);
    for (Eigen::Index jj = 0; jj < b; ++jj)
      out.variance[j0 + jj] = f.sigma2 * (1.0 - v.col(jj).squaredNorm() + w.col(jj).dot(g.col(jj)));
    if (!gradients) continue;
    q.noalias() = inverse_lower.transpose() * v;  // R^-1 r
    for (Eigen::Index jj = 0; jj < b; ++jj) {
      const Eigen::Index j = j0 + jj;
      const Eigen::MatrixXd jacobian =
          detail::polynomial_basis_jacobian(points.col(j), problem.trend_degree);
      const bool positive = out.variance[j] > 0.0;
      for (Eigen::Index k = 0; k < d; ++k) {
        // d r_i / d u_k = 2 dk/ds h_ik / theta_k, h = scaled u - scaled x_i
        const double scale = 2.0 * f.inv_length_scales[k];
        dr = scale * dk.col(jj).array() *
             (f.inv_length_scales[k] * points(k, j) - samples.col(k).array());
        out.mean_gradient(k, j) = jacobian.col(k).dot(f.beta) + dr.matrix().dot(f.alpha);
        if (positive) {
          const Eigen::VectorXd w_gradient =
              jacobian.col(k) - f.trend_solved.transpose() * dr.matrix();
          out.variance_gradient(k, j) =
              2.0 * f.sigma2 * (w_gradient.dot(g.col(jj)) - dr.matrix().dot(q.col(jj)));
        } else {
          out.variance_gradient(k, j) = 0.0;
        }
      }
    }
  }
}

}  // namespace

StandardBatch predict_batch_standardised(const Problem& problem, const Factorisation& f,
                                         const Eigen::MatrixXd& points, PredictOutputs outputs,
                                         unsigned threads) {
  const Eigen::Index m = points.cols();
  const Eigen::Index d = problem.dim();
  StandardBatch out;
  out.mean.resize(m);
  if (outputs != PredictOutputs::mean) out.variance.resize(m);
  if (outputs == PredictOutputs::with_gradients) {
    out.mean_gradient.resize(d, m);
    out.variance_gradient.resize(d, m);
  }
  const Eigen::MatrixXd samples = f.scaled_points.transpose();  // n x d: columns vectorise
  const double work = static_cast<double>(m) * static_cast<double>(problem.size());
  const Eigen::Index blocks = (m + kBatchBlock - 1) / kBatchBlock;
  if (outputs == PredictOutputs::mean) {
    std::atomic<Eigen::Index> next{0};
    if (threads < 2 || work < kThreadedWork || m <= kMeanBlock) {
      predict_means(problem, f, points, samples, next, out);
    } else {
      const auto take_blocks = [&] { predict_means(problem, f, points, samples, next, out); };
      run_on_two_threads(take_blocks, take_blocks);
    }
    return out;
  }
  const auto predict_range = [&](Eigen::Index begin, Eigen::Index end) {
    predict_columns(problem, f, points, samples, outputs, begin, end, out);
  };
  if (threads < 2 || work < kThreadedWork || blocks < 2) {
    predict_range(0, m);
  } else {
    // Two halves on whole blocks; each thread writes its own columns of `out`.
    const Eigen::Index split = (blocks / 2) * kBatchBlock;
    run_on_two_threads([&] { predict_range(0, split); }, [&] { predict_range(split, m); });
  }
  out.variance = out.variance.cwiseMax(0.0);
  return out;
}

}  // namespace pantopt::surrogate::kriging
