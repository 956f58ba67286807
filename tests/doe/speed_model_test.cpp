// The speed model (doe/speed_model.hpp): the UpliftAtSpeed adapter scales mean, variance and angle
// gradient by q, q^2 and q exactly; one stored speed gives the v^2 scaling of the per-speed model
// (exactly the per-speed model at its own speed); two stored speeds give a model over (angle,
// speed) whose adapter gradient agrees with finite differences; the joint covariance of the uplift
// and the root-variance shrinkage that a campaign over speeds chooses its next pair by
// (doe/speed_proposal.hpp).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>

#include "pantopt/core/error.hpp"
#include "pantopt/doe/direction_models.hpp"
#include "pantopt/doe/speed_model.hpp"
#include "pantopt/doe/speed_proposal.hpp"
#include "support/analytic_surrogate.hpp"

namespace pantopt::doe {
namespace {

using test_support::AnalyticSurrogate;

// A surrogate of two inputs (angle, speed) given by formulas, recording its last input.
class PlaneSurrogate : public surrogate::Surrogate {
 public:
  surrogate::Prediction predict(const std::vector<double>& x) const override {
    last_input = x;
    const double a = x.at(0), v = x.at(1);
    return {1e-3 * a * a + 2e-5 * v, 1e-8 + 1e-10 * a * a, {2e-3 * a, 2e-5}, {2e-10 * a, 7.0}};
  }
  surrogate::FitSummary summary() const override { return {}; }
  mutable std::vector<double> last_input;
};

// Smooth per-direction coefficient curves C(angle, speed) in m^2 (a weak speed dependence, like a
// Reynolds effect), and evaluations U = q C at the given angles and speeds.
double coefficient_m2(Direction d, double angle_deg, double speed_kmh) {
  const double sign = d == Direction::downstream ? 1.0 : -1.0;
  return 8e-3 + sign * 4e-4 * std::tanh((angle_deg - 4.0) / 9.0) + 1e-8 * (speed_kmh - 340.0) +
         2e-6 * angle_deg;
}

std::vector<Evaluation> evaluations_at(const std::vector<double>& speeds_kmh) {
  std::vector<Evaluation> result;
  for (double v : speeds_kmh)
    for (Direction d : kDirections)
      for (double a : {-17.0, -10.0, -4.0, 0.0, 4.0, 8.0, 12.0, 17.0}) {
        Evaluation e;
        e.point = {a, d, v};
        e.status = EvaluationStatus::ok;
        e.uplift_N = dynamic_pressure_Pa(v, 1.225) * coefficient_m2(d, a, v);
        result.push_back(e);
      }
  return result;
}

surrogate::SurrogateOptions interpolating_kriging() {
  surrogate::SurrogateOptions options;  // Matern-5/2, no nugget
  return options;
}

TEST(SpeedModel, DynamicPressureTakesTheAirDensity) {
  EXPECT_NEAR(dynamic_pressure_Pa(360.0, 1.0), 0.5 * 100.0 * 100.0, 1e-9);  // 100 m/s
  EXPECT_NEAR(dynamic_pressure_Pa(350.0), 5789.45, 0.01);                   // ISA sea level
}

TEST(SpeedModel, AdapterScalesMeanVarianceAndAngleGradientExactly) {
  const auto c = std::make_shared<AnalyticSurrogate>([](double a) { return 0.008 + 1e-4 * a; },
                                                     [](double) { return 1e-4; }, 4e-8);
  const double q = 4253.5;
  const UpliftAtSpeed u(c, false, 300.0, q);
  const auto pc = c->predict({4.75});
  const auto pu = u.predict({4.75});
  EXPECT_EQ(pu.mean, q * pc.mean);
  EXPECT_EQ(pu.variance, q * q * pc.variance);
  ASSERT_EQ(pu.mean_gradient.size(), 1u);
  EXPECT_EQ(pu.mean_gradient[0], q * pc.mean_gradient[0]);
  ASSERT_EQ(pu.variance_gradient.size(), 1u);
  EXPECT_EQ(pu.variance_gradient[0], q * q * pc.variance_gradient[0]);
  EXPECT_EQ(c->last_input(), std::vector<double>{4.75});
  const UpliftAtSpeed copy = u;  // shares the coefficient model
  EXPECT_EQ(copy.predict({4.75}).mean, pu.mean);
  EXPECT_THROW(u.predict({4.75, 300.0}), Error);
}

TEST(SpeedModel, AdapterAsksATwoInputModelAtItsSpeedAndDropsTheSpeedGradient) {
  const auto c = std::make_shared<PlaneSurrogate>();
  const double q = dynamic_pressure_Pa(340.0, 1.225);
  const UpliftAtSpeed u(c, true, 340.0, q);
  const auto pu = u.predict({3.0});
  EXPECT_EQ(c->last_input, (std::vector<double>{3.0, 340.0}));
  EXPECT_EQ(pu.mean, q * (1e-3 * 9.0 + 2e-5 * 340.0));
  EXPECT_EQ(pu.mean_gradient, std::vector<double>{q * 6e-3});
  EXPECT_EQ(pu.variance_gradient, std::vector<double>{q * q * 6e-10});
}

TEST(SpeedModel, OneStoredSpeedScalesThePerSpeedModelByVSquared) {
  const auto evaluations = evaluations_at({350.0});
  SpeedModelSettings settings;
  settings.surrogate = interpolating_kriging();
  const SpeedModels models = fit_speed_models(evaluations, settings);
  EXPECT_EQ(models.kind(), SpeedModelKind::one_speed);
  EXPECT_EQ(models.stored_speeds_kmh(), std::vector<double>{350.0});
  EXPECT_FALSE(models.extrapolates(350.0));
  EXPECT_TRUE(models.extrapolates(300.0));
  ASSERT_EQ(models.assumptions().size(), 1u);
  EXPECT_NE(models.assumptions()[0].find("independent of speed"), std::string::npos);
  EXPECT_NE(models.assumptions()[0].find("350 km/h"), std::string::npos);

  const auto per_speed = fit_direction_models(evaluations, 350.0, settings.surrogate);
  const double ratio = (300.0 / 350.0) * (300.0 / 350.0);
  for (Direction d : kDirections) {
    SCOPED_TRACE(to_string(d));
    const auto at_350 = models.at_speed(d, 350.0);
    const auto at_300 = models.at_speed(d, 300.0);
    for (double a : {-13.0, 2.5, 4.75, 15.0}) {
      const auto p = per_speed.model(d).predict({a});
      EXPECT_EQ(at_350->predict({a}).mean, p.mean);  // exactly the per-speed model at 350
      EXPECT_EQ(at_350->predict({a}).variance, p.variance);
      const auto s = at_300->predict({a});
      EXPECT_NEAR(s.mean, ratio * p.mean, 1e-13 * std::abs(p.mean));
      EXPECT_NEAR(s.variance, ratio * ratio * p.variance, 1e-13 * p.variance + 1e-300);
      EXPECT_NEAR(s.mean_gradient[0], ratio * p.mean_gradient[0],
                  1e-13 * std::abs(p.mean_gradient[0]));
    }
    // The samples are the coefficients U / q(350).
    const auto& c = models.coefficient_samples(d);
    ASSERT_EQ(c.size(), 8u);
    EXPECT_NEAR(c.outputs[3], coefficient_m2(d, c.input(3, 0), 350.0), 1e-15);
  }
}

TEST(SpeedModel, TwoStoredSpeedsModelTheCoefficientOverAngleAndSpeed) {
  const auto evaluations = evaluations_at({300.0, 380.0});
  SpeedModelSettings settings;
  settings.surrogate = interpolating_kriging();
  const SpeedModels models = fit_speed_models(evaluations, settings);
  EXPECT_EQ(models.kind(), SpeedModelKind::angle_and_speed);
  EXPECT_EQ(models.stored_speeds_kmh(), (std::vector<double>{300.0, 380.0}));
  EXPECT_TRUE(models.assumptions().empty());
  EXPECT_FALSE(models.extrapolates(300.0));
  EXPECT_FALSE(models.extrapolates(340.0));
  EXPECT_FALSE(models.extrapolates(380.0));
  EXPECT_TRUE(models.extrapolates(420.0));
  EXPECT_TRUE(models.extrapolates(299.0));

  for (Direction d : kDirections) {
    SCOPED_TRACE(to_string(d));
    EXPECT_EQ(models.coefficient_samples(d).dim, 2u);
    EXPECT_EQ(models.coefficient_samples(d).size(), 16u);
    // Interpolating at a stored point: U back to 1e-6 relative.
    const double stored_N = dynamic_pressure_Pa(380.0, 1.225) * coefficient_m2(d, 8.0, 380.0);
    EXPECT_NEAR(models.at_speed(d, 380.0)->predict({8.0}).mean, stored_N, 1e-6 * stored_N);
    // Between the speeds: the truth to 0.1 % (smooth curves, linear trend in speed).
    const auto at_340 = models.at_speed(d, 340.0);
    const double truth_N = dynamic_pressure_Pa(340.0, 1.225) * coefficient_m2(d, 5.0, 340.0);
    EXPECT_NEAR(at_340->predict({5.0}).mean, truth_N, 1e-3 * truth_N);
    // The adapter's angle gradient against central differences of its mean.
    for (double a : {-9.0, 1.0, 4.75, 11.0}) {
      const double h = 1e-4;
      const double fd = (at_340->predict({a + h}).mean - at_340->predict({a - h}).mean) / (2.0 * h);
      const auto p = at_340->predict({a});
      EXPECT_NEAR(p.mean_gradient[0], fd, 1e-6 * std::abs(fd) + 1e-9) << a;
      const double fd_var =
          (at_340->predict({a + h}).variance - at_340->predict({a - h}).variance) / (2.0 * h);
      EXPECT_NEAR(p.variance_gradient[0], fd_var, 1e-4 * std::abs(fd_var) + 1e-9) << a;
    }
  }
}

// Replicates (two evaluations at one angle and speed, e.g. imported repeats) are one sample of the
// coefficient over (angle, speed): the mean of their U / q.
TEST(SpeedModel, ReplicatesAtTwoSpeedsAreOneCoefficientSampleAtTheirMean) {
  auto evaluations = evaluations_at({300.0, 380.0});
  const double q_Pa = dynamic_pressure_Pa(380.0, 1.225);
  const double stored_N = q_Pa * coefficient_m2(Direction::downstream, 8.0, 380.0);
  Evaluation repeat;
  repeat.point = {8.0, Direction::downstream, 380.0};
  repeat.status = EvaluationStatus::ok;
  repeat.uplift_N = stored_N + 2.0;  // the noise of a repeated run
  evaluations.push_back(repeat);
  SpeedModelSettings settings;
  settings.surrogate = interpolating_kriging();
  const SpeedModels models = fit_speed_models(evaluations, settings);
  const surrogate::SampleSet& samples = models.coefficient_samples(Direction::downstream);
  ASSERT_EQ(samples.size(), 16u);
  int found = 0;
  for (std::size_t i = 0; i < samples.size(); ++i)
    if (std::abs(samples.input(i, 0) - 8.0) < 1e-9 &&
        std::abs(samples.input(i, 1) - 380.0) < 1e-9) {
      ++found;
      EXPECT_NEAR(samples.outputs[i], (stored_N + 1.0) / q_Pa, 1e-12 * stored_N / q_Pa);
    }
  EXPECT_EQ(found, 1);
  EXPECT_EQ(models.coefficient_samples(Direction::upstream).size(), 16u);
}

// Evaluations at 200, 300 and 400 km/h, 9 angles each, with Gaussian noise of sd_N newtons at
// every speed (noise constant in N), and one repeat of each direction's 0 deg point at 300 km/h.
std::vector<Evaluation> force_noise_evaluations(double sd_N, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sd_N);
  std::vector<Evaluation> result;
  for (double v : {200.0, 300.0, 400.0})
    for (Direction d : kDirections)
      for (int k = 0; k <= 8; ++k) {
        Evaluation e;
        e.point = {-16.0 + 4.0 * k, d, v};
        e.status = EvaluationStatus::ok;
        e.uplift_N =
            dynamic_pressure_Pa(v, 1.225) * coefficient_m2(d, *e.point.angle_deg, v) + noise(rng);
        result.push_back(e);
        if (v == 300.0 && k == 4) {
          e.uplift_N = dynamic_pressure_Pa(v, 1.225) * coefficient_m2(d, 0.0, v) + noise(rng);
          result.push_back(e);
        }
      }
  return result;
}

SpeedModelSettings noisy_settings(SpeedNoise noise) {
  SpeedModelSettings settings;
  settings.surrogate.nugget = surrogate::NuggetMode::estimated;
  settings.noise = noise;
  return settings;
}

TEST(SpeedModel, ForceNoiseWeighsEachSampleByItsDynamicPressure) {
  const auto evaluations = force_noise_evaluations(0.3, 1);
  const SpeedModels models = fit_speed_models(evaluations, noisy_settings(SpeedNoise::force));
  ASSERT_EQ(models.kind(), SpeedModelKind::angle_and_speed);
  for (Direction d : kDirections) {
    SCOPED_TRACE(to_string(d));
    const auto& samples = models.coefficient_samples(d);
    ASSERT_EQ(samples.size(), 27u);  // the repeat is averaged into its point
    ASSERT_EQ(samples.noise_scales.size(), samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const double v = samples.input(i, 1);
      const double repeats = v == 300.0 && samples.input(i, 0) == 0.0 ? 2.0 : 1.0;
      EXPECT_NEAR(samples.noise_scales[i], std::pow(400.0 / v, 4) / repeats, 1e-12) << i;
    }
    // The noise in N is the same at every speed and near the 0.3 N put in.
    const double at_200 = models.at_speed(d, 200.0)->noise_variance();
    EXPECT_NEAR(models.at_speed(d, 400.0)->noise_variance(), at_200, 1e-9 * at_200);
    EXPECT_GT(std::sqrt(at_200), 0.15);
    EXPECT_LT(std::sqrt(at_200), 0.6);
  }
  ASSERT_EQ(models.assumptions().size(), 1u);
  EXPECT_NE(models.assumptions()[0].find("noise constant in N"), std::string::npos);
}

TEST(SpeedModel, CoefficientNoiseIsTheSameInTheCoefficientAtEverySpeed) {
  const auto evaluations = force_noise_evaluations(0.3, 2);
  const SpeedModels models = fit_speed_models(evaluations, noisy_settings(SpeedNoise::coefficient));
  for (Direction d : kDirections) {
    SCOPED_TRACE(to_string(d));
    const auto& samples = models.coefficient_samples(d);
    ASSERT_EQ(samples.noise_scales.size(), samples.size());  // the averaged repeat: 1/2
    for (std::size_t i = 0; i < samples.size(); ++i)
      EXPECT_EQ(samples.noise_scales[i],
                samples.input(i, 1) == 300.0 && samples.input(i, 0) == 0.0 ? 0.5 : 1.0);
    const double ratio =
        models.at_speed(d, 200.0)->noise_variance() / models.at_speed(d, 400.0)->noise_variance();
    EXPECT_NEAR(ratio, std::pow(200.0 / 400.0, 4), 1e-9);
  }
  ASSERT_EQ(models.assumptions().size(), 1u);
  EXPECT_NE(models.assumptions()[0].find("proportional to the dynamic pressure"),
            std::string::npos);
}

// Standardised errors (mean - truth) / sd of U at speed_kmh, RMS over the angles and directions.
double rms_standardised_error(const SpeedModels& models, double speed_kmh) {
  double sum = 0.0;
  int count = 0;
  for (Direction d : kDirections)
    for (double a : {-10.0, -2.0, 2.0, 6.0, 10.0}) {
      const double truth_N =
          dynamic_pressure_Pa(speed_kmh, 1.225) * coefficient_m2(d, a, speed_kmh);
      const auto p = models.at_speed(d, speed_kmh)->predict({a});
      sum += std::pow(p.mean - truth_N, 2) / p.variance;
      ++count;
    }
  return std::sqrt(sum / count);
}

// Noise constant in N, over 12 data sets: the force model's sds of U cover its errors at 200 and
// at 400 km/h alike (standardised errors of RMS near 1); the coefficient model, taking the
// 200 km/h evaluations to be as precise in C as the 400 km/h ones, reports sds too small at 200
// and too large at 400.
TEST(SpeedModel, ForceNoiseGivesCalibratedSdsAtLowAndHighSpeed) {
  std::array<std::array<double, 2>, 2> sum{};  // [force, coefficient][200, 400]
  for (unsigned seed = 10; seed < 22; ++seed) {
    const auto evaluations = force_noise_evaluations(0.5, seed);
    for (SpeedNoise noise : {SpeedNoise::force, SpeedNoise::coefficient}) {
      const SpeedModels models = fit_speed_models(evaluations, noisy_settings(noise));
      const std::size_t k = noise == SpeedNoise::force ? 0 : 1;
      sum[k][0] += std::pow(rms_standardised_error(models, 200.0), 2);
      sum[k][1] += std::pow(rms_standardised_error(models, 400.0), 2);
    }
  }
  const auto rms = [&](std::size_t k, std::size_t v) { return std::sqrt(sum[k][v] / 12.0); };
  std::printf(
      "RMS standardised error: force %.3f at 200, %.3f at 400 km/h; coefficient %.3f, %.3f\n",
      rms(0, 0), rms(0, 1), rms(1, 0), rms(1, 1));
  for (std::size_t v : {0u, 1u}) {
    EXPECT_GT(rms(0, v), 0.6) << v;
    EXPECT_LT(rms(0, v), 1.5) << v;
  }
  EXPECT_GT(rms(1, 0) / rms(1, 1), 1.5 * rms(0, 0) / rms(0, 1));
}

double hyperparameter(const surrogate::FitSummary& s, const std::string& name) {
  for (const auto& [key, value] : s.hyperparameters)
    if (key == name) return value;
  ADD_FAILURE() << "no " << name;
  return 0.0;
}

// One stored speed with noise: the noise stays the same in N at other speeds (force) or grows
// with q (coefficient); a summary's noise_variance is the adapter's, in N^2 at its speed.
TEST(SpeedModel, OneSpeedNoiseFollowsTheNoiseShape) {
  std::vector<Evaluation> at_300;
  for (const auto& e : force_noise_evaluations(0.3, 3))
    if (e.point.speed_kmh == 300.0) at_300.push_back(e);
  for (SpeedNoise noise : {SpeedNoise::force, SpeedNoise::coefficient}) {
    SCOPED_TRACE(to_string(noise));
    const SpeedModels models = fit_speed_models(at_300, noisy_settings(noise));
    ASSERT_EQ(models.kind(), SpeedModelKind::one_speed);
    ASSERT_EQ(models.assumptions().size(), 2u);  // the v^2 scaling and the noise's shape
    for (Direction d : kDirections) {
      const auto own = models.at_speed(d, 300.0);
      const auto twice = models.at_speed(d, 600.0);
      ASSERT_GT(own->noise_variance(), 0.0);
      EXPECT_NEAR(twice->noise_variance() / own->noise_variance(),
                  noise == SpeedNoise::force ? 1.0 : 16.0, 1e-12);
      EXPECT_DOUBLE_EQ(hyperparameter(twice->summary(), "noise_variance"), twice->noise_variance());
    }
  }
  // Over angle and speed: sigma2 in N^2 at the speed asked (q^2 apart).
  const SpeedModels two =
      fit_speed_models(force_noise_evaluations(0.3, 3), noisy_settings(SpeedNoise::force));
  const double ratio =
      std::pow(dynamic_pressure_Pa(400.0, 1.225) / dynamic_pressure_Pa(200.0, 1.225), 2);
  for (Direction d : kDirections)
    EXPECT_NEAR(hyperparameter(two.at_speed(d, 400.0)->summary(), "sigma2") /
                    hyperparameter(two.at_speed(d, 200.0)->summary(), "sigma2"),
                ratio, 1e-9 * ratio);
}

TEST(SpeedModel, NoiseFreeModelsMakeNoNoiseAssumption) {
  const SpeedModels models = fit_speed_models(evaluations_at({300.0, 380.0}), {});
  EXPECT_TRUE(models.assumptions().empty());
  for (Direction d : kDirections)
    EXPECT_TRUE(models.coefficient_samples(d).noise_scales.empty() ||
                models.at_speed(d, 340.0)->noise_variance() == 0.0);
}

// The upstream evaluations failed at 400 km/h: the stored speeds reach 400, but the upstream
// uplift there is extrapolated in speed, and so is every answer at 400.
TEST(SpeedModel, ASpeedOneDirectionWasNotEvaluatedAtIsExtrapolated) {
  auto evaluations = evaluations_at({250.0, 300.0});
  for (auto e : evaluations_at({400.0})) {
    if (e.point.direction == Direction::upstream) {
      e.status = EvaluationStatus::failed;
      e.uplift_N.reset();
    }
    evaluations.push_back(e);
  }
  SpeedModelSettings settings;
  settings.surrogate = interpolating_kriging();
  const SpeedModels models = fit_speed_models(evaluations, settings);
  EXPECT_EQ(models.stored_speeds_kmh(), (std::vector<double>{250.0, 300.0, 400.0}));
  EXPECT_EQ(models.evaluated_range_kmh(), (std::array<double, 2>{250.0, 300.0}));
  EXPECT_FALSE(models.extrapolates(250.0));
  EXPECT_FALSE(models.extrapolates(300.0));
  EXPECT_TRUE(models.extrapolates(350.0));
  EXPECT_TRUE(models.extrapolates(400.0));
}

TEST(SpeedModel, ADirectionAtOneSpeedOnlyIsAnErrorNamingTheSpeeds) {
  auto evaluations = evaluations_at({300.0});
  for (auto e : evaluations_at({380.0}))
    if (e.point.direction == Direction::downstream) evaluations.push_back(e);
  try {
    fit_speed_models(evaluations, SpeedModelSettings{});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("upstream evaluations are at one speed only"), std::string::npos)
        << message;
    EXPECT_NE(message.find("300, 380 km/h"), std::string::npos) << message;
  }
  EXPECT_THROW(fit_speed_models({}, SpeedModelSettings{}), Error);
}

