#include "pantopt/surrogate/kriging/cross_correlation.hpp"

#include <algorithm>
#include <cmath>

// The loops below vectorise only with -fno-math-errno (sqrt) and, for GCC, -fopenmp-simd (the
// pragmas), both set on this file alone by the layer's CMakeLists.txt. Other compilers and
// platforms get the same loops, vectorised as far as they can.
// target_clones("arch=x86-64-v3") needs GCC 11; libmvec ships with glibc on x86-64 (2.22 on).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 11 && \
    defined(__GLIBC__)
// glibc declares libmvec's vector variants of exp only under -ffast-math; this declaration makes
// them known with exact IEEE semantics kept everywhere else (libmvec: _ZGVbN2v_exp for SSE2,
// _ZGVdN4v_exp for AVX2, _ZGVeN8v_exp for AVX-512, linked through libm).
extern "C" __attribute__((simd("notinbranch"))) double exp(double) noexcept;
// x86-64-v4 (AVX-512 F/BW/CD/DQ/VL): 8 doubles a vector; on this project's AMD Zen 5 bench machine
// libmvec's 8-wide exp and vsqrtpd on zmm take 0.65 and 0.29 ns an element against 0.88 and 0.57
// for the AVX2 pair; correlation_dot (d = 3, n = 1000, one thread) about 1.1 ns a pair against 1.7.
// -DPANTOPT_KERNEL_CLONES=OFF (PANTOPT_NO_KERNEL_CLONES) keeps the default one only: the code a
// CPU without AVX2 runs, which the sanitizer build tests that way on any machine.
#ifdef PANTOPT_NO_KERNEL_CLONES
#define PANTOPT_CLONED
#else
#define PANTOPT_CLONED __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#endif
#define PANTOPT_SIMD _Pragma("omp simd")
#define PANTOPT_SIMD_SUM _Pragma("omp simd reduction(+ : sum)")
#else
#define PANTOPT_CLONED
#define PANTOPT_SIMD
#define PANTOPT_SIMD_SUM
#endif

namespace pantopt::surrogate::kriging {

namespace {

// Samples per chunk: the squared distances of a chunk stay in L1.
constexpr std::size_t kChunk = 256;

// s[i] = sum_k (samples(begin + i, k) - u_k)^2, i < len, for D inputs known at compile time: one
// pass over the chunk, the partial sums in registers.
template <std::size_t D>
[[gnu::always_inline]] inline void squared_distances_fixed(const double* samples, std::size_t n,
                                                           const double* u, std::size_t begin,
                                                           std::size_t len, double* s) {
  const double* x = samples + begin;
  PANTOPT_SIMD
  for (std::size_t i = 0; i < len; ++i) {
    // From +0, one product added at a time: sum + h h contracts to fma(h, h, sum) in input
    // order, as in the one-pass-per-input loop below (0 + h_0^2 is h_0^2 rounded), where a first
    // h_0^2 + h_1^2 could contract either way.
    double sum = 0.0;
    for (std::size_t k = 0; k < D; ++k) sum += (x[k * n + i] - u[k]) * (x[k * n + i] - u[k]);
    s[i] = sum;
  }
}

// The same for any d: up to 6 inputs in one pass (the same operations in the same order, so the
// same values), more one pass per input. Inlined into each clone, so compiled for its ISA.
[[gnu::always_inline]] inline void squared_distances(const double* samples, std::size_t n,
                                                     std::size_t d, const double* u,
                                                     std::size_t begin, std::size_t len,
                                                     double* s) {
  switch (d) {
    case 1:
      return squared_distances_fixed<1>(samples, n, u, begin, len, s);
    case 2:
      return squared_distances_fixed<2>(samples, n, u, begin, len, s);
    case 3:
      return squared_distances_fixed<3>(samples, n, u, begin, len, s);
    case 4:
      return squared_distances_fixed<4>(samples, n, u, begin, len, s);
    case 5:
      return squared_distances_fixed<5>(samples, n, u, begin, len, s);
    case 6:
      return squared_distances_fixed<6>(samples, n, u, begin, len, s);
    default:
      break;
  }
  const double* x = samples + begin;
  for (std::size_t i = 0; i < len; ++i) s[i] = (x[i] - u[0]) * (x[i] - u[0]);
  for (std::size_t k = 1; k < d; ++k) {
    x = samples + k * n + begin;
    for (std::size_t i = 0; i < len; ++i) s[i] += (x[i] - u[k]) * (x[i] - u[k]);
  }
}

}  // namespace

// kernel.hpp's formulas: Matern-5/2 (1 + a + a^2 / 3) exp(-a), a = sqrt(5 s), dk/ds =
// -(5/6) (1 + a) exp(-a); Gaussian exp(-s / 2), dk/ds = -k / 2.
PANTOPT_CLONED void correlation_column(KernelKind kind, const double* samples, std::size_t n,
                                       std::size_t d, const double* scaled_u, double* values,
                                       double* ds) {
  double s[kChunk];
  for (std::size_t begin = 0; begin < n; begin += kChunk) {
    const std::size_t len = std::min(kChunk, n - begin);
    squared_distances(samples, n, d, scaled_u, begin, len, s);
    double* value = values + begin;
    if (kind == KernelKind::gaussian) {
      PANTOPT_SIMD
      for (std::size_t i = 0; i < len; ++i) value[i] = std::exp(-0.5 * s[i]);
      if (ds)
        for (std::size_t i = 0; i < len; ++i) ds[begin + i] = -0.5 * value[i];
    } else if (ds) {
      PANTOPT_SIMD
      for (std::size_t i = 0; i < len; ++i) {
        const double a = std::sqrt(5.0 * s[i]);
        const double e = std::exp(-a);
        value[i] = (1.0 + a + a * a * (1.0 / 3.0)) * e;
        ds[begin + i] = -(5.0 / 6.0) * (1.0 + a) * e;
      }
    } else {
      PANTOPT_SIMD
      for (std::size_t i = 0; i < len; ++i) {
        const double a = std::sqrt(5.0 * s[i]);
        value[i] = (1.0 + a + a * a * (1.0 / 3.0)) * std::exp(-a);
      }
    }
  }
}

PANTOPT_CLONED double correlation_dot(KernelKind kind, const double* samples, std::size_t n,
                                      std::size_t d, const double* scaled_u, const double* alpha) {
  double s[kChunk];
  double sum = 0.0;
  for (std::size_t begin = 0; begin < n; begin += kChunk) {
    const std::size_t len = std::min(kChunk, n - begin);
    squared_distances(samples, n, d, scaled_u, begin, len, s);
    const double* weight = alpha + begin;
    if (kind == KernelKind::gaussian) {
      PANTOPT_SIMD_SUM
      for (std::size_t i = 0; i < len; ++i) sum += weight[i] * std::exp(-0.5 * s[i]);
    } else {
      PANTOPT_SIMD_SUM
      for (std::size_t i = 0; i < len; ++i) {
        const double a = std::sqrt(5.0 * s[i]);
        sum += weight[i] * (1.0 + a + a * a * (1.0 / 3.0)) * std::exp(-a);
      }
    }
  }
  return sum;
}

}  // namespace pantopt::surrogate::kriging
