// The likelihood search from a thousand samples (the subset path of hyperparameter_search.hpp):
// it ends at the full-size optimum (a local maximum in the free parameters, a held bound where
// the likelihood rises beyond it), in few full-size evaluations where the optimum drifts with n.
#include "pantopt/surrogate/kriging/hyperparameter_search.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "pantopt/surrogate/kriging/subset.hpp"

namespace pantopt::surrogate::kriging {
namespace {

// The Hartmann-3 test function on the unit cube.
double hartmann3(const Eigen::Vector3d& x) {
  const double a[4] = {1.0, 1.2, 3.0, 3.2};
  const double A[4][3] = {{3, 10, 30}, {0.1, 10, 35}, {3, 10, 30}, {0.1, 10, 35}};
  const double P[4][3] = {{0.3689, 0.1170, 0.2673},
                          {0.4699, 0.4387, 0.7470},
                          {0.1091, 0.8732, 0.5547},
                          {0.0381, 0.5743, 0.8828}};
  double sum = 0.0;
  for (int i = 0; i < 4; ++i) {
    double exponent = 0.0;
    for (int k = 0; k < 3; ++k) exponent += A[i][k] * std::pow(x[k] - P[i][k], 2);
    sum -= a[i] * std::exp(-exponent);
  }
  return sum;
}

// Uniform in (0, 1) from the raw engine output: std::mt19937's sequence is fixed by the
// standard, its distributions' are not (so the data, and the measured counts below, are the same
// with every standard library).
double unit_from(std::mt19937& rng) { return (static_cast<double>(rng()) + 0.5) / 4294967296.0; }

// n random points in the unit cube and the standardised outputs of `f`.
template <class F>
Problem problem_of(int n, unsigned seed, F f) {
  std::mt19937 rng(seed);
  Eigen::MatrixXd points(n, 3);
  Eigen::VectorXd z(n);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) points(i, k) = unit_from(rng);
    z[i] = f(Eigen::Vector3d(points.row(i).transpose()));
  }
  z = (z.array() - z.mean()) / std::sqrt((z.array() - z.mean()).square().mean());
  return make_problem(points, z, KernelKind::matern52, 0, NuggetMode::none, 0.0);
}

// sin(2 x1) + x2^2 + 0.5 x3: the last input is linear, so its length-scale wants to grow past
// the upper bound.
Problem smooth_problem(int n, unsigned seed) {
  return problem_of(n, seed, [](const Eigen::Vector3d& x) {
    return std::sin(2.0 * x[0]) + x[1] * x[1] + 0.5 * x[2];
  });
}

double log_likelihood_at(const Problem& problem, const Eigen::VectorXd& log_params) {
  return concentrated_log_likelihood(problem, log_params, false).value;
}

// The free parameters at `log_params` are at a local maximum: a small gradient, and no step of
// 0.05 in a log parameter gains likelihood.
void expect_local_maximum(const Problem& problem, const SearchResult& result,
                          const std::vector<Eigen::Index>& free) {
  const LikelihoodValue at = concentrated_log_likelihood(problem, result.log_params, true);
  for (const Eigen::Index k : free) {
    // The search stops at a relative change of 1e-6 in a log-likelihood in the thousands.
    EXPECT_LT(std::abs(at.gradient[k]), 5.0) << k;
    for (const double step : {-0.05, 0.05}) {
      Eigen::VectorXd moved = result.log_params;
      moved[k] += step;
      EXPECT_LE(log_likelihood_at(problem, moved), result.log_likelihood + 1e-6) << k << step;
    }
  }
}

// Hartmann-3's optimum drifts with n (its length-scales grow with the samples, as in the d = 3
// benchmark): the extrapolated start saves most of the full-size search.
TEST(HyperparameterSearch, FromAThousandSamplesTheFullSizeSearchStartsNearItsOptimum) {
  const Problem problem = problem_of(1000, 3, hartmann3);
  const SearchResult result = maximise_likelihood(problem, 1, 1);
  // Measured 8 full-size evaluations; 21 from the 500-sample optimum without the extrapolation.
  EXPECT_LE(result.evaluations, 14);
  EXPECT_GT(result.subset_evaluations, 0);
  EXPECT_FALSE(result.length_scale_at_bound);
  expect_local_maximum(problem, result, {0, 1, 2});
}

TEST(HyperparameterSearch, ALengthScaleOnItsBoundAtTheSubsetIsHeldExactlyThere) {
  const Problem problem = smooth_problem(1000, 3);
  const SearchResult result = maximise_likelihood(problem, 1, 1);
  // The linear input's length-scale is held exactly on its upper bound, where the likelihood
  // still rises outwards (measured d/d log theta3 = +745).
  EXPECT_EQ(result.log_params[2], length_scale_bounds().hi);
  EXPECT_TRUE(result.length_scale_at_bound);
  const LikelihoodValue at = concentrated_log_likelihood(problem, result.log_params, true);
  EXPECT_GT(at.gradient[2], 1.0);
  expect_local_maximum(problem, result, {0, 1});
}

// With noise of sd 2e-4 (standardised) the first subset's optimum has the nugget on its lower
// bound (its 250 spread-out samples do not show the noise); the full set's likelihood pulls the
// held nugget inwards, so it is released and ends inside.
TEST(HyperparameterSearch, ABoundHeldFromTheSubsetIsReleasedWhenTheFullSetPullsInwards) {
  Problem problem = smooth_problem(1000, 5);
  Eigen::VectorXd z = problem.z;
  std::mt19937 rng(7);
  for (Eigen::Index i = 0; i < z.size(); ++i) {  // Box-Muller: standard normal noise
    const double radius = std::sqrt(-2.0 * std::log(unit_from(rng)));
    z[i] += 2e-4 * radius * std::cos(2.0 * std::acos(-1.0) * unit_from(rng));
  }
  problem = make_problem(problem.points.transpose(), z, KernelKind::matern52, 0,
                         NuggetMode::estimated, 0.0);
  const Eigen::Index nugget = 3;
  const double lowest = nugget_bounds().lo;
  const SearchResult on_subset =
      maximise_likelihood(subset_of(problem, maximin_subset(problem.points, 250)), 1, 1);
  ASSERT_LT(on_subset.log_params[nugget] - lowest, 1e-3);  // the precondition: held
  const SearchResult result = maximise_likelihood(problem, 1, 1);
  EXPECT_GT(result.log_params[nugget], lowest + 1.0);  // measured log tau -21.5 (bound -23.0)
  Eigen::VectorXd held = result.log_params;
  held[nugget] = lowest;
  EXPECT_GT(result.log_likelihood, log_likelihood_at(problem, held) + 1.0);
}

}  // namespace
}  // namespace pantopt::surrogate::kriging
