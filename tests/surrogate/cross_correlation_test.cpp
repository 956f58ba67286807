// cross_correlation.hpp: the vectorised correlations (libmvec's exp) against correlation()
// (std::exp) at every element, both kernels, sample counts that are not multiples of the chunk or
// the vector width, a sample on the point (s = 0) and samples so far that the correlation
// underflows to 0. This machine's CPU picks one of the clones (baseline, AVX2, AVX-512), all
// compiled from one source; the sanitizer build (PANTOPT_KERNEL_CLONES=OFF) tests the baseline one.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "pantopt/surrogate/kriging/cross_correlation.hpp"
#include "pantopt/surrogate/kriging/kernel.hpp"

namespace pantopt::surrogate::kriging {
namespace {

struct Samples {
  std::size_t n, d;
  std::vector<double> columns;  // n x d, column-major
  std::vector<double> u;        // the point
  double s(std::size_t i) const {
    double sum = 0.0;
    for (std::size_t k = 0; k < d; ++k) sum += std::pow(columns[k * n + i] - u[k], 2);
    return sum;
  }
};

Samples random_samples(std::size_t n, std::size_t d, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-3.0, 3.0);
  Samples x{n, d, std::vector<double>(n * d), std::vector<double>(d)};
  for (double& v : x.columns) v = unit(rng);
  for (double& v : x.u) v = unit(rng);
  for (std::size_t k = 0; k < d; ++k) {
    x.columns[k * n + 7] = x.u[k];            // on the point: k = 1, dk/ds finite
    x.columns[k * n + n - 1] = 1e3 + x.u[k];  // s = 1e6 d: k underflows to 0
  }
  return x;
}

// A few ulps of exp, relative; exp(-x) turns an ulp of its argument x into x ulps of the result.
double exp_argument(KernelKind kind, double s) {
  return kind == KernelKind::gaussian ? 0.5 * s : std::sqrt(5.0 * s);
}

void expect_close(double actual, double expected, double argument, const char* what,
                  std::size_t i) {
  EXPECT_NEAR(actual, expected, 1e-15 * (1.0 + argument) * std::abs(expected) + 1e-300)
      << what << " at " << i;
  EXPECT_TRUE(std::isfinite(actual)) << what << " at " << i;
}

TEST(CrossCorrelation, ColumnsAndDotsAgreeWithTheScalarKernelAtEverySample) {
  for (KernelKind kind : {KernelKind::matern52, KernelKind::gaussian})
    for (const auto& [n, d] : {std::pair<std::size_t, std::size_t>{517, 3},
                               {9, 1},
                               {256, 2},
                               {33, 4},
                               {300, 5},
                               {40, 6},
                               {70, 7}}) {
      const Samples x = random_samples(n, d, static_cast<unsigned>(n + d));
      std::vector<double> values(n), ds(n), values_only(n), alpha(n);
      correlation_column(kind, x.columns.data(), n, d, x.u.data(), values.data(), ds.data());
      correlation_column(kind, x.columns.data(), n, d, x.u.data(), values_only.data(), nullptr);
      std::mt19937 rng(3);
      std::normal_distribution<double> weight(0.0, 1e4);  // a near-interpolating fit's alphas
      double expected_dot = 0.0, magnitude = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        const CorrelationValue c = correlation(kind, x.s(i));
        const double argument = exp_argument(kind, x.s(i));
        expect_close(values[i], c.value, argument, "value", i);
        expect_close(ds[i], c.ds, argument, "dk/ds", i);
        expect_close(values_only[i], c.value, argument, "value without dk/ds", i);
        alpha[i] = weight(rng);
        expected_dot += alpha[i] * c.value;
        magnitude += std::abs(alpha[i] * c.value);
      }
      EXPECT_EQ(values[7], 1.0);
      EXPECT_EQ(values[n - 1], 0.0);
      const double dot = correlation_dot(kind, x.columns.data(), n, d, x.u.data(), alpha.data());
      EXPECT_NEAR(dot, expected_dot, 1e-14 * magnitude) << "n " << n << " d " << d;
    }
}

}  // namespace
}  // namespace pantopt::surrogate::kriging
