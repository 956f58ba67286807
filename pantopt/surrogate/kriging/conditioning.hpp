// Kriging conditioning (internal; Eigen): a fitted universal-kriging model conditioned on more
// samples with every hyperparameter held (length-scales, nugget, jitter, process variance): the
// kriging-believer step of a batch proposal, without a new likelihood search.
//
//   Conditioned c = condition(problem, f, extra_points, extra_z, /*refactorise=*/false);
//   StandardPrediction p = predict_standardised(c.problem, c.factorisation, u);
//
// The incremental update extends the Cholesky factor L of R by the new rows, [L 0; V' L22] with
// V = L^-1 K and L22 L22' = C - V'V (O(n^2 m) for m new samples), held as L^-1 by the block
// inverse (a fit keeps L^-1 only, so neither model holds L; log det R comes from diag(L^-1));
// the trend coefficients and the weights are then those of the enlarged data (GLS). refactorise =
// true computes the same model from a new factorisation of the enlarged R (O((n + m)^3)), for
// checking the update and for measuring it.
#pragma once

#include <Eigen/Dense>

#include "pantopt/surrogate/kriging/likelihood.hpp"

namespace pantopt::surrogate::kriging {

struct Conditioned {
  Problem problem;
  Factorisation factorisation;
};

// extra_points: m x d unit-box inputs (one row per sample); extra_z: their m standardised
// outputs. Throws pantopt::Error when the enlarged correlation matrix is not positive definite
// (a new point on top of an old one without a nugget).
Conditioned condition(const Problem& problem, const Factorisation& f,
                      const Eigen::MatrixXd& extra_points, const Eigen::VectorXd& extra_z,
                      bool refactorise);

}  // namespace pantopt::surrogate::kriging
