#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "pantopt/surrogate/kriging/likelihood.hpp"
#include "pantopt/surrogate/kriging/prediction.hpp"

namespace pantopt::surrogate::kriging {
namespace {

// Closed-form LOO against n refits with the same (fixed) length-scales and nugget; beta is
// re-estimated in each refit, as the closed form assumes.
void expect_loo_matches_refits(KernelKind kernel, int degree, NuggetMode nugget) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int n = 18;
  Eigen::MatrixXd points(n, 2);
  Eigen::VectorXd z(n);
  for (int i = 0; i < n; ++i) {
    points.row(i) << unit(rng), unit(rng);
    z[i] = std::cos(4.0 * points(i, 0)) * points(i, 1) + 0.3 * points(i, 0);
  }
  const Problem problem = make_problem(points, z, kernel, degree, nugget, 1e-2);
  const Eigen::VectorXd log_params = Eigen::Vector2d(std::log(0.4), std::log(0.6));
  const Factorisation full = factorise(problem, log_params);
  const LeaveOneOut loo = closed_form_loo(full);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Problem rest = without_sample(problem, i);
    const Factorisation refit = factorise(rest, log_params);
    const StandardPrediction p = predict_standardised(rest, refit, points.row(i).transpose());
    EXPECT_NEAR(loo.error[i], z[i] - p.mean, 1e-8) << degree << " " << i;
    // Variance of z_i: the latent prediction variance plus the nugget, with the full sigma2.
    const double variance = full.sigma2 * (p.variance / refit.sigma2 + full.nugget);
    EXPECT_NEAR(loo.variance[i], variance, 1e-8 * variance) << degree << " " << i;
  }
}

TEST(KrigingLoo, ClosedFormEqualsRefitsForEveryTrend) {
  for (KernelKind kernel : {KernelKind::matern52, KernelKind::gaussian})
    for (int degree : {0, 1, 2}) expect_loo_matches_refits(kernel, degree, NuggetMode::none);
}

TEST(KrigingLoo, ClosedFormEqualsRefitsWithANugget) {
  for (int degree : {0, 1, 2})
    expect_loo_matches_refits(KernelKind::matern52, degree, NuggetMode::fixed);
}

// Three samples at one speed and one at another, a trend linear in both inputs: without the
// lone sample the speed coefficient is not identified, so its LOO residual is undefined (NaN;
// it used to be an infinite "overflow" that refused the whole fit). The others' refits exist.
TEST(KrigingLoo, TheOnlySampleIdentifyingATrendTermHasAnUndefinedResidual) {
  Eigen::MatrixXd points(4, 2);
  points << 0.0, 0.0, 0.5, 0.0, 1.0, 0.0, 0.6, 1.0;
  const Eigen::VectorXd z = Eigen::Vector4d(-1.0, 0.2, 1.1, 0.7);
  const Problem problem = make_problem(points, z, KernelKind::gaussian, 1, NuggetMode::none, 0.0);
  const Eigen::VectorXd log_params = Eigen::Vector2d(std::log(0.4), std::log(2.0));
  const LeaveOneOut loo = closed_form_loo(factorise(problem, log_params));
  EXPECT_EQ(loo.undefined, (std::vector<bool>{false, false, false, true}));
  EXPECT_TRUE(std::isnan(loo.error[3]));
  EXPECT_TRUE(std::isnan(loo.variance[3]));
  for (Eigen::Index i = 0; i < 3; ++i) {
    const Problem rest = without_sample(problem, i);
    const StandardPrediction p =
        predict_standardised(rest, factorise(rest, log_params), points.row(i).transpose());
    EXPECT_NEAR(loo.error[i], z[i] - p.mean, 1e-8) << i;
  }
}

}  // namespace
}  // namespace pantopt::surrogate::kriging
