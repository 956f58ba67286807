// Kriging's automatic nugget (SurrogateOptions nugget automatic): an estimated nugget is kept only
// when it raises the log-likelihood by more than kNoiseEvidenceLogLik (2) over the interpolating
// fit. Noisy data on both sides of that rule: the gains are measured by fitting each model alone.
#include <gtest/gtest.h>

#include <cmath>

#include "pantopt/surrogate/kriging.hpp"
#include "pantopt/surrogate/surrogate_options.hpp"

namespace pantopt::surrogate {
namespace {

// 10 angles over -17..17 deg of a smooth uplift-like curve with a deterministic noise of
// amplitude `noise_N`.
SampleSet noisy_curve(double noise_N) {
  SampleSet data(1);
  for (int i = 0; i < 10; ++i) {
    const double x = -17.0 + 34.0 * i / 9.0;
    data.add({x}, 20.0 + 6.0 * x + 8.0 * std::sin(x / 4.0) + noise_N * std::sin(7.3 * i * i));
  }
  return data;
}

double log_likelihood_with(const SampleSet& data, NuggetMode nugget) {
  SurrogateOptions options;
  options.nugget = nugget;
  Kriging model(options);
  model.fit(data);
  return model.summary().log_likelihood;
}

std::string automatic_model(const SampleSet& data) {
  SurrogateOptions options;
  options.nugget = NuggetMode::automatic;
  Kriging model(options);
  model.fit(data);
  return model.summary().model;
}

TEST(KrigingSelection, AnEstimatedNuggetMustRaiseTheLogLikelihoodByMoreThanTwo) {
  // Noise 0.7 N: the nugget gains 0.68 (-34.086 -> -33.406): not enough, interpolated.
  const SampleSet small = noisy_curve(0.7);
  const double small_gain = log_likelihood_with(small, NuggetMode::estimated) -
                            log_likelihood_with(small, NuggetMode::none);
  EXPECT_NEAR(small_gain, 0.68, 0.05);
  EXPECT_EQ(automatic_model(small), "kriging(matern52, constant trend)");
  // Noise 2 N: it gains 3.00 (-38.784 -> -35.780): kept.
  const SampleSet large = noisy_curve(2.0);
  const double large_gain = log_likelihood_with(large, NuggetMode::estimated) -
                            log_likelihood_with(large, NuggetMode::none);
  EXPECT_NEAR(large_gain, 3.00, 0.05);
  EXPECT_EQ(automatic_model(large), "kriging(matern52, constant trend, estimated nugget)");
}

}  // namespace
}  // namespace pantopt::surrogate
