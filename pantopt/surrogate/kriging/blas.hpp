// BLAS / LAPACK seam (internal): the Cholesky factor, triangular inverse, L'L product and
// triangular matrix product of the Kriging, through OpenBLAS when pantopt is built with it
// (CMake option PANTOPT_OPENBLAS, on when libopenblas is found; single-threaded unless
// OPENBLAS_NUM_THREADS is set), else through Eigen's own kernels.
//
//   if (!cholesky_lower(a)) { ... }           // a: lower triangle of R, in place
//   invert_lower(a);  lower_gram(a);          // lower triangle of R^-1
//   multiply_lower(inverse_lower, b);         // b := L^-1 b (b: n x m)
#pragma once

#include <Eigen/Dense>

namespace pantopt::surrogate::kriging {

// From this size on the matrix kernels go to OpenBLAS when built with it; below it Eigen's own
// kernels (as fast there, and the small fits of a campaign stay as they were).
constexpr Eigen::Index kLapackMin = 128;

// Lower Cholesky factor in place (the strict upper triangle is neither read nor written); false
// when the matrix is not positive definite.
bool cholesky_lower(Eigen::MatrixXd& a);
// In place: lower triangle of l := l^-1 (l lower triangular; the strict upper triangle is neither
// read nor written). Throws pantopt::Error when l is singular.
void invert_lower(Eigen::Ref<Eigen::MatrixXd> l);
// In place: lower triangle of w := w' w for w lower triangular (LAPACK's dlauum).
void lower_gram(Eigen::Ref<Eigen::MatrixXd> w);
// b := l b with l lower triangular (its strict upper triangle is not read), n x n, b n x m.
void multiply_lower(const Eigen::MatrixXd& l, Eigen::Ref<Eigen::MatrixXd> b);

// "Eigen", or OpenBLAS's LAPACK (from n = 128) when pantopt was built with it.
const char* linear_algebra();

}  // namespace pantopt::surrogate::kriging
