#include "pantopt/doe/contour_criterion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace pantopt::doe {
namespace {

// Monte Carlo of E[max(eps - |D|, 0)] and E[max(eps^2 - D^2, 0)] for D ~ N(mean, sd^2).
std::pair<double, double> sampled(double mean, double sd) {
  std::mt19937_64 rng(42);
  std::normal_distribution<double> d(mean, sd);
  const double eps_f = 2.0 * sd, eps_c = 1.96 * sd;
  double f = 0.0, c = 0.0;
  const int n = 400000;
  for (int i = 0; i < n; ++i) {
    const double x = d(rng);
    f += std::max(eps_f - std::abs(x), 0.0);
    c += std::max(eps_c * eps_c - x * x, 0.0);
  }
  return {f / n, c / n};
}

TEST(ContourCriterion, ClosedFormsMatchMonteCarlo) {
  for (auto [mean, sd] : {std::pair{0.0, 1.0}, {1.5, 2.0}, {-3.0, 1.0}, {10.0, 4.0}}) {
    const auto [f, c] = sampled(mean, sd);
    EXPECT_NEAR(expected_feasibility(mean, sd), f, 0.01 * sd) << mean << " " << sd;
    EXPECT_NEAR(contour_improvement(mean, sd), c, 0.02 * sd * sd) << mean << " " << sd;
  }
}

TEST(ContourCriterion, VanishesWhereTheMismatchIsKnownAndPeaksAtTheZero) {
  EXPECT_EQ(expected_feasibility(3.0, 0.0), 0.0);
  EXPECT_EQ(contour_improvement(3.0, 0.0), 0.0);
  EXPECT_GT(expected_feasibility(0.0, 1.0), expected_feasibility(1.0, 1.0));
  EXPECT_GT(contour_improvement(0.0, 1.0), contour_improvement(1.0, 1.0));
  EXPECT_LT(expected_feasibility(20.0, 1.0), 1e-12);
}

}  // namespace
}  // namespace pantopt::doe
