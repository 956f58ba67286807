// Optimum::root_sd_deg (the delta method: sd(D) / |D'| at the root, D = m_down - m_up) against the
// spread of the roots of joint posterior paths of D sampled from two Kriging fits
// (Kriging::posterior_covariance).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "pantopt/optimize/equalisation.hpp"
#include "pantopt/surrogate/kriging.hpp"

namespace pantopt::optimize {
namespace {

// Two smooth uplift curves that cross near 4.8 deg.
double down_N(double a) { return 40.0 + 4.0 * a + 2.0 * std::sin(a / 5.0); }
double up_N(double a) { return 70.0 - 2.0 * a + 0.03 * a * a; }

surrogate::SampleSet sampled(double (*f)(double), const std::vector<double>& angles_deg) {
  surrogate::SampleSet data(1);
  for (double a : angles_deg) data.add({a}, f(a));
  return data;
}

struct SampledRoots {
  double mean_deg = 0.0;
  double sd_deg = 0.0;
  int without_root = 0;
};

// `paths` joint posterior paths of D on `grid`; each path's root nearest `centre_deg` (sign change,
// linear interpolation).
SampledRoots sample_roots(const surrogate::Kriging& down, const surrogate::Kriging& up,
                          const std::vector<double>& grid, double centre_deg, int paths,
                          unsigned seed) {
  const std::size_t n = grid.size();
  std::vector<std::vector<double>> points;
  for (double a : grid) points.push_back({a});
  // The two directions' models are independent: cov(D) = cov(down) + cov(up).
  const std::vector<double> c_down = down.posterior_covariance(points);
  const std::vector<double> c_up = up.posterior_covariance(points);
  Eigen::MatrixXd covariance(n, n);
  Eigen::VectorXd mean(n);
  for (std::size_t i = 0; i < n; ++i) {
    mean[i] = down.predict(points[i]).mean - up.predict(points[i]).mean;
    for (std::size_t j = 0; j < n; ++j) covariance(i, j) = c_down[i * n + j] + c_up[i * n + j];
  }
  // A square root that tolerates the near-singular covariance of a smooth process on a fine grid.
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(covariance);
  const Eigen::MatrixXd root =
      eigen.eigenvectors() * eigen.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();

  std::mt19937_64 random(seed);
  std::normal_distribution<double> normal;
  std::vector<double> roots;
  SampledRoots result;
  Eigen::VectorXd z(n);
  for (int p = 0; p < paths; ++p) {
    for (std::size_t i = 0; i < n; ++i) z[i] = normal(random);
    const Eigen::VectorXd d = mean + root * z;
    bool found = false;
    double best = 0.0;
    for (std::size_t i = 0; i + 1 < n; ++i) {
      if ((d[i] > 0.0) == (d[i + 1] > 0.0)) continue;
      const double x = grid[i] + (grid[i + 1] - grid[i]) * d[i] / (d[i] - d[i + 1]);
      if (!found || std::abs(x - centre_deg) < std::abs(best - centre_deg)) best = x;
      found = true;
    }
    if (found) {
      roots.push_back(best);
    } else {
      ++result.without_root;
    }
  }
  double sum = 0.0, sum_sq = 0.0;
  for (double x : roots) sum += x;
  result.mean_deg = sum / roots.size();
  for (double x : roots) sum_sq += (x - result.mean_deg) * (x - result.mean_deg);
  result.sd_deg = std::sqrt(sum_sq / (roots.size() - 1.0));
  return result;
}

// The delta method linearises D about the root and neglects the uncertainty of D's slope, so the
// spread of the path roots matches it when sd(D) is small against D's curvature and length-scale,
// and it understates the spread on a sparse design. Tolerances: the sd of 4000 samples has a
// relative standard error of about 1/sqrt(2 * 4000) = 1.1 % and their mean one of sd / sqrt(4000)
// = 0.016 sd; the rest is the delta method's own error, measured below.
// `sd_tolerance` bounds |sampled / delta - 1|, `mean_tolerance_sd` |mean root - angle| / root_sd.
void expect_delta_method_agrees(const std::vector<double>& angles_deg, double sd_tolerance,
                                double mean_tolerance_sd) {
  const surrogate::KrigingBuilder builder;  // Matern-5/2, constant trend, no nugget: interpolates
  const surrogate::Kriging down = builder.train_kriging(sampled(down_N, angles_deg));
  const surrogate::Kriging up = builder.train_kriging(sampled(up_N, angles_deg));
  EqualisationProblem problem;
  problem.window = {0.0, 1000.0, false};  // the window plays no part here
  const Optimum o = EqualisationSolver(problem, down, up).run();
  ASSERT_TRUE(o.is_usable()) << o.status;
  ASSERT_TRUE(std::isfinite(o.root_sd_deg));
  ASSERT_GT(o.root_sd_deg, 1e-4);

  // +/- 8 root sds, 321 points (a step of 0.05 sd: the linear interpolation's error is far below
  // the spread).
  std::vector<double> grid;
  for (int i = 0; i <= 320; ++i) grid.push_back(o.angle_deg + o.root_sd_deg * (-8.0 + i / 20.0));
  const int paths = 4000;
  const SampledRoots s = sample_roots(down, up, grid, o.angle_deg, paths, 20261216u);
  const double ratio = s.sd_deg / o.root_sd_deg;
  std::printf(
      "root_sd_deg %.4g deg, sampled sd %.4g deg, ratio %.4f, mean offset %.3g sd, %d "
      "paths without a root\n",
      o.root_sd_deg, s.sd_deg, ratio, (s.mean_deg - o.angle_deg) / o.root_sd_deg, s.without_root);
  EXPECT_LE(s.without_root, paths / 1000);
  EXPECT_NEAR(ratio, 1.0, sd_tolerance);
  EXPECT_NEAR(s.mean_deg, o.angle_deg, mean_tolerance_sd * o.root_sd_deg);
}

// Six and five angles (root between samples 7 and 9 deg apart): measured with seed 20261216,
// root_sd_deg 0.0155 and 0.0313 deg, sampled/delta 0.997 and 0.997, mean offset 0.005 and
// 0.004 sd. 10 % and 0.1 sd leave room for the sampling error, yet catch a factor such as
// sqrt(2) (one direction's variance only, or counted twice).
TEST(RootSdSampling, DeltaMethodSdAgreesWithPosteriorPathRootsSixAngles) {
  expect_delta_method_agrees({-17.0, -10.0, -3.0, 1.0, 8.0, 17.0}, 0.10, 0.1);
}

TEST(RootSdSampling, DeltaMethodSdAgreesWithPosteriorPathRootsFiveAngles) {
  expect_delta_method_agrees({-17.0, -9.0, 0.0, 9.0, 17.0}, 0.10, 0.1);
}

// Three angles, as the paper's first design: root_sd_deg 0.879 deg, of the order of the
// curvature's scale; measured sampled/delta 1.074 (the delta method understates the spread by
// 7 %) and a mean root 0.167 sd above the solver's angle (skewed roots). 20 % and 0.3 sd: a
// factor-of-sqrt(2) error still fails.
TEST(RootSdSampling, DeltaMethodSdUnderstatesTheSpreadSlightlyOnThreeAngles) {
  expect_delta_method_agrees({-17.0, 0.0, 17.0}, 0.20, 0.3);
}

}  // namespace
}  // namespace pantopt::optimize
