#include "pantopt/surrogate/polynomial.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "pantopt/core/error.hpp"
#include "support/sample_data.hpp"

namespace pantopt::surrogate {
namespace {

std::map<std::string, double> coefficients(const Surrogate& model) {
  std::map<std::string, double> out;
  for (const auto& [name, value] : model.summary().hyperparameters) out[name] = value;
  return out;
}

double known_quadratic(double x1, double x2) {
  return 3.0 + 2.0 * x1 - x2 + 0.5 * x1 * x1 - 0.25 * x1 * x2 + 1.5 * x2 * x2;
}

TEST(PolynomialLeastSquares, QuadraticIsExactOnAQuadratic) {
  SampleSet data(2);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j) {
      const double x1 = -17.0 + 11.0 * i, x2 = 200.0 + 100.0 * j;
      data.add({x1, x2}, known_quadratic(x1, x2));
    }
  const PolynomialLeastSquares model = PolynomialBuilder(2).train_polynomial(data);
  auto c = coefficients(model);
  EXPECT_NEAR(c["c[1]"], 3.0, 1e-6);
  EXPECT_NEAR(c["c[x1]"], 2.0, 1e-9);
  EXPECT_NEAR(c["c[x2]"], -1.0, 1e-9);
  EXPECT_NEAR(c["c[x1^2]"], 0.5, 1e-11);
  EXPECT_NEAR(c["c[x1*x2]"], -0.25, 1e-11);
  EXPECT_NEAR(c["c[x2^2]"], 1.5, 1e-11);
  EXPECT_NEAR(model.summary().loo_rmse, 0.0, 1e-6);

