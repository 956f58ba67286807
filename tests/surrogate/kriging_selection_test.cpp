// Kriging's model selection (KrigingSelection; kernel "auto", nugget automatic): an estimated
// nugget is kept only when it raises the log-likelihood by more than kNoiseEvidenceLogLik (2) over
// the interpolating fit, and so must a length-scale on its lower bound (a near-white-noise fit).
// Noisy data on both sides of the nugget rule: the gains are measured by fitting each model
// alone. The selection is the candidate the rule picks from single-candidate builders'
// fits, that fit exactly, with a warning listing every candidate.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "pantopt/surrogate/kriging.hpp"
#include "pantopt/surrogate/surrogate_options.hpp"
#include "support/sample_data.hpp"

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
  const Kriging model = KrigingBuilder(options).train_kriging(data);
  return model.summary().log_likelihood;
}

std::string automatic_model(const SampleSet& data) {
  SurrogateOptions options;
  options.nugget = NuggetMode::automatic;
  const Kriging model = KrigingSelection(options).train_kriging(data);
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

std::string format(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// True when a fit to `data` has a length-scale on its lower bound: within 1e-3 in log of 1 % of
// the input's range (the summary's length-scales are in the inputs' units).
bool on_lower_bound(const FitSummary& s, const SampleSet& data) {
  for (std::size_t k = 0; k < data.dim && k < s.hyperparameters.size(); ++k) {
    double lo = INFINITY, hi = -INFINITY;
    for (std::size_t j = 0; j < data.size(); ++j) {
      lo = std::min(lo, data.input(j, k));
      hi = std::max(hi, data.input(j, k));
    }
    if (s.hyperparameters[k].second < 0.01 * (hi - lo) * std::exp(1e-3)) return true;
  }
  return false;
}

// The rule, applied to the candidates' own fits to `data`: the highest log-likelihood, less
// kNoiseEvidenceLogLik for an estimated nugget and again for a length-scale on its lower bound,
// ties to the earlier candidate. Returns the index.
std::size_t chosen_by_the_rule(const std::vector<Kriging>& fits, const SampleSet& data) {
  std::size_t best = fits.size();
  double best_score = -INFINITY;
  for (std::size_t i = 0; i < fits.size(); ++i) {
    const FitSummary s = fits[i].summary();
    const bool with_nugget = s.model.find("estimated nugget") != std::string::npos;
    const double score = s.log_likelihood - (with_nugget ? kNoiseEvidenceLogLik : 0.0) -
                         (on_lower_bound(s, data) ? kNoiseEvidenceLogLik : 0.0);
    if (score > best_score) {
      best_score = score;
      best = i;
    }
  }
  return best;
}

// The selection of user_defaults() (both kernels, nugget none and estimated) on the data: the
// model of the candidate the rule picks, bit for bit, and the warning naming every candidate.
// Returns the chosen candidate's index.
std::size_t expect_selection_follows_the_rule(const SampleSet& data, TrendKind trend) {
  SurrogateOptions options = user_defaults();
  options.trend = trend;
  const KrigingSelection selection(options);
  std::vector<Kriging> fits;
  std::string tried;
  for (const KrigingBuilder& candidate : selection.candidates()) {
    fits.push_back(candidate.train_kriging(data));
    const FitSummary s = fits.back().summary();
    tried += (tried.empty() ? "" : ", ") + s.model + " " + format(s.log_likelihood) +
             (on_lower_bound(s, data) ? " (a length-scale on its lower bound)" : "");
  }
  const std::size_t best = chosen_by_the_rule(fits, data);
  EXPECT_LT(best, fits.size());
  if (best >= fits.size()) return best;
  const Kriging chosen = selection.train_kriging(data);
  const FitSummary s = chosen.summary(), expected = fits[best].summary();
  EXPECT_EQ(s.model, expected.model);
  EXPECT_EQ(s.log_likelihood, expected.log_likelihood);
  EXPECT_EQ(s.hyperparameters, expected.hyperparameters);
  EXPECT_EQ(s.standardized_loo_residuals, expected.standardized_loo_residuals);
  std::vector<std::string> warnings = expected.warnings;
  warnings.push_back("kriging: chose " + expected.model + " by log-likelihood (" + tried + ")");
  EXPECT_EQ(s.warnings, warnings);
  for (double x : {-16.0, -4.4, 0.0, 3.7, 12.5}) {
    std::vector<double> p{x};
    if (data.dim == 2) p.push_back(300.0 + 5.0 * x);
    EXPECT_EQ(chosen.predict(p).mean, fits[best].predict(p).mean) << x;
    EXPECT_EQ(chosen.predict(p).variance, fits[best].predict(p).variance) << x;
  }
  EXPECT_EQ(chosen.noise_variance(), fits[best].noise_variance());
  // make_builder() gives the same selection.
  EXPECT_EQ(make_builder(options)->train(data)->predict(std::vector<double>(data.dim, 1.0)).mean,
            chosen.predict(std::vector<double>(data.dim, 1.0)).mean);
  return best;
}

TEST(KrigingSelection, PicksTheCandidateOfTheRuleOnNoiseFreeData) {
  // Noise-free: an interpolating candidate (index 0 or 2) wins.
  const std::size_t one =
      expect_selection_follows_the_rule(test_support::sample_1d(8), TrendKind::constant);
  EXPECT_TRUE(one == 0 || one == 2) << one;
  const std::size_t two = expect_selection_follows_the_rule(
      test_support::sample_2d(16, test_support::wavy_2d), TrendKind::linear);
  EXPECT_TRUE(two == 0 || two == 2) << two;
}

TEST(KrigingSelection, PicksTheCandidateOfTheRuleOnNoisyData) {
  // Noise 0.7 N: the nugget's gain (0.68) is below the penalty: interpolated.
  const std::size_t small =
      expect_selection_follows_the_rule(noisy_curve(0.7), TrendKind::constant);
  EXPECT_TRUE(small == 0 || small == 2) << small;
  // Noise 2 N: an estimated nugget (index 1 or 3) wins.
  const std::size_t large =
      expect_selection_follows_the_rule(noisy_curve(2.0), TrendKind::constant);
  EXPECT_TRUE(large == 1 || large == 3) << large;
  SampleSet noisy_2d = test_support::sample_2d(20, test_support::wavy_2d);
  for (std::size_t i = 0; i < noisy_2d.size(); ++i)
    noisy_2d.outputs[i] += 1.5 * std::sin(7.0 * i * i);
  expect_selection_follows_the_rule(noisy_2d, TrendKind::constant);
}

// A tie goes to the earlier candidate: no nugget and a nugget fixed at 0 are the same fit under
// two names (the same log-likelihood, bit for bit), so the order decides.
TEST(KrigingSelection, ATieGoesToTheEarlierCandidate) {
  SurrogateOptions none, zero;
  zero.nugget = NuggetMode::fixed;
  zero.nugget_value = 0.0;
  const SampleSet data = test_support::sample_1d(7);
  const KrigingBuilder a(none), b(zero);
  ASSERT_EQ(a.train_kriging(data).summary().log_likelihood,
            b.train_kriging(data).summary().log_likelihood);
  EXPECT_EQ(KrigingSelection({a, b}).train_kriging(data).summary().model,
            "kriging(matern52, constant trend)");
  EXPECT_EQ(KrigingSelection({b, a}).train_kriging(data).summary().model,
            "kriging(matern52, constant trend, fixed nugget)");
  const std::string warning =
      KrigingSelection({a, b}).train_kriging(data).summary().warnings.back();
  EXPECT_EQ(warning.find("kriging: chose kriging(matern52, constant trend) by log-likelihood ("),
            0u)
      << warning;
}

// The downstream uplifts of a noisy campaign over 200, 300 and 400 km/h (noise sd 1 N) after 42
// evaluations, as its model over angle and speed fits them: C = U / q, noise constant in N (scale
// (400 / v)^4 relative to 400 km/h), linear trend. There Matern-5/2 with a nugget found its angle
// length-scale on the lower bound (0.34 deg, 1 % of the 34 deg range) with a log-likelihood 0.01
// above the smooth Gaussian fit's, and the campaign verified 200 km/h 0.24 deg off at a root sd
// of 0.036 deg from that model's slope (about 4 times the true one). The four candidates'
// log-likelihoods there: Matern 114.19, with a nugget 130.32; Gaussian 78.09, with a nugget
// 130.31 (the 0.011 lead depends on the searches' random starts, std::uniform_real_distribution
// of libstdc++).
SampleSet noisy_speed_campaign() {
  std::ifstream in(std::string(PANTOPT_DATA_DIR) + "/bench/noisy-speeds-downstream.csv");
  EXPECT_TRUE(in.good());
  std::string line;
  std::getline(in, line);  // angle_deg,speed_kmh,uplift_N
  SampleSet data(2);
  std::vector<double> scales;
  while (std::getline(in, line)) {
    double angle_deg = 0.0, speed_kmh = 0.0, uplift_N = 0.0;
    char first = ' ', second = ' ';
    EXPECT_TRUE(std::istringstream(line) >> angle_deg >> first >> speed_kmh >> second >> uplift_N)
        << line;
    EXPECT_EQ(std::string() + first + second, ",,") << line;
    // As the model over speed makes them (up to rounding): q = rho v^2 / 2 at 1.225 kg/m^3, the
    // noise scale (q(400) / q(v))^2.
    const double speed_m_s = speed_kmh / 3.6;
    data.add({angle_deg, speed_kmh}, uplift_N / (0.5 * 1.225 * speed_m_s * speed_m_s));
    const double ratio2 = (400.0 / speed_kmh) * (400.0 / speed_kmh);
    scales.push_back(ratio2 * ratio2);
  }
  data.set_noise_scales(scales);
  return data;
}

TEST(KrigingSelection, ALengthScaleOnItsLowerBoundMustRaiseTheLogLikelihoodByMoreThanTwo) {
  const SampleSet data = noisy_speed_campaign();
  ASSERT_EQ(data.size(), 21u);
  SurrogateOptions options = user_defaults();  // kernel auto, nugget auto: the campaigns'
  options.trend = TrendKind::linear;
  auto alone = [&](KernelKind kernel) {
    SurrogateOptions one = options;
    one.choose_kernel = false;
    one.kernel = kernel;
    one.nugget = NuggetMode::estimated;
    return KrigingBuilder(one).train_kriging(data).summary();
  };
  const FitSummary matern = alone(KernelKind::matern52);
  const FitSummary gaussian = alone(KernelKind::gaussian);
  EXPECT_LT(matern.hyperparameters[0].second, 0.34 * std::exp(1e-3));  // length_scale[x1], deg
  EXPECT_GT(gaussian.hyperparameters[0].second, 3.4);                  // measured 6.6 deg
  const double lead = matern.log_likelihood - gaussian.log_likelihood;
  EXPECT_GT(lead, 0.0);  // measured 0.011: the likelier, by far less than 2
  EXPECT_LT(lead, 2.0);
  const Kriging chosen = KrigingSelection(options).train_kriging(data);
  EXPECT_EQ(chosen.summary().model, "kriging(gaussian, linear trend, estimated nugget)");
  EXPECT_EQ(expect_selection_follows_the_rule(data, TrendKind::linear), 3u);
}

}  // namespace
}  // namespace pantopt::surrogate
