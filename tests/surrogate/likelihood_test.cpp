#include "pantopt/surrogate/kriging/likelihood.hpp"

#include <gtest/gtest.h>

#include <random>

#include "pantopt/core/error.hpp"

namespace pantopt::surrogate::kriging {
namespace {

Problem random_problem(int n, int d, KernelKind kernel, int degree, NuggetMode nugget,
                       unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::MatrixXd points(n, d);
  Eigen::VectorXd z(n);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < d; ++k) points(i, k) = unit(rng);
    z[i] = std::sin(3.0 * points(i, 0)) + points.row(i).squaredNorm() + 0.05 * unit(rng);
  }
  z = (z.array() - z.mean()) / std::sqrt((z.array() - z.mean()).square().mean());
  return make_problem(points, z, kernel, degree, nugget, 1e-3);
}

// Also with per-sample noise scales s in [0.5, 8] (R = C + tau diag(s)) when there is a nugget.
TEST(KrigingLikelihood, GradientMatchesFiniteDifferences) {
  for (KernelKind kernel : {KernelKind::matern52, KernelKind::gaussian})
    for (int degree : {0, 1, 2})
      for (NuggetMode nugget : {NuggetMode::none, NuggetMode::fixed, NuggetMode::estimated})
        for (bool scaled : {false, true}) {
          if (scaled && nugget == NuggetMode::none) continue;
          Problem problem = random_problem(25, 2, kernel, degree, nugget, 7);
          if (scaled)
            problem.noise_scales =
                (Eigen::VectorXd::LinSpaced(problem.size(), 0.5, 8.0).array() *
                 (1.0 + 0.3 * Eigen::ArrayXd::LinSpaced(problem.size(), 0.0, 9.0).sin()))
                    .matrix();
          Eigen::VectorXd p(problem.num_parameters());
          p.head(2) << std::log(0.1), std::log(0.2);  // condition number below 1e4
          if (nugget == NuggetMode::estimated) p[2] = std::log(1e-2);
          const LikelihoodValue ll = concentrated_log_likelihood(problem, p, true);
          ASSERT_EQ(ll.jitter, 0.0);
          for (Eigen::Index k = 0; k < p.size(); ++k) {
            const double h = 1e-4;
            Eigen::VectorXd plus = p, minus = p;
            plus[k] += h;
            minus[k] -= h;
            const double fd = (concentrated_log_likelihood(problem, plus, false).value -
                               concentrated_log_likelihood(problem, minus, false).value) /
                              (2 * h);
            EXPECT_NEAR(ll.gradient[k], fd, 1e-6 * (std::abs(fd) + 1.0))
                << to_string(kernel) << " degree " << degree << " parameter " << k
                << (scaled ? " with noise scales" : "");
          }
        }
}

TEST(KrigingLikelihood, BlockedInverseEqualsDirectSolve) {
  const Problem problem = random_problem(300, 3, KernelKind::matern52, 0, NuggetMode::fixed, 3);
  const Factorisation f = factorise(problem, Eigen::VectorXd::Constant(3, std::log(0.2)));
  const Eigen::MatrixXd lower = f.lower.triangularView<Eigen::Lower>();
  const Eigen::MatrixXd direct =
      (lower * lower.transpose()).llt().solve(Eigen::MatrixXd::Identity(300, 300));
  const Eigen::MatrixXd blocked = inverse_from_cholesky(f.lower);
  const Eigen::MatrixXd difference = (blocked - direct).triangularView<Eigen::Lower>();
  EXPECT_LT(difference.cwiseAbs().maxCoeff(), 1e-8 * direct.cwiseAbs().maxCoeff());
}

// Large n: the factor, L^-1 and R^-1 from OpenBLAS (when built with it) against Eigen's.
TEST(KrigingLikelihood, LargeFactorAndInversesEqualEigens) {
  const Eigen::Index n = 700;
  const Problem problem = random_problem(n, 3, KernelKind::matern52, 0, NuggetMode::fixed, 5);
  const Factorisation f = factorise(problem, Eigen::VectorXd::Constant(3, std::log(0.2)));
  const Eigen::MatrixXd lower = f.lower.triangularView<Eigen::Lower>();
  const Eigen::MatrixXd r = lower * lower.transpose();
  const Eigen::MatrixXd eigen_lower = r.llt().matrixL();
  EXPECT_LT((lower - eigen_lower).cwiseAbs().maxCoeff(), 1e-10);
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(n, n);
  EXPECT_LT((f.inverse_lower * lower - identity).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_EQ(
      f.inverse_lower.triangularView<Eigen::StrictlyUpper>().toDenseMatrix().cwiseAbs().maxCoeff(),
      0.0);
  const Eigen::MatrixXd direct = r.llt().solve(identity);
  const Eigen::MatrixXd blocked = inverse_from_cholesky(f.lower);
  const Eigen::MatrixXd difference = (blocked - direct).triangularView<Eigen::Lower>();
  EXPECT_LT(difference.cwiseAbs().maxCoeff(), 1e-8 * direct.cwiseAbs().maxCoeff());
}

TEST(KrigingLikelihood, SingularMatrixGetsJitter) {
  Eigen::MatrixXd points(4, 1);
  points << 0.0, 0.5, 0.5, 1.0;
  const Problem problem = make_problem(points, Eigen::Vector4d(-1.0, 0.2, 0.2, 1.0),
                                       KernelKind::gaussian, 0, NuggetMode::none, 0.0);
  const Factorisation f = factorise(problem, Eigen::VectorXd::Constant(1, std::log(0.3)));
  EXPECT_GT(f.jitter, 0.0);
  EXPECT_TRUE(std::isfinite(f.log_likelihood));
}

}  // namespace
}  // namespace pantopt::surrogate::kriging