// The joint covariance of the uplift: its diagonal is the adapters' variance at each point (N^2),
// symmetric, and correlated along speed at one angle; with one stored speed too (v^2 scaled).
TEST(SpeedModel, UpliftCovarianceHasTheAdaptersVariancesOnItsDiagonal) {
  const std::vector<std::array<double, 2>> points = {{2.0, 200.0}, {2.0, 400.0}, {5.0, 300.0}};
  std::vector<Evaluation> at_300;
  for (const auto& e : force_noise_evaluations(0.3, 4))
    if (e.point.speed_kmh == 300.0) at_300.push_back(e);
  for (const auto& evaluations : {force_noise_evaluations(0.3, 4), at_300}) {
    const SpeedModels models = fit_speed_models(evaluations, noisy_settings(SpeedNoise::force));
    SCOPED_TRACE(to_string(models.kind()));
    for (Direction d : kDirections) {
      const auto covariance = models.uplift_covariance(d, points);
      ASSERT_TRUE(covariance.has_value());
      ASSERT_EQ(covariance->size(), 9u);
      for (std::size_t i = 0; i < 3; ++i) {
        const double variance = models.at_speed(d, points[i][1])->predict({points[i][0]}).variance;
        EXPECT_NEAR((*covariance)[i * 3 + i], variance, 1e-9 * variance) << i;
        for (std::size_t j = 0; j < 3; ++j)
          EXPECT_NEAR((*covariance)[i * 3 + j], (*covariance)[j * 3 + i],
                      1e-12 * std::abs((*covariance)[i * 3 + j]));
      }
      EXPECT_GT((*covariance)[1], 0.0);
    }
  }
  SpeedModelSettings linear;
  linear.surrogate.kind = surrogate::ModelKind::linear;
  const SpeedModels least_squares = fit_speed_models(force_noise_evaluations(0.3, 4), linear);
  EXPECT_FALSE(least_squares.uplift_covariance(Direction::downstream, points).has_value());
  EXPECT_FALSE(root_variance_reductions(least_squares, {{2.0, 200.0, 1.0}}, {{2.0, 200.0}}));
  EXPECT_THROW(least_squares.uplift_covariance(Direction::upstream, {{2.0, 0.0}}), Error);
  // Least squares take the residuals as noise, weighed by its shape, and say so.
  ASSERT_EQ(least_squares.assumptions().size(), 1u);
  EXPECT_NE(least_squares.assumptions()[0].find("noise constant in N"), std::string::npos);
  EXPECT_EQ(least_squares.coefficient_samples(Direction::downstream).noise_scales.size(), 27u);
}

