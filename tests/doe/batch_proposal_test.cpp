// propose_angles() on straight-line surrogates (D = -30 + 6x, root 5 deg, constant sd) where the
// criterion's maximum is the grid angle nearest the root, and on Kriging models for a batch.
#include "pantopt/doe/batch_proposal.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "support/analytic_surrogate.hpp"

namespace pantopt::doe {
namespace {

using test_support::AnalyticSurrogate;

DirectionModels lines(double variance) {
  DirectionModels models;
  models.models[index(Direction::downstream)] =
      std::make_unique<AnalyticSurrogate>(AnalyticSurrogate::line(10.0, 4.0, variance));
  models.models[index(Direction::upstream)] =
      std::make_unique<AnalyticSurrogate>(AnalyticSurrogate::line(40.0, -2.0, variance));
  return models;
}

// The i-th angle of the 2001-point criterion grid over -17..17 deg.
double grid_angle(int i) { return -17.0 + 34.0 * i / 2000; }

TEST(BatchProposal, TheEstimateComesFirstWhenNothingEvaluatedIsNearIt) {
  const auto models = lines(1.0);
  const ProposalSettings settings;  // one angle, tolerance 0.05 deg
  EXPECT_EQ(propose_angles(models, 5.0, {-17.0, 0.0, 17.0}, settings), (std::vector<double>{5.0}));
}

TEST(BatchProposal, AnEstimateAlreadyEvaluatedGivesTheCriterionMaximumAwayFromIt) {
  const auto models = lines(1.0);
  const ProposalSettings settings;
  // Evaluated at 5.0: the estimate 5.001 is within 0.2 tol (0.01 deg) of it, and so is the grid
  // angle 4.998; the largest criterion is then at 5.015 (|D| 0.09 N) rather than 4.981 (0.114 N).
  const auto next = propose_angles(models, 5.001, {5.0}, settings);
  ASSERT_EQ(next.size(), 1u);
  EXPECT_DOUBLE_EQ(next[0], grid_angle(1295));
  EXPECT_NEAR(next[0], 5.015, 1e-12);
}

TEST(BatchProposal, NothingIsProposedWhereTheSurrogatesAreCertain) {
  const auto models = lines(0.0);  // sd 0: the criterion vanishes everywhere
  const ProposalSettings settings;
  EXPECT_TRUE(propose_angles(models, 5.0, {5.0}, settings).empty());
}

TEST(BatchProposal, ABatchOfKrigingModelsHoldsDistinctSpacedAngles) {
  std::vector<Evaluation> evaluations;
  for (double a : {-17.0, -5.0, 5.0, 17.0})
    for (Direction d : kDirections) {
      Evaluation e;
      e.point = {a, d, 350.0};
      e.status = EvaluationStatus::ok;
      e.uplift_N = d == Direction::downstream ? 12.0 + 6.5 * a + 0.08 * a * a
                                              : 80.0 - 60.0 * std::tanh(a / 12.0);
      evaluations.push_back(e);
    }
  const auto models = fit_direction_models(evaluations, 350.0, {});
  ProposalSettings settings;
  settings.batch = 3;
  const std::vector<double> evaluated{-17.0, -5.0, 5.0, 17.0};
  const auto next = propose_angles(models, 4.0, evaluated, settings);
  ASSERT_EQ(next.size(), 3u);
  EXPECT_DOUBLE_EQ(next[0], 4.0);  // the estimate first
  std::vector<double> all = evaluated;
  for (double a : next) {
    EXPECT_GE(a, -17.0);
    EXPECT_LE(a, 17.0);
    for (double b : all) EXPECT_GE(std::abs(a - b), 0.2 * settings.tolerance_deg) << a << " " << b;
    all.push_back(a);
  }
  // Deterministic: asked again, the same angles.
  EXPECT_EQ(propose_angles(models, 4.0, evaluated, settings), next);
}

}  // namespace
}  // namespace pantopt::doe
