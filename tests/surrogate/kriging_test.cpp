#include "pantopt/surrogate/kriging.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "pantopt/core/error.hpp"
#include "support/sample_data.hpp"

namespace pantopt::surrogate {
namespace {

bool any_warning_contains(const FitSummary& s, const std::string& text) {
  for (const std::string& w : s.warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

void expect_interpolates(const SampleSet& data, KernelKind kernel) {
  SurrogateOptions options;
  options.kernel = kernel;
  const Kriging model = KrigingBuilder(options).train_kriging(data);
  double sigma2 = 0.0;
  for (const auto& [name, value] : model.summary().hyperparameters)
    if (name == "sigma2") sigma2 = value;
  ASSERT_GT(sigma2, 0.0);
  for (std::size_t i = 0; i < data.size(); ++i) {
    const Prediction p = model.predict(data.row(i));
    EXPECT_NEAR(p.mean, data.outputs[i], 1e-6 * std::sqrt(sigma2)) << to_string(kernel) << i;
    EXPECT_LT(p.variance, 1e-8 * sigma2) << to_string(kernel) << i;
  }
  // Between the points the variance is positive.
  std::vector<double> between = data.row(0);
  for (std::size_t k = 0; k < data.dim; ++k) between[k] = 0.5 * (data.row(0)[k] + data.row(1)[k]);
  EXPECT_GT(model.predict(between).variance, 1e-8 * sigma2);
}

TEST(Kriging, InterpolatesWithoutNugget1D) {
  expect_interpolates(test_support::sample_1d(7), KernelKind::matern52);
  expect_interpolates(test_support::sample_1d(7), KernelKind::gaussian);
}

TEST(Kriging, InterpolatesWithoutNugget2D) {
  expect_interpolates(test_support::sample_2d(20), KernelKind::matern52);
  expect_interpolates(test_support::sample_2d(20), KernelKind::gaussian);
}

// Central differences of mean and variance in each raw input.
void expect_gradients_match(const Surrogate& model, const std::vector<double>& x,
                            const std::vector<double>& step, const std::string& label) {
  const Prediction p = model.predict(x);
  for (std::size_t k = 0; k < x.size(); ++k) {
    std::vector<double> plus = x, minus = x;
    plus[k] += step[k];
    minus[k] -= step[k];
    const Prediction a = model.predict(plus), b = model.predict(minus);
    const double mean_fd = (a.mean - b.mean) / (2 * step[k]);
    const double variance_fd = (a.variance - b.variance) / (2 * step[k]);
    EXPECT_NEAR(p.mean_gradient[k], mean_fd, 1e-5 * (std::abs(mean_fd) + 1e-3)) << label << k;
    EXPECT_NEAR(p.variance_gradient[k], variance_fd, 1e-3 * std::abs(variance_fd) + 1e-6)
        << label << k;
  }
}

// In raw units, on fitted models (the exactness of the formulas is tested on fixed
// hyperparameters in prediction_test.cpp; here the tolerance allows for rounding in the variance).
TEST(Kriging, PredictionGradientsMatchFiniteDifferences) {
  const SampleSet data = test_support::sample_2d(24, test_support::wavy_2d);
  for (KernelKind kernel : {KernelKind::matern52, KernelKind::gaussian})
    for (TrendKind trend : {TrendKind::constant, TrendKind::linear, TrendKind::quadratic})
      for (NuggetMode nugget : {NuggetMode::none, NuggetMode::fixed}) {
        SurrogateOptions options;
        options.kernel = kernel;
        options.trend = trend;
        options.nugget = nugget;
        options.nugget_value = 1e-3;
        options.starts = 2;
        const Kriging model = KrigingBuilder(options).train_kriging(data);
        const std::string label = model.summary().model + " input ";
        for (const std::vector<double>& x :
             {std::vector<double>{3.3, 281.0}, std::vector<double>{-15.2, 390.0},
              std::vector<double>{9.1, 222.0}})
          expect_gradients_match(model, x, {1e-4, 1e-3}, label);
      }
}

TEST(Kriging, SummaryReportsHyperparametersInRawUnits) {
  const Kriging model = KrigingBuilder().train_kriging(test_support::sample_2d(20));
  const FitSummary s = model.summary();
  EXPECT_EQ(s.model, "kriging(matern52, constant trend)");
  ASSERT_EQ(s.hyperparameters.size(), 3u);
  EXPECT_EQ(s.hyperparameters[0].first, "length_scale[x1]");
  EXPECT_EQ(s.hyperparameters[1].first, "length_scale[x2]");
  EXPECT_EQ(s.hyperparameters[2].first, "sigma2");
  // Bounds in raw units: [0.01, 10] x range (34 deg, 190 km/h between the extreme samples).
  EXPECT_GE(s.hyperparameters[0].second, 0.01 * 34 * 0.99);
  EXPECT_LE(s.hyperparameters[0].second, 10 * 34 * 1.01);
  EXPECT_TRUE(s.converged);
  EXPECT_EQ(s.samples, 20u);
  EXPECT_EQ(s.standardized_loo_residuals.size(), 20u);
  EXPECT_GT(s.q2, 0.9);
}

// A trend linear in speed with one sample at the second speed (a pipeline that failed there
// for every angle but one): the fit interpolates it, its LOO residual is undefined (NaN) and
// named in a warning, and the LOO statistics are over the other samples. This used to refuse
// the whole fit as an "overflow".
TEST(Kriging, ALoneSampleAtASpeedHasNoLooResidualAndTheFitStands) {
  SampleSet data(2);
  data.add({-17.0, 300.0}, -0.008);
  data.add({0.0, 300.0}, 0.004);
  data.add({17.0, 300.0}, 0.023);
  data.add({5.0, 400.0}, 0.012);
  SurrogateOptions options;
  options.trend = TrendKind::linear;
  const Kriging model = KrigingBuilder(options).train_kriging(data);
  const FitSummary s = model.summary();
  ASSERT_EQ(s.standardized_loo_residuals.size(), 4u);
  EXPECT_TRUE(std::isnan(s.standardized_loo_residuals[3]));
  for (std::size_t i = 0; i < 3; ++i) EXPECT_TRUE(std::isfinite(s.standardized_loo_residuals[i]));
  EXPECT_TRUE(std::isfinite(s.loo_rmse));
  EXPECT_GT(s.loo_rmse, 0.0);
  // Q2 over the three samples at 300 km/h: 1 - 3 RMSE^2 / their sum of squares about their mean.
  const double mean = (-0.008 + 0.004 + 0.023) / 3.0;
  double total = 0.0;
  for (double y : {-0.008, 0.004, 0.023}) total += (y - mean) * (y - mean);
  EXPECT_NEAR(s.q2, 1.0 - 3.0 * s.loo_rmse * s.loo_rmse / total, 1e-12);
  EXPECT_TRUE(std::isfinite(s.log_likelihood));
  EXPECT_NEAR(model.predict({5.0, 400.0}).mean, 0.012, 1e-6);
  const auto loo_warnings = [](const FitSummary& summary) {
    return std::count_if(
        summary.warnings.begin(), summary.warnings.end(), [](const std::string& w) {
          return w.rfind("leave-one-out: 1 of the 4 samples has no residual", 0) == 0 &&
                 w.find("LOO RMSE and Q2 are over the other 3") != std::string::npos;
        });
  };
  EXPECT_EQ(loo_warnings(s), 1);
  // Conditioned on one more sample at 300 km/h: the lone one is still undefined, said once, with
  // the new counts.
  SampleSet extra(2);
  extra.add({8.0, 300.0}, 0.01);
  const FitSummary conditioned = model.conditioned_on(extra).summary();
  EXPECT_EQ(std::count_if(conditioned.warnings.begin(), conditioned.warnings.end(),
                          [](const std::string& w) { return w.rfind("leave-one-out: ", 0) == 0; }),
            1);
  EXPECT_TRUE(std::any_of(conditioned.warnings.begin(), conditioned.warnings.end(),
                          [](const std::string& w) {
                            return w.rfind("leave-one-out: 1 of the 5 samples has", 0) == 0;
                          }));
  EXPECT_TRUE(std::isnan(conditioned.standardized_loo_residuals[3]));
}

// Outputs beyond what double arithmetic can square: model selection used to crash (SIGSEGV: no
// candidate had a finite likelihood) and an explicit kernel returned NaN statistics.
TEST(Kriging, HugeOutputsGiveAClearErrorNamingTheDataRange) {
  SampleSet data = test_support::sample_1d(6);
  for (double& y : data.outputs) y *= 1e155;
  for (const SurrogateOptions& options : {user_defaults(), SurrogateOptions()}) {
    const auto builder = make_builder(options);
    try {
      const auto model = builder->train(data);
      ADD_FAILURE() << "fitted " << model->summary().model << " with log-likelihood "
                    << model->summary().log_likelihood;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("6 outputs from "), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("rescale the output"), std::string::npos) << e.what();
    }
  }
}

// Every fit either succeeds with finite numbers or throws pantopt::Error, at any magnitude.
TEST(Kriging, EveryFitIsFiniteOrAnError) {
  for (double scale : {1e-300, 1e100, 1e150, 1e152, 1e153, 1e154, 1e160, 1e300}) {
    SampleSet data = test_support::sample_1d(7);
    for (double& y : data.outputs) y *= scale;
    for (const SurrogateOptions& options : {user_defaults(), SurrogateOptions()}) {
      std::shared_ptr<const Surrogate> model;
      try {
        model = make_builder(options)->train(data);
      } catch (const Error&) {
        continue;
      }
      const FitSummary s = model->summary();
      EXPECT_TRUE(std::isfinite(s.log_likelihood)) << scale;
      EXPECT_TRUE(std::isfinite(s.loo_rmse)) << scale;
      EXPECT_TRUE(std::isfinite(s.q2)) << scale;
      for (const auto& [name, value] : s.hyperparameters)
        EXPECT_TRUE(std::isfinite(value)) << name << " at scale " << scale;
      const Prediction p = model->predict({1.0});
      EXPECT_TRUE(std::isfinite(p.mean) && std::isfinite(p.variance)) << scale;
    }
  }
}

TEST(Kriging, DuplicatePointsEstimateANugget) {
  SampleSet data = test_support::sample_1d(6);
  data.add(data.row(2), data.outputs[2] + 0.5);  // a repeated, noisy evaluation
  data.add(data.row(4), data.outputs[4]);        // an exact repeat
  const Kriging model = KrigingBuilder().train_kriging(data);
  const FitSummary s = model.summary();
  EXPECT_TRUE(any_warning_contains(s, "2 duplicate input points")) << s.warnings.size();
  EXPECT_EQ(s.model, "kriging(matern52, constant trend, estimated nugget)");
  const Prediction p = model.predict(data.row(2));
  EXPECT_TRUE(std::isfinite(p.mean));
  // The mean of the two raw values there (measured 0.0024 off), not either of them (0.25 off).
  EXPECT_NEAR(p.mean, data.outputs[2] + 0.25, 0.02);
  EXPECT_NEAR(model.predict(data.row(4)).mean, data.outputs[4], 0.02);  // measured 0.0005 off
  EXPECT_GT(p.variance, 0.0);
}

TEST(Kriging, ConstantOutputsPredictTheConstant) {
  SampleSet data(2);
  for (int i = 0; i < 5; ++i) data.add({1.0 * i, 3.0 * i * i}, 42.0);
  const Kriging model = KrigingBuilder().train_kriging(data);
  const Prediction p = model.predict({1.5, 2.0});
  EXPECT_EQ(p.mean, 42.0);
  EXPECT_EQ(p.variance, 0.0);
  EXPECT_EQ(p.mean_gradient, (std::vector<double>{0.0, 0.0}));
  EXPECT_TRUE(any_warning_contains(model.summary(), "outputs equal 42"));
}

TEST(Kriging, TooFewPointsForTheTrendIsAnError) {
  SampleSet data = test_support::sample_2d(6);
  SurrogateOptions options;
  options.trend = TrendKind::quadratic;
  const KrigingBuilder builder(options);
  try {
    builder.train_kriging(data);
    FAIL() << "expected pantopt::Error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "kriging with a quadratic trend in 2 inputs needs at least 7 points, got 6");
  }
}

TEST(Kriging, WrongInputDimensionIsAnError) {
  const Kriging model = KrigingBuilder().train_kriging(test_support::sample_1d(5));
  EXPECT_THROW(model.predict({1.0, 2.0}), Error);
}

}  // namespace
}  // namespace pantopt::surrogate
