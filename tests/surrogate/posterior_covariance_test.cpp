// Kriging::posterior_covariance: the joint posterior covariance of the latent function at a set of
// points, the off-diagonal extension of predict().variance.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <string>
#include <vector>

#include "pantopt/core/error.hpp"
#include "pantopt/surrogate/kriging.hpp"
#include "support/sample_data.hpp"

namespace pantopt::surrogate {
namespace {

Eigen::MatrixXd as_matrix(const std::vector<double>& row_major, std::size_t n) {
  Eigen::MatrixXd c(n, n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) c(i, j) = row_major[i * n + j];
  return c;
}

double sigma2_of(const Kriging& model) {
  for (const auto& [name, value] : model.summary().hyperparameters)
    if (name == "sigma2") return value;
  return 0.0;
}

// Diagonal = predict().variance, symmetric, positive semi-definite up to rounding.
void expect_covariance_of(const Kriging& model, const std::vector<std::vector<double>>& points,
                          const std::string& label) {
  const std::vector<double> flat = model.posterior_covariance(points);
  ASSERT_EQ(flat.size(), points.size() * points.size()) << label;
  const Eigen::MatrixXd c = as_matrix(flat, points.size());
  const double sigma2 = sigma2_of(model);
  ASSERT_GT(sigma2, 0.0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_NEAR(c(i, i), model.predict(points[i]).variance, 1e-10 * sigma2) << label << " " << i;
    for (std::size_t j = 0; j < i; ++j) EXPECT_EQ(c(i, j), c(j, i)) << label;
  }
  const Eigen::VectorXd eigenvalues =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(c).eigenvalues();
  EXPECT_GE(eigenvalues.minCoeff(), -1e-9 * sigma2) << label;
  EXPECT_GT(eigenvalues.maxCoeff(), 1e-6 * sigma2) << label;  // not all zero
}

TEST(PosteriorCovariance, DiagonalIsThePredictiveVarianceAndTheMatrixIsPsd1D) {
  for (TrendKind trend : {TrendKind::constant, TrendKind::linear}) {
    SurrogateOptions options;
    options.trend = trend;
    const Kriging model = KrigingBuilder(options).train_kriging(test_support::sample_1d(6));
    std::vector<std::vector<double>> points;
    for (int i = 0; i <= 40; ++i) points.push_back({-20.0 + 40.0 * i / 40.0});
    expect_covariance_of(model, points, to_string(trend));
  }
}

TEST(PosteriorCovariance, DiagonalIsThePredictiveVarianceAndTheMatrixIsPsd2DWithNugget) {
  SurrogateOptions options;
  options.nugget = NuggetMode::estimated;
  SampleSet data = test_support::sample_2d(20, test_support::wavy_2d);
  for (std::size_t i = 0; i < data.size(); ++i) data.outputs[i] += 0.3 * std::sin(7.0 * i);
  const Kriging model = KrigingBuilder(options).train_kriging(data);
  std::vector<std::vector<double>> points;
  for (int i = 0; i < 25; ++i)
    points.push_back({-17.0 + 34.0 * (i % 5) / 4.0, 200.0 + 50.0 * (i / 5)});
  expect_covariance_of(model, points, "2-D, nugget");
}

// The latent function at a sample of a noise-free fit is known: no covariance with anything;
// two close points are almost fully correlated.
TEST(PosteriorCovariance, VanishesAtTheSamplesOfAnInterpolatingFitAndIsContinuous) {
  const SampleSet data = test_support::sample_1d(6);
  const Kriging model = KrigingBuilder().train_kriging(data);
  const double sigma2 = sigma2_of(model);
  const std::vector<std::vector<double>> points{{data.row(2)[0]}, {-5.0}, {-4.999}, {12.3}};
  const Eigen::MatrixXd c = as_matrix(model.posterior_covariance(points), points.size());
  for (std::size_t j = 0; j < points.size(); ++j) EXPECT_NEAR(c(0, j), 0.0, 1e-8 * sigma2) << j;
  ASSERT_GT(c(1, 1), 1e-6 * sigma2);
  EXPECT_NEAR(c(1, 2) / std::sqrt(c(1, 1) * c(2, 2)), 1.0, 1e-5);
  EXPECT_LT(std::abs(c(1, 3)) / std::sqrt(c(1, 1) * c(3, 3)), 0.99);
}

TEST(PosteriorCovariance, ConstantModelHasNoneAndWrongInputsThrow) {
  SampleSet flat(1);
  for (double a : {-17.0, 0.0, 17.0}) flat.add({a}, 5.0);
  const Kriging constant = KrigingBuilder().train_kriging(flat);
  EXPECT_EQ(constant.posterior_covariance({{1.0}, {2.0}}), std::vector<double>(4, 0.0));

  const Kriging model = KrigingBuilder().train_kriging(test_support::sample_1d(6));
  EXPECT_TRUE(model.posterior_covariance({}).empty());
  try {
    model.posterior_covariance({{1.0}, {1.0, 2.0}});
    FAIL() << "a point with two inputs must be refused";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("point 2 has 2 inputs, the model has 1"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace pantopt::surrogate