  const Prediction p = model.predict({4.75, 333.0});
  EXPECT_NEAR(p.mean, known_quadratic(4.75, 333.0), 1e-6);
  EXPECT_NEAR(p.mean_gradient[0], 2.0 + 4.75 - 0.25 * 333.0, 1e-8);
  EXPECT_NEAR(p.mean_gradient[1], -1.0 - 0.25 * 4.75 + 3.0 * 333.0, 1e-8);
  EXPECT_NEAR(p.variance, 0.0, 1e-12);
}

TEST(PolynomialLeastSquares, ResidualVarianceIsOverTheDegreesOfFreedom) {
  // y = 0, 1, 1, 3 at x = 0..3: the line -0.1 + 0.9 x leaves residuals 0.1, 0.2, -0.7, 0.4, their
  // squares summing to 0.7 over n - p = 2 degrees of freedom.
  SampleSet data(1);
  const double y[] = {0.0, 1.0, 1.0, 3.0};
  for (int i = 0; i < 4; ++i) data.add({1.0 * i}, y[i]);
  const PolynomialLeastSquares model = PolynomialBuilder(1).train_polynomial(data);
  double sigma2 = -1.0;
  for (const auto& [name, value] : model.summary().hyperparameters)
    if (name == "sigma2") sigma2 = value;
  EXPECT_NEAR(sigma2, 0.35, 1e-12);
}

TEST(PolynomialLeastSquares, PaperLinesCrossAt679Degrees) {
  SampleSet down(1), up(1);
  down.add({-17.0}, -44.89);
  down.add({0.0}, 10.56);
  down.add({17.0}, 132.50);
  up.add({-17.0}, 202.47);
  up.add({0.0}, 81.47);
  up.add({17.0}, 26.15);
  const PolynomialBuilder line(1);
  const PolynomialLeastSquares line_down = line.train_polynomial(down);
  const PolynomialLeastSquares line_up = line.train_polynomial(up);
  auto d = coefficients(line_down);
  auto u = coefficients(line_up);
  const double crossing_deg = (u["c[1]"] - d["c[1]"]) / (d["c[x1]"] - u["c[x1]"]);
  EXPECT_NEAR(crossing_deg, 6.79, 0.02);
  EXPECT_NEAR(line_down.predict({crossing_deg}).mean, line_up.predict({crossing_deg}).mean, 1e-9);
  EXPECT_EQ(line_down.summary().model, "linear");
  EXPECT_GT(line_down.predict({crossing_deg}).variance, 0.0);
}

TEST(PolynomialLeastSquares, ReportsTooFewDistinctPoints) {
  SampleSet data(2);
  data.add({0.0, 1.0}, 1.0);
  data.add({1.0, 2.0}, 2.0);
  data.add({1.0, 2.0}, 2.5);
  const PolynomialBuilder line(1);
  try {
    line.train_polynomial(data);
    FAIL() << "expected pantopt::Error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "linear fit needs at least 3 distinct points, got 2");
  }
  SampleSet aligned(2);
  for (int i = 0; i < 4; ++i) aligned.add({1.0 * i, 2.0 * i}, 1.0 * i);
  EXPECT_THROW(line.train_polynomial(aligned), Error);
}

TEST(PolynomialLeastSquares, NoResidualDegreeOfFreedomIsReported) {
  SampleSet data(1);
  data.add({-17.0}, 1.0);
  data.add({0.0}, 3.0);
  data.add({17.0}, 2.0);
  const PolynomialLeastSquares model = PolynomialBuilder(2).train_polynomial(data);
  const FitSummary s = model.summary();
  EXPECT_EQ(model.predict({3.0}).variance, 0.0);
  EXPECT_TRUE(std::isnan(s.loo_rmse));
  EXPECT_EQ(s.warnings.size(), 2u);
}

TEST(PolynomialLeastSquares, ClosedFormLooEqualsRefits) {
  const SampleSet data = test_support::sample_2d(15);
  for (int degree : {1, 2}) {
    const PolynomialLeastSquares model = PolynomialBuilder(degree).train_polynomial(data);
    double press = 0.0;
    for (std::size_t i = 0; i < data.size(); ++i) {
      SampleSet rest(2);
      for (std::size_t j = 0; j < data.size(); ++j)
        if (j != i) rest.add(data.row(j), data.outputs[j]);
      const PolynomialLeastSquares refit = PolynomialBuilder(degree).train_polynomial(rest);
      press += std::pow(data.outputs[i] - refit.predict(data.row(i)).mean, 2);
    }
    EXPECT_NEAR(model.summary().loo_rmse, std::sqrt(press / data.size()), 1e-9) << degree;
  }
}

// Noise scales weigh the samples: a sample of scale 1/2 counts as two of scale 1 at its point
// (the same coefficients and mean), and the closed-form LOO of the weighted fit equals weighted
// refits without each sample.
TEST(PolynomialLeastSquares, NoiseScalesWeighTheSamples) {
  const SampleSet data = test_support::sample_2d(12);
  SampleSet repeated = data;
  repeated.add(data.row(3), data.outputs[3]);
  SampleSet weighted = data;
  std::vector<double> scales(data.size(), 1.0);
  scales[3] = 0.5;
  weighted.set_noise_scales(scales);
  for (int degree : {1, 2}) {
    SCOPED_TRACE(degree);
    const PolynomialBuilder builder(degree);
    const PolynomialLeastSquares a = builder.train_polynomial(repeated);
    const PolynomialLeastSquares b = builder.train_polynomial(weighted);
    const PolynomialLeastSquares plain = builder.train_polynomial(data);
    const auto ca = coefficients(a), cb = coefficients(b), cp = coefficients(plain);
    for (const auto& [name, value] : ca) {
      if (name == "sigma2") continue;  // the repeat adds a degree of freedom
      EXPECT_NEAR(cb.at(name), value, 1e-9 * (1.0 + std::abs(value))) << name;
    }
    EXPECT_GT(std::abs(cb.at("c[1]") - cp.at("c[1]")), 1e-9);  // the weight changed the fit
    EXPECT_NEAR(b.predict({0.3, 250.0}).mean, a.predict({0.3, 250.0}).mean, 1e-9);

    double press = 0.0;
    for (std::size_t i = 0; i < weighted.size(); ++i) {
      SampleSet rest(2);
      std::vector<double> rest_scales;
      for (std::size_t j = 0; j < weighted.size(); ++j)
        if (j != i) {
          rest.add(weighted.row(j), weighted.outputs[j]);
          rest_scales.push_back(scales[j]);
        }
      rest.set_noise_scales(rest_scales);
      const PolynomialLeastSquares refit = PolynomialBuilder(degree).train_polynomial(rest);
      press += std::pow(weighted.outputs[i] - refit.predict(weighted.row(i)).mean, 2);
    }
    EXPECT_NEAR(b.summary().loo_rmse, std::sqrt(press / weighted.size()), 1e-9);
  }
  SampleSet bad = data;
  bad.noise_scales.assign(data.size(), 1.0);
  bad.noise_scales[0] = 0.0;
  EXPECT_THROW(PolynomialBuilder(1).train_polynomial(bad), Error);
}

TEST(PolynomialLeastSquares, GradientsMatchFiniteDifferences) {
  const SampleSet data = test_support::sample_2d(15);
  const PolynomialLeastSquares model = PolynomialBuilder(2).train_polynomial(data);
  const std::vector<double> x{3.3, 280.0};
  const Prediction p = model.predict(x);
  for (std::size_t k = 0; k < 2; ++k) {
    const double h = k == 0 ? 1e-4 : 1e-3;
    std::vector<double> plus = x, minus = x;
    plus[k] += h;
    minus[k] -= h;
    const Prediction a = model.predict(plus), b = model.predict(minus);
    EXPECT_NEAR(p.mean_gradient[k], (a.mean - b.mean) / (2 * h),
                1e-6 * std::abs(p.mean_gradient[k]) + 1e-9);
    EXPECT_NEAR(p.variance_gradient[k], (a.variance - b.variance) / (2 * h),
                1e-5 * std::abs(p.variance_gradient[k]) + 1e-9);
  }
}

}  // namespace
}  // namespace pantopt::surrogate