// Noise-free models: a pair at the target itself would pin it, removing its whole root variance
// var(D) / D'^2; a pair elsewhere removes less.
TEST(SpeedProposal, APairAtTheTargetOfNoiseFreeModelsRemovesItsWholeRootVariance) {
  const SpeedModels models = fit_speed_models(evaluations_at({250.0, 400.0}), {});
  const double angle = 3.0, speed = 320.0;
  const auto down = models.at_speed(Direction::downstream, speed);
  const auto up = models.at_speed(Direction::upstream, speed);
  const auto pd = down->predict({angle});
  const auto pu = up->predict({angle});
  const double slope = pd.mean_gradient[0] - pu.mean_gradient[0];
  const double root_variance = (pd.variance + pu.variance) / (slope * slope);
  ASSERT_GT(root_variance, 0.0);
  const auto gains =
      root_variance_reductions(models, {{angle, speed, slope}}, {{angle, speed}, {9.0, 400.0}});
  ASSERT_TRUE(gains.has_value());
  ASSERT_EQ(gains->size(), 2u);
  EXPECT_NEAR((*gains)[0], root_variance, 1e-6 * root_variance);
  EXPECT_LT((*gains)[1], 0.5 * root_variance);
  EXPECT_GE((*gains)[1], 0.0);
  // A flat target adds nothing.
  EXPECT_EQ(root_variance_reductions(models, {{angle, speed, 0.0}}, {{angle, speed}})->front(),
            0.0);
}

