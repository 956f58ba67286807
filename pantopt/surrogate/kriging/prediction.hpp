// Kriging prediction (internal; Eigen): the universal-kriging mean and variance at one unit-box
// point, with exact gradients in that point, and closed-form leave-one-out residuals, all in
// standardised output units.
//
//   Factorisation f = factorise(problem, log_params);
//   StandardPrediction p = predict_standardised(problem, f, u);   // p.mean, p.variance, ...
//   Eigen::MatrixXd c = posterior_covariance_standardised(problem, f, us);  // us: d x m
//   LeaveOneOut loo = closed_form_loo(f);                 // z_i - z_hat(-i), variances
//   StandardBatch b = predict_batch_standardised(problem, f, us, PredictOutputs::mean, 2);
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "pantopt/surrogate/kriging/likelihood.hpp"

namespace pantopt::surrogate::kriging {

struct StandardPrediction {
  double mean = 0.0;
  double variance = 0.0;  // sigma2 (1 - r'R^-1 r + w'(F'R^-1F)^-1 w), w = f - F'R^-1 r; >= 0
  Eigen::VectorXd mean_gradient;      // d / d u
  Eigen::VectorXd variance_gradient;  // d / d u (0 where the variance is clamped at 0)
};

StandardPrediction predict_standardised(const Problem& problem, const Factorisation& f,
                                        const Eigen::VectorXd& u);

struct StandardBatch {
  Eigen::VectorXd mean;               // m
  Eigen::VectorXd variance;           // m (empty for PredictOutputs::mean)
  Eigen::MatrixXd mean_gradient;      // d x m, d / d u (only with gradients)
  Eigen::MatrixXd variance_gradient;  // d x m
};

// predict_standardised() at every column of `points` (unit box, d x m), computing only the outputs
// asked for: the cross-correlations by vectorised kernel evaluations (cross_correlation.hpp; the
// mean alone without storing them), in blocks of columns; the variances by one triangular product
// L^-1 R_x per block (and R^-1 R_x for their gradients). Up to `threads` threads share the blocks
// when the work is large enough. Agrees with predict_standardised() to rounding (the vectorised
// exp differs from std::exp in the last bits).
StandardBatch predict_batch_standardised(const Problem& problem, const Factorisation& f,
                                         const Eigen::MatrixXd& points, PredictOutputs outputs,
                                         unsigned threads);

// The posterior covariance between the points (unit box, one per column of `points`, d x m):
// sigma2 (k(u_i, u_j) - r_i'R^-1 r_j + w_i'(F'R^-1F)^-1 w_j), the off-diagonal extension of
// StandardPrediction::variance (of the latent process: no nugget on the diagonal); symmetric,
// not clamped.
Eigen::MatrixXd posterior_covariance_standardised(const Problem& problem, const Factorisation& f,
                                                  const Eigen::MatrixXd& points);

struct LeaveOneOut {
  Eigen::VectorXd error;        // z_i - prediction at x_i from the other points (beta refitted)
  Eigen::VectorXd variance;     // its kriging variance (of z_i, nugget included)
  std::vector<bool> undefined;  // per sample: the other points do not identify the trend
};

// Dubrule (1983), with the trend: P = R^-1 - R^-1 F (F'R^-1 F)^-1 F' R^-1,
// error_i = (P z)_i / P_ii = alpha_i / P_ii, variance_i = sigma2 / P_ii. Where P_ii vanishes
// (a finite P_ii below 1e-9 (R^-1)_ii, rounding) the other points do not identify the trend (the
// only sample at a speed of a trend linear in speed): undefined_i, with error_i and variance_i
// NaN. A non-finite P_ii (overflow) is left as it comes out.
LeaveOneOut closed_form_loo(const Factorisation& f);

}  // namespace pantopt::surrogate::kriging
