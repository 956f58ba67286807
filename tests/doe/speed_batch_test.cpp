// detail::choose_speeds(), rule by rule, on models over (angle, speed) fitted to smooth
// coefficient curves evaluated at 200 and 400 km/h; the options (estimates, sds, proposals) are
// set by hand, so each rule is seen apart from the runner.
#include "pantopt/doe/detail/speed_batch.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "pantopt/doe/speed_proposal.hpp"

namespace pantopt::doe::detail {
namespace {

// Per-direction coefficients C(angle, speed) in m^2 with a root near 4 deg and a weak speed
// dependence; evaluations U = q C at five angles at each speed.
std::vector<Evaluation> evaluations_at(const std::vector<double>& speeds_kmh) {
  std::vector<Evaluation> result;
  for (double v : speeds_kmh)
    for (Direction d : kDirections)
      for (double a : {-17.0, -8.0, 0.0, 8.0, 17.0}) {
        const double sign = d == Direction::downstream ? 1.0 : -1.0;
        Evaluation e;
        e.point = {a, d, v};
        e.status = EvaluationStatus::ok;
        e.uplift_N = dynamic_pressure_Pa(v, 1.225) *
                     (8e-3 + sign * 4e-4 * std::tanh((a - 4.0) / 9.0) + 1e-8 * (v - 340.0));
        result.push_back(e);
      }
  return result;
}

const SpeedModels& kriging_models() {
  static const SpeedModels models = fit_speed_models(evaluations_at({200.0, 400.0}), {});
  return models;
}

// An open speed with its own proposal at angle_deg; root sd 0.2 deg against 0.05 accepted.
SpeedOption open_at(double speed_kmh, double angle_deg, double root_sd_deg = 0.2) {
  SpeedOption o;
  o.speed_kmh = speed_kmh;
  o.estimate_deg = 4.0;
  o.root_sd_deg = root_sd_deg;
  o.accepted_sd_deg = 0.05;
  o.slope_N_per_deg = 2.0;
  o.proposal_deg = angle_deg;
  o.open = true;
  return o;
}

TEST(SpeedBatch, PinnedAndInfeasibleOpenSpeedsGoFirstTheLeastCertainFirst) {
  std::vector<SpeedOption> options = {open_at(200.0, 4.1), open_at(300.0, 4.0, 0.04),
                                      open_at(400.0, 3.9, 0.01)};
  // 300 (0.04) and 400 (0.01) are pinned; 200 is not.
  EXPECT_EQ(choose_speeds(options, kriging_models(), 2), (std::vector<std::size_t>{1, 2}));
  EXPECT_EQ(choose_speeds(options, kriging_models(), 1), (std::vector<std::size_t>{1}));
  // A speed with no angle inside the window counts as pinned, whatever its sd.
  options[0].feasible = false;
  options[0].root_sd_deg = 0.02;
  const auto chosen = choose_speeds(options, kriging_models(), 3);
  EXPECT_EQ(chosen, (std::vector<std::size_t>{1, 0, 2}));
}

TEST(SpeedBatch, TheProposalsThatShrinkTheOpenRootsMostFollowVerifiedSpeedsIncluded) {
  // 300 km/h is open and loose; 200 and 400 are verified but propose too.
  std::vector<SpeedOption> options = {open_at(200.0, 4.0), open_at(300.0, 12.0),
                                      open_at(400.0, 4.0)};
  options[0].open = false;
  options[2].open = false;
  const SpeedModels& models = kriging_models();
  // The gains as the rule computes them: targets at 300 and midway at 250 and 350.
  std::vector<RootTarget> targets = {{4.0, 300.0, 2.0}};
  for (double v : {250.0, 350.0}) {
    const auto pd = models.at_speed(Direction::downstream, v)->predict({4.0});
    const auto pu = models.at_speed(Direction::upstream, v)->predict({4.0});
    targets.push_back({4.0, v, pd.mean_gradient[0] - pu.mean_gradient[0]});
  }
  const auto gains =
      root_variance_reductions(models, targets, {{4.0, 200.0}, {12.0, 300.0}, {4.0, 400.0}});
  ASSERT_TRUE(gains.has_value());
  std::vector<std::size_t> expected = {0, 1, 2};
  std::stable_sort(expected.begin(), expected.end(),
                   [&](std::size_t a, std::size_t b) { return (*gains)[a] > (*gains)[b]; });
  // The open speed's own proposal, far from its root, is not the best: a verified speed's is.
  ASSERT_NE(expected.front(), 1u);
  const auto chosen = choose_speeds(options, models, 2);
  EXPECT_EQ(chosen, (std::vector<std::size_t>{expected[0], expected[1]}));
  EXPECT_EQ(choose_speeds(options, models, 3), expected);
}

TEST(SpeedBatch, WithoutAJointCovarianceTheOpenSpeedsProposeTheLeastCertainFirst) {
  SpeedModelSettings linear;
  linear.surrogate.kind = surrogate::ModelKind::linear;
  const SpeedModels least_squares = fit_speed_models(evaluations_at({200.0, 400.0}), linear);
  std::vector<SpeedOption> options = {open_at(200.0, 4.1, 0.1), open_at(300.0, 4.0, 0.3),
                                      open_at(400.0, 3.9, 0.2)};
  options[0].open = false;  // verified: proposes but is not taken without gains
  EXPECT_EQ(choose_speeds(options, least_squares, 3), (std::vector<std::size_t>{1, 2}));
  // A speed with nothing left to propose is never chosen.
  options[1].proposal_deg.reset();
  EXPECT_EQ(choose_speeds(options, least_squares, 3), (std::vector<std::size_t>{2}));
}

// The roots midway between an open speed and its neighbours count too, at the mean of the two
// estimates: with 300 km/h open at 4 deg and its verified neighbours at 0 (200 km/h) and -10 deg
// (400 km/h), the proposal at 200 km/h locates the three roots best, while 300 km/h's own
// proposal would win on its root alone, or with the midway roots taken at the wrong angles.
TEST(SpeedBatch, TheRootsMidwayToTheNeighboursCountAtTheMeanOfTheirEstimates) {
  std::vector<SpeedOption> options = {open_at(200.0, 0.0), open_at(300.0, 9.0),
                                      open_at(400.0, -12.0)};
  options[0].open = false;
  options[0].estimate_deg = 0.0;
  options[2].open = false;
  options[2].estimate_deg = -10.0;
  const SpeedModels& models = kriging_models();
  const auto slope = [&](double angle_deg, double speed_kmh) {
    const auto pd = models.at_speed(Direction::downstream, speed_kmh)->predict({angle_deg});
    const auto pu = models.at_speed(Direction::upstream, speed_kmh)->predict({angle_deg});
    return pd.mean_gradient[0] - pu.mean_gradient[0];
  };
  options[1].slope_N_per_deg = slope(4.0, 300.0);
  const std::vector<AngleAtSpeed> candidates = {{0.0, 200.0}, {9.0, 300.0}, {-12.0, 400.0}};
  const auto best = [&](const std::vector<RootTarget>& targets) {
    const auto gains = *root_variance_reductions(models, targets, candidates);
    return static_cast<std::size_t>(std::max_element(gains.begin(), gains.end()) - gains.begin());
  };
  const RootTarget own = {4.0, 300.0, options[1].slope_N_per_deg};
  ASSERT_EQ(best({own}), 1u);
  ASSERT_EQ(best({own, {0.0, 250.0, slope(0.0, 250.0)}, {4.0, 350.0, slope(4.0, 350.0)}}), 1u);
  ASSERT_EQ(best({own, {2.0, 250.0, slope(2.0, 250.0)}, {-3.0, 350.0, slope(-3.0, 350.0)}}), 0u);
  EXPECT_EQ(choose_speeds(options, models, 1), (std::vector<std::size_t>{0}));
}

}  // namespace
}  // namespace pantopt::doe::detail
