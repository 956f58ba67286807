// Kriging likelihood (internal; Eigen): the data of a universal-kriging fit on standardised
// outputs and unit-box inputs, its Cholesky factorisation for given hyperparameters, and the
// concentrated log-likelihood with its analytic gradient in the log hyperparameters.
//
//   Problem problem = make_problem(points, z, KernelKind::matern52, 0, NuggetMode::none, 0.0);
//   Eigen::VectorXd log_params = Eigen::VectorXd::Constant(problem.num_parameters(),
//   std::log(0.5)); LikelihoodValue ll = concentrated_log_likelihood(problem, log_params, true);
//   Factorisation f = factorise(problem, log_params);   // beta, sigma2, alpha, ... for prediction
//
// Parameters: the log length-scales (unit-box units), then the log nugget when it is estimated.
// The nugget tau is relative to the process variance: R = C(theta) + tau I, or with noise scales
// s_i (Problem::noise_scales, set after make_problem) R = C(theta) + tau diag(s): sample i's noise
// variance is tau s_i sigma2. Empty noise scales take exactly the tau I code path.
#pragma once

#include <Eigen/Dense>

#include "pantopt/surrogate/surrogate.hpp"
#include "pantopt/surrogate/surrogate_options.hpp"

namespace pantopt::surrogate::kriging {

struct Problem {
  Eigen::MatrixXd points;  // d x n: one unit-box input per column
  Eigen::VectorXd z;       // n standardised outputs
  Eigen::MatrixXd trend;   // n x p: the trend basis at the points
  int trend_degree = 0;
  KernelKind kernel = KernelKind::matern52;
  NuggetMode nugget = NuggetMode::none;
  double fixed_nugget = 0.0;     // used when nugget == fixed
  Eigen::VectorXd noise_scales;  // empty: all 1; else n values > 0 (used with a nugget only)

  Eigen::Index dim() const { return points.rows(); }
  Eigen::Index size() const { return points.cols(); }
  Eigen::Index num_parameters() const { return dim() + (nugget == NuggetMode::estimated ? 1 : 0); }
  double nugget_of(const Eigen::VectorXd& log_params) const;  // tau
};

// points: n x d (one row per sample). Builds the trend basis of the given degree.
Problem make_problem(const Eigen::MatrixXd& points, const Eigen::VectorXd& z, KernelKind kernel,
                     int trend_degree, NuggetMode nugget, double fixed_nugget);

// Problem without sample i (for brute-force leave-one-out).
Problem without_sample(const Problem& problem, Eigen::Index i);

struct Factorisation {
  Eigen::MatrixXd lower;             // L: R + jitter I = L L' (R with the scaled nugget)
  Eigen::MatrixXd inverse_lower;     // L^-1 (lower triangle; set by factorise() only)
  Eigen::MatrixXd trend_whitened;    // L^-1 F
  Eigen::MatrixXd trend_solved;      // R^-1 F
  Eigen::LLT<Eigen::MatrixXd> gram;  // of F' R^-1 F
  Eigen::VectorXd beta;              // GLS trend coefficients
  Eigen::VectorXd alpha;             // R^-1 (z - F beta)
  Eigen::VectorXd inv_length_scales;
  Eigen::MatrixXd scaled_points;  // diag(inv_length_scales) * points, one column per sample
  double sigma2 = 0.0;            // ML process variance (standardised units)
  double nugget = 0.0;            // tau
  double jitter = 0.0;            // added to the diagonal to make R positive definite
  double log_likelihood = 0.0;
};

// Throws pantopt::Error when R stays indefinite with the largest jitter, or when the trend
// coefficients are not identifiable.
Factorisation factorise(const Problem& problem, const Eigen::VectorXd& log_params);

// L^-1 for L lower triangular (blocked; the upper triangle of the result is zero).
Eigen::MatrixXd inverse_of_lower(const Eigen::MatrixXd& lower);
// Lower triangle of R^-1 from the Cholesky factor (blocked triangular inverse and product).
Eigen::MatrixXd inverse_from_cholesky(const Eigen::MatrixXd& lower);

struct LikelihoodValue {
  double value = 0.0;        // concentrated log-likelihood (standardised outputs)
  Eigen::VectorXd gradient;  // d value / d log_params (when asked)
  double jitter = 0.0;
};

LikelihoodValue concentrated_log_likelihood(const Problem& problem,
                                            const Eigen::VectorXd& log_params, bool with_gradient);

}  // namespace pantopt::surrogate::kriging
