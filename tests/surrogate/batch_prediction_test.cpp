// predict_batch(): the same numbers as predict() point by point (to rounding), only the outputs
// asked for, on one thread and on two, and the shape errors.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "pantopt/core/error.hpp"
#include "pantopt/surrogate/kriging.hpp"
#include "pantopt/surrogate/polynomial.hpp"

namespace pantopt::surrogate {
namespace {

SampleSet branin_like(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-17.0, 17.0), speed(200.0, 400.0);
  SampleSet data(2);
  for (int i = 0; i < n; ++i) {
    const double a = angle(rng), v = speed(rng);
    data.add({a, v}, 40.0 + 2.0 * a + 5.0 * std::sin(a / 4.0) * v / 300.0);
  }
  return data;
}

std::vector<double> grid_points(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-18.0, 18.0), speed(190.0, 410.0);
  std::vector<double> points;
  for (int i = 0; i < count; ++i) {
    points.push_back(angle(rng));
    points.push_back(speed(rng));
  }
  return points;
}

// The variances cancel to about 1e-16 x the prior variance times the conditioning: compared on the
// scale of the prior (Kriging's sigma2).
double prior_variance(const Surrogate& model) {
  for (const auto& [name, value] : model.summary().hyperparameters)
    if (name == "sigma2") return value;
  return 1.0;
}

void expect_matches_pointwise(const Surrogate& model, const std::vector<double>& points) {
  const double variance_tol = 1e-9 * prior_variance(model);
  const BatchPrediction all = model.predict_batch(points, 2, PredictOutputs::with_gradients);
  const BatchPrediction mv = model.predict_batch(points, 2, PredictOutputs::mean_variance);
  const BatchPrediction mean = model.predict_batch(points, 2, PredictOutputs::mean);
  const std::size_t m = points.size() / 2;
  ASSERT_EQ(all.size(), m);
  ASSERT_EQ(all.variance.size(), m);
  ASSERT_EQ(all.mean_gradient.size(), 2 * m);
  ASSERT_EQ(all.variance_gradient.size(), 2 * m);
  ASSERT_EQ(mv.variance.size(), m);
  EXPECT_TRUE(mv.mean_gradient.empty());
  ASSERT_EQ(mean.size(), m);
  EXPECT_TRUE(mean.variance.empty());
  for (std::size_t i = 0; i < m; ++i) {
    const Prediction p = model.predict({points[2 * i], points[2 * i + 1]});
    const double scale = std::abs(p.mean) + 1.0;
    EXPECT_NEAR(all.mean[i], p.mean, 1e-10 * scale) << i;
    EXPECT_NEAR(mean.mean[i], p.mean, 1e-10 * scale) << i;
    EXPECT_NEAR(mv.mean[i], p.mean, 1e-10 * scale) << i;
    EXPECT_NEAR(all.variance[i], p.variance, variance_tol) << i;
    EXPECT_NEAR(mv.variance[i], p.variance, variance_tol) << i;
    EXPECT_GE(mv.variance[i], 0.0);
    for (std::size_t k = 0; k < 2; ++k) {
      const double g = p.mean_gradient[k];
      const double vg = p.variance_gradient[k];
      EXPECT_NEAR(all.mean_gradient[2 * i + k], g, 1e-8 * (std::abs(g) + 1.0)) << i << k;
      EXPECT_NEAR(all.variance_gradient[2 * i + k], vg, 1e-6 * std::abs(vg) + 1e-2 * variance_tol)
          << i << k;
    }
  }
}

TEST(BatchPrediction, KrigingMatchesPointwiseOnOneThread) {
  for (TrendKind trend : {TrendKind::constant, TrendKind::quadratic})
    for (KernelKind kernel : {KernelKind::matern52, KernelKind::gaussian}) {
      SurrogateOptions options;
      options.trend = trend;
      options.kernel = kernel;
      options.starts = 1;
      // Without a nugget the Gaussian correlation matrix is so ill-conditioned here that both
      // ways agree to only 1e-6 relative (rounding amplified by the conditioning).
      if (kernel == KernelKind::gaussian) {
        options.nugget = NuggetMode::fixed;
        options.nugget_value = 1e-6;
      }
      const Kriging model = KrigingBuilder(options).train_kriging(branin_like(25, 3));
      SCOPED_TRACE(to_string(kernel) + ", " + to_string(trend));
      expect_matches_pointwise(model, grid_points(300, 4));  // 7500 pairs: one thread
    }
}

TEST(BatchPrediction, KrigingMatchesPointwiseOnTwoThreads) {
  SurrogateOptions options;
  options.starts = 1;
  options.nugget = NuggetMode::fixed;  // bounded conditioning: agreement to rounding
  options.nugget_value = 1e-6;
  const Kriging model = KrigingBuilder(options).train_kriging(branin_like(300, 5));
  expect_matches_pointwise(model, grid_points(1500, 6));  // 450,000 pairs, 12 blocks: threaded
}

TEST(BatchPrediction, KrigingAtTheSamplesInterpolatesWithZeroVariance) {
  const SampleSet data = branin_like(30, 7);
  SurrogateOptions options;
  options.starts = 1;
  const Kriging model = KrigingBuilder(options).train_kriging(data);
  const BatchPrediction b = model.predict_batch(data.inputs, 2, PredictOutputs::mean_variance);
  for (std::size_t i = 0; i < data.size(); ++i) {
    EXPECT_NEAR(b.mean[i], data.outputs[i], 1e-6 * (std::abs(data.outputs[i]) + 1.0)) << i;
    EXPECT_LT(b.variance[i], 1e-6) << i;
  }
}

TEST(BatchPrediction, ConstantKrigingAndDefaultImplementation) {
  SampleSet flat(2);
  for (int i = 0; i < 4; ++i) flat.add({1.0 * i, 2.0 * i * i}, 7.5);
  const Kriging constant = KrigingBuilder().train_kriging(flat);
  const BatchPrediction c =
      constant.predict_batch({0.5, 1.0, 2.0, 3.0}, 2, PredictOutputs::with_gradients);
  EXPECT_EQ(c.mean, (std::vector<double>{7.5, 7.5}));
  EXPECT_EQ(c.variance, (std::vector<double>{0.0, 0.0}));
  EXPECT_EQ(c.mean_gradient, std::vector<double>(4, 0.0));

  // The default predict_batch: predict() per point.
  const PolynomialLeastSquares line = PolynomialBuilder(1).train_polynomial(branin_like(20, 8));
  expect_matches_pointwise(line, grid_points(50, 9));
}

TEST(BatchPrediction, ShapeErrorsNameTheProblem) {
  SurrogateOptions options;
  options.starts = 1;
  const Kriging model = KrigingBuilder(options).train_kriging(branin_like(10, 10));
  EXPECT_THROW(model.predict_batch({1.0, 2.0, 3.0}, 2, PredictOutputs::mean), Error);
  EXPECT_THROW(model.predict_batch({1.0, 2.0, 3.0}, 3, PredictOutputs::mean), Error);
  EXPECT_THROW(model.predict_batch({1.0}, 0, PredictOutputs::mean), Error);
  EXPECT_TRUE(model.predict_batch({}, 2, PredictOutputs::mean).mean.empty());
  EXPECT_THROW(model.predict_batch({1.0, 2.0, 3.0, 4.0}, 4, PredictOutputs::mean), Error);
}

}  // namespace
}  // namespace pantopt::surrogate
