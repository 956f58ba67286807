// Per-sample noise scales (SampleSet::noise_scales): R + tau diag(s) in the Kriging likelihood
// (its gradient: likelihood_test.cpp), leave-one-out (refits) and the fit; scales all 1 give the
// numbers of empty scales; the right scales on heteroscedastic data beat none.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "pantopt/core/error.hpp"
#include "pantopt/surrogate/kriging.hpp"
#include "pantopt/surrogate/kriging/likelihood.hpp"
#include "pantopt/surrogate/kriging/prediction.hpp"

namespace pantopt::surrogate {
namespace {

// 2-D problem in the unit box with scales in [0.5, 8] (non-uniform).
kriging::Problem scaled_problem(NuggetMode nugget, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int n = 22;
  Eigen::MatrixXd points(n, 2);
  Eigen::VectorXd z(n), scales(n);
  for (int i = 0; i < n; ++i) {
    points.row(i) << unit(rng), unit(rng);
    z[i] = std::sin(3.0 * points(i, 0)) + points(i, 1) * points(i, 1) + 0.1 * unit(rng);
    scales[i] = 0.5 + 7.5 * unit(rng);
  }
  z = (z.array() - z.mean()) / std::sqrt((z.array() - z.mean()).square().mean());
  kriging::Problem p = kriging::make_problem(points, z, KernelKind::matern52, 1, nugget, 1e-2);
  p.noise_scales = scales;
  return p;
}

// The gradient with scales: KrigingLikelihood.GradientMatchesFiniteDifferences.
TEST(NoiseScales, TheScalesChangeTheLikelihood) {
  for (NuggetMode nugget : {NuggetMode::fixed, NuggetMode::estimated}) {
    const kriging::Problem problem = scaled_problem(nugget, 5);
    Eigen::VectorXd p(problem.num_parameters());
    p.head(2) << std::log(0.15), std::log(0.3);
    if (nugget == NuggetMode::estimated) p[2] = std::log(3e-2);
    const kriging::LikelihoodValue ll = kriging::concentrated_log_likelihood(problem, p, false);
    // The scales matter: the value differs from the homoscedastic one.
    kriging::Problem plain = problem;
    plain.noise_scales.resize(0);
    EXPECT_GT(std::abs(kriging::concentrated_log_likelihood(plain, p, false).value - ll.value),
              1e-3);
  }
}

TEST(NoiseScales, ClosedFormLooEqualsRefitsWithScaledNugget) {
  const kriging::Problem problem = scaled_problem(NuggetMode::fixed, 9);
  const Eigen::VectorXd log_params = Eigen::Vector2d(std::log(0.4), std::log(0.6));
  const kriging::Factorisation full = kriging::factorise(problem, log_params);
  const kriging::LeaveOneOut loo = kriging::closed_form_loo(full);
  for (Eigen::Index i = 0; i < problem.size(); ++i) {
    const kriging::Problem rest = kriging::without_sample(problem, i);
    ASSERT_EQ(rest.noise_scales.size(), problem.size() - 1);
    const kriging::Factorisation refit = kriging::factorise(rest, log_params);
    const kriging::StandardPrediction p =
        kriging::predict_standardised(rest, refit, problem.points.col(i));
    EXPECT_NEAR(loo.error[i], problem.z[i] - p.mean, 1e-8) << i;
    // Variance of z_i: the latent prediction variance plus sample i's scaled nugget.
    const double variance =
        full.sigma2 * (p.variance / refit.sigma2 + full.nugget * problem.noise_scales[i]);
    EXPECT_NEAR(loo.variance[i], variance, 1e-8 * variance) << i;
  }
}

// Outputs of f(a, v) on a 6 x 3 grid plus noise of standard deviation sd * sqrt(scale_i), where
// the scale grows 16-fold from the highest to the lowest "speed" (like (q_max / q)^2).
SampleSet heteroscedastic_data(double sd, unsigned seed, std::vector<double>& scales) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  SampleSet data(2);
  scales.clear();
  for (int rep = 0; rep < 2; ++rep)
    for (double v : {200.0, 300.0, 400.0})
      for (double a : {-17.0, -10.0, -4.0, 2.0, 9.0, 17.0}) {
        const double ratio = (400.0 / v) * (400.0 / v);
        const double scale = ratio * ratio;
        const double y = std::tanh((a + 0.3 * rep) / 8.0) + 1e-3 * v;
        data.add({a + 0.3 * rep, v}, y + sd * std::sqrt(scale) * noise(rng));
        scales.push_back(scale);
      }
  return data;
}

double parameter(const FitSummary& s, const std::string& name) {
  for (const auto& [key, value] : s.hyperparameters)
    if (key == name) return value;
  return std::nan("");
}

TEST(NoiseScales, TheRightScalesFitHeteroscedasticNoiseBetter) {
  SurrogateOptions options;
  options.nugget = NuggetMode::estimated;
  options.trend = TrendKind::linear;
  const double sd = 0.02;  // at the highest speed
  int better_likelihood = 0, better_noise = 0;
  const int trials = 5;
  for (unsigned seed = 1; seed <= trials; ++seed) {
    std::vector<double> scales;
    SampleSet plain = heteroscedastic_data(sd, seed, scales);
    SampleSet scaled = plain;
    scaled.set_noise_scales(scales);
    const KrigingBuilder builder(options);
    const Kriging without = builder.train_kriging(plain);
    const Kriging with = builder.train_kriging(scaled);
    if (with.summary().log_likelihood > without.summary().log_likelihood + 1.0) ++better_likelihood;
    // The noise variance at scale 1 (the highest speed): tau sigma2 against sd^2.
    const double error_with = std::abs(std::log(with.noise_variance() / (sd * sd)));
    const double error_without = std::abs(std::log(without.noise_variance() / (sd * sd)));
    if (error_with < error_without) ++better_noise;
    EXPECT_NEAR(with.noise_variance(),
                parameter(with.summary(), "nugget") * parameter(with.summary(), "sigma2"),
                1e-12 * with.noise_variance());
  }
  EXPECT_EQ(better_likelihood, trials);
  EXPECT_EQ(better_noise, trials);
}

TEST(NoiseScales, ScalesOfOneGiveTheNumbersOfNoScales) {
  for (NuggetMode nugget : {NuggetMode::estimated, NuggetMode::fixed, NuggetMode::automatic}) {
    SurrogateOptions options;
    options.nugget = nugget;
    options.nugget_value = 1e-3;
    options.trend = TrendKind::linear;
    std::vector<double> scales;
    const SampleSet plain = heteroscedastic_data(0.02, 3, scales);
    SampleSet ones = plain;
    ones.set_noise_scales(std::vector<double>(plain.size(), 1.0));
    const auto builder = make_builder(options);  // a selection for nugget automatic
    const auto kriging = [&](const SampleSet& data) {
      return dynamic_cast<const Kriging&>(*builder->train(data));
    };
    const Kriging a = kriging(plain), b = kriging(ones);
    const FitSummary sa = a.summary(), sb = b.summary();
    EXPECT_EQ(sa.model, sb.model);
    EXPECT_NEAR(sa.log_likelihood, sb.log_likelihood, 1e-12 * std::abs(sa.log_likelihood));
    ASSERT_EQ(sa.hyperparameters.size(), sb.hyperparameters.size());
    for (std::size_t k = 0; k < sa.hyperparameters.size(); ++k)
      EXPECT_NEAR(sa.hyperparameters[k].second, sb.hyperparameters[k].second,
                  1e-12 * std::abs(sa.hyperparameters[k].second))
          << sa.hyperparameters[k].first;
    EXPECT_NEAR(sa.loo_rmse, sb.loo_rmse, 1e-12 * sa.loo_rmse);
    EXPECT_NEAR(a.noise_variance(), b.noise_variance(), 1e-12 * a.noise_variance());
    for (const std::vector<double>& x : {std::vector<double>{4.75, 250.0}, {-12.0, 380.0}}) {
      const Prediction pa = a.predict(x), pb = b.predict(x);
      EXPECT_NEAR(pa.mean, pb.mean, 1e-12 * std::abs(pa.mean));
      EXPECT_NEAR(pa.variance, pb.variance, 1e-12 * pa.variance);
    }
    const std::vector<std::vector<double>> points{{4.75, 250.0}, {5.0, 260.0}};
    const std::vector<double> ca = a.posterior_covariance(points);
    const std::vector<double> cb = b.posterior_covariance(points);
    for (std::size_t k = 0; k < ca.size(); ++k) EXPECT_NEAR(ca[k], cb[k], 1e-12 * std::abs(ca[0]));
  }
}

TEST(NoiseScales, PosteriorCovarianceDiagonalIsThePredictiveVariance) {
  SurrogateOptions options;
  options.nugget = NuggetMode::estimated;
  options.trend = TrendKind::linear;
  std::vector<double> scales;
  SampleSet data = heteroscedastic_data(0.02, 4, scales);
  data.set_noise_scales(scales);
  const Kriging model = KrigingBuilder(options).train_kriging(data);
  const std::vector<std::vector<double>> points{{4.75, 250.0}, {-3.0, 210.0}};
  const std::vector<double> c = model.posterior_covariance(points);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double variance = model.predict(points[i]).variance;
    EXPECT_GT(variance, 0.0);
    EXPECT_NEAR(c[i * points.size() + i], variance, 1e-9 * variance);
  }
}

