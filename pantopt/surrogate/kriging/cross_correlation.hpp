// Correlations between one point and every sample: the batch prediction's inner loop (internal;
// plain arrays, no Eigen). On x86-64 with GCC and glibc each function is compiled three times, for
// the baseline ISA (SSE2), x86-64-v3 (AVX2 + FMA) and x86-64-v4 (AVX-512), and the loader runs the
// best one the CPU supports (GCC's target_clones): one binary, portable, with the vector exp of
// glibc's libmvec in each (about 2x the throughput of Eigen's SSE2 exp, 4x with AVX2, more with
// AVX-512 where the CPU has full-width units). Values agree with correlation()
// (std::exp) to libmvec's accuracy, a few ulps; the sums in another order than a matrix-vector
// product's, so to rounding.
//
//   // samples: n x d scaled sample points, column-major; scaled_u: the point / length-scales
//   correlation_column(kernel, samples, n, d, scaled_u, values, ds);  // k(u, x_i); ds may be null
//   double c = correlation_dot(kernel, samples, n, d, scaled_u, alpha);  // sum_i alpha_i k(u, x_i)
#pragma once

#include <cstddef>

#include "pantopt/surrogate/surrogate_options.hpp"

namespace pantopt::surrogate::kriging {

// values[i] = k(u, x_i) and, when ds is not null, ds[i] = dk/ds there (kernel.hpp's s).
void correlation_column(KernelKind kind, const double* samples, std::size_t n, std::size_t d,
                        const double* scaled_u, double* values, double* ds);

// sum_i alpha_i k(u, x_i), without storing the correlations.
double correlation_dot(KernelKind kind, const double* samples, std::size_t n, std::size_t d,
                       const double* scaled_u, const double* alpha);

}  // namespace pantopt::surrogate::kriging
