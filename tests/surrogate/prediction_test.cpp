#include "pantopt/surrogate/kriging/prediction.hpp"

#include <gtest/gtest.h>

#include <random>

namespace pantopt::surrogate::kriging {
namespace {

// Exactness of the mean and variance gradients at fixed, well-conditioned hyperparameters.
TEST(KrigingPrediction, GradientsMatchFiniteDifferences) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int n = 20;
  Eigen::MatrixXd points(n, 2);
  Eigen::VectorXd z(n);
  for (int i = 0; i < n; ++i) {
    points.row(i) << unit(rng), unit(rng);
    z[i] = std::sin(5.0 * points(i, 0)) + points(i, 1);
  }
  for (KernelKind kernel : {KernelKind::matern52, KernelKind::gaussian})
    for (int degree : {0, 1, 2})
      for (NuggetMode nugget : {NuggetMode::none, NuggetMode::fixed}) {
        const Problem problem = make_problem(points, z, kernel, degree, nugget, 1e-2);
        const Factorisation f = factorise(problem, Eigen::Vector2d(std::log(0.12), std::log(0.2)));
        for (int trial = 0; trial < 3; ++trial) {
          const Eigen::Vector2d u(unit(rng), unit(rng));
          const StandardPrediction p = predict_standardised(problem, f, u);
          for (int k = 0; k < 2; ++k) {
            const double h = 1e-5;
            Eigen::Vector2d plus = u, minus = u;
            plus[k] += h;
            minus[k] -= h;
            const StandardPrediction a = predict_standardised(problem, f, plus);
            const StandardPrediction b = predict_standardised(problem, f, minus);
            const double mean_fd = (a.mean - b.mean) / (2 * h);
            const double variance_fd = (a.variance - b.variance) / (2 * h);
            EXPECT_NEAR(p.mean_gradient[k], mean_fd, 1e-6 * (std::abs(mean_fd) + 1.0))
                << to_string(kernel) << degree << k;
            EXPECT_NEAR(p.variance_gradient[k], variance_fd, 1e-6 * (std::abs(variance_fd) + 1e-2))
                << to_string(kernel) << degree << k;
          }
        }
      }
}

}  // namespace
}  // namespace pantopt::surrogate::kriging