// With noise, a pair at c removes cov_d(t, c)^2 / (var_d(c) + noise_d(c)) of each direction's
// variance at t, the noise that of one evaluation at c's speed (the same in N at every speed
// here): the sum over directions and targets, each over its slope squared.
TEST(SpeedProposal, NoisyCandidatesShrinkTheRootVarianceByTheNoisyObservationFormula) {
  const SpeedModels models =
      fit_speed_models(force_noise_evaluations(0.5, 5), noisy_settings(SpeedNoise::force));
  const std::vector<RootTarget> targets = {{4.0, 200.0, 2.0}, {3.0, 350.0, -5.0}};
  const std::vector<AngleAtSpeed> candidates = {{4.0, 400.0}, {6.0, 300.0}, {4.0, 200.0}};
  const auto gains = root_variance_reductions(models, targets, candidates);
  ASSERT_TRUE(gains.has_value());
  ASSERT_EQ(gains->size(), 3u);
  std::vector<std::array<double, 2>> points;
  for (const auto& t : targets) points.push_back({t.angle_deg, t.speed_kmh});
  for (const auto& c : candidates) points.push_back({c.angle_deg, c.speed_kmh});
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    double expected = 0.0;
    for (Direction d : kDirections) {
      const auto covariance = *models.uplift_covariance(d, points);
      const double noise_N2 = models.at_speed(d, candidates[k].speed_kmh)->noise_variance();
      ASSERT_GT(noise_N2, 0.0);
      const std::size_t c = 2 + k;
      for (std::size_t t = 0; t < 2; ++t)
        expected += std::pow(covariance[t * 5 + c], 2) / (covariance[c * 5 + c] + noise_N2) /
                    std::pow(targets[t].slope_N_per_deg, 2);
    }
    EXPECT_NEAR((*gains)[k], expected, 1e-9 * expected) << k;
    EXPECT_GT((*gains)[k], 0.0) << k;
  }
}

}  // namespace
}  // namespace pantopt::doe