TEST(NoiseScales, SampleSetKeepsScalesConsistent) {
  SampleSet data(1);
  data.add({0.0}, 1.0);
  EXPECT_TRUE(data.noise_scales.empty());
  data.add({1.0}, 2.0, 4.0);  // the earlier sample gets 1
  EXPECT_EQ(data.noise_scales, (std::vector<double>{1.0, 4.0}));
  data.add({2.0}, 3.0);
  EXPECT_EQ(data.noise_scales, (std::vector<double>{1.0, 4.0, 1.0}));
  EXPECT_THROW(data.add({3.0}, 3.0, 0.0), Error);
  EXPECT_THROW(data.add({3.0}, 3.0, std::nan("")), Error);
  EXPECT_EQ(data.size(), 3u);  // a rejected sample is not added
  EXPECT_THROW(data.set_noise_scales({1.0, 2.0}), Error);
  EXPECT_THROW(data.set_noise_scales({1.0, -2.0, 1.0}), Error);
  EXPECT_THROW(data.set_noise_scales({1.0, INFINITY, 1.0}), Error);
  data.set_noise_scales({});
  EXPECT_TRUE(data.noise_scales.empty());
}

TEST(NoiseScales, KrigingRejectsScalesOfTheWrongSize) {
  SampleSet data(1);
  for (double a : {-17.0, -8.0, 0.0, 8.0, 17.0}) data.add({a}, std::sin(a / 5.0));
  data.noise_scales = {1.0, 2.0};  // set directly, bypassing the setter
  SurrogateOptions options;
  options.nugget = NuggetMode::estimated;
  EXPECT_THROW(KrigingBuilder(options).train_kriging(data), Error);
}

}  // namespace
}  // namespace pantopt::surrogate
