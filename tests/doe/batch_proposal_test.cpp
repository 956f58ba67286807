// propose_angles() on straight-line surrogates (D = -30 + 6x, root 5 deg, constant sd) where the
// criterion's maximum is the grid angle nearest the root, and on Kriging models for a batch;
// Kriging::conditioned_on, the believer step of a batch.
#include "pantopt/doe/batch_proposal.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "pantopt/core/error.hpp"
#include "pantopt/optimize/equalisation.hpp"
#include "pantopt/surrogate/kriging.hpp"
#include "support/analytic_surrogate.hpp"

namespace pantopt::doe {
namespace {

using test_support::AnalyticSurrogate;

DirectionModels lines(double variance) {
  DirectionModels models;
  models.models[index(Direction::downstream)] =
      std::make_shared<const AnalyticSurrogate>(AnalyticSurrogate::line(10.0, 4.0, variance));
  models.models[index(Direction::upstream)] =
      std::make_shared<const AnalyticSurrogate>(AnalyticSurrogate::line(40.0, -2.0, variance));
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

// Evaluations of a smooth pair whose mismatch has its zero near 5.86 deg.
std::vector<Evaluation> smooth_pair(const std::vector<double>& angles) {
  std::vector<Evaluation> evaluations;
  for (double a : angles)
    for (Direction d : kDirections) {
      Evaluation e;
      e.point = {a, d, 350.0};
      e.status = EvaluationStatus::ok;
      e.uplift_N = d == Direction::downstream ? 12.0 + 6.5 * a + 0.08 * a * a
                                              : 80.0 - 60.0 * std::tanh(a / 12.0);
      evaluations.push_back(e);
    }
  return evaluations;
}

// The root posterior of the models' mismatch at the estimate.
RootPosterior root_of(const DirectionModels& models, double estimate_deg) {
  const MismatchModel mismatch(models.model(Direction::downstream),
                               models.model(Direction::upstream), {});
  return root_posterior(mismatch, estimate_deg);
}

// Every angle of the batch near the root (kRootWindowSd root sd, at least as many tolerances),
// a tolerance from the others, 0.2 tolerance from the evaluated ones.
void expect_a_spaced_batch_near_the_root(const std::vector<double>& next,
                                         const std::vector<double>& evaluated, double estimate,
                                         double root_sd, double tol) {
  const double half_width = kRootWindowSd * std::max(root_sd, tol);
  for (std::size_t i = 0; i < next.size(); ++i) {
    EXPECT_LE(std::abs(next[i] - estimate), half_width + 1e-12) << next[i];
    for (double b : evaluated) EXPECT_GE(std::abs(next[i] - b), 0.2 * tol) << next[i] << " " << b;
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_GE(std::abs(next[i] - next[j]), tol) << next[i] << " " << next[j];
  }
}

// The batch of 3 from the estimate 4.0 deg, where the root is not pinned: 3 spaced angles near
// the root, the estimate first.
std::vector<double> expect_a_full_batch_of_three(const DirectionModels& models,
                                                 const std::vector<double>& evaluated,
                                                 const ProposalSettings& settings) {
  const RootPosterior root = root_of(models, 4.0);
  EXPECT_GT(root.sd_deg, 0.05);  // not pinned: a full batch
  const auto next = propose_angles(models, 4.0, evaluated, settings);
  EXPECT_EQ(next.size(), 3u);
  if (next.empty()) return next;
  EXPECT_DOUBLE_EQ(next[0], 4.0);  // the estimate first
  expect_a_spaced_batch_near_the_root(next, evaluated, 4.0, root.sd_deg, settings.tolerance_deg);
  return next;
}

// A batch size of 10000 (what max_parallel = 20000 would ask) does not spend the budget in one
// clustered batch: from the estimate at the surrogates' root, every angle is a tolerance from
// the others near the root, so the batch holds at most the window's width over the tolerance;
// it ends sooner when a believer model cannot take another point (a near repeat for a smooth
// model without a nugget) or the criterion vanishes.
TEST(BatchProposal, AHugeBatchSizeGivesABoundedSpacedBatchNearTheRoot) {
  const std::vector<double> evaluated{-17.0, -5.0, 5.0, 17.0};
  const auto models = fit_direction_models(smooth_pair(evaluated), 350.0, {});
  const auto& down = models.model(Direction::downstream);
  const auto& up = models.model(Direction::upstream);
  const double estimate = optimize::EqualisationSolver({}, down, up).run().angle_deg;
  ASSERT_NEAR(estimate, 5.86, 0.1);
  const RootPosterior root = root_of(models, estimate);
  ProposalSettings settings;
  settings.batch = 10000;
  const auto next = propose_angles(models, estimate, evaluated, settings);
  const double half_width = kRootWindowSd * std::max(root.sd_deg, settings.tolerance_deg);
  ASSERT_GE(next.size(), 2u);
  EXPECT_EQ(next[0], estimate);
  EXPECT_LE(next.size(), static_cast<std::size_t>(2.0 * half_width / settings.tolerance_deg) + 1);
  expect_a_spaced_batch_near_the_root(next, evaluated, estimate, root.sd_deg,
                                      settings.tolerance_deg);
}

TEST(BatchProposal, ABatchOfKrigingModelsHoldsSpacedAnglesNearTheRoot) {
  const std::vector<double> evaluated{-17.0, -5.0, 5.0, 17.0};
  const auto models = fit_direction_models(smooth_pair(evaluated), 350.0, {});
  ProposalSettings settings;
  settings.batch = 3;
  const auto next = expect_a_full_batch_of_three(models, evaluated, settings);
  ASSERT_EQ(next.size(), 3u);
  const RootPosterior root = root_of(models, 4.0);
  // Deterministic: asked again, the same angles.
  EXPECT_EQ(propose_angles(models, 4.0, evaluated, settings), next);
  // The believer models from a new factorisation are the same models: the same angles.
  settings.believer = BelieverUpdate::refactorise;
  EXPECT_EQ(propose_angles(models, 4.0, evaluated, settings), next);
  // With the hyperparameters searched again, other angles, but as spaced and as near.
  settings.believer = BelieverUpdate::refit;
  const auto refitted = propose_angles(models, 4.0, evaluated, settings);
  ASSERT_EQ(refitted.size(), 3u);
  expect_a_spaced_batch_near_the_root(refitted, evaluated, 4.0, root.sd_deg,
                                      settings.tolerance_deg);
}

// A believer pick of a model other than Kriging (least squares) is a new fit, by the builder that
// trained the models (DirectionModels::builder); models without a builder cannot be conditioned:
// the batch is the estimate alone.
TEST(BatchProposal, OtherModelsAreTrainedAgainByTheModelsBuilder) {
  const std::vector<double> evaluated{-17.0, -9.0, -3.0, 5.0, 11.0, 17.0};
  surrogate::SurrogateOptions options;
  options.kind = surrogate::ModelKind::quadratic;
  auto models = fit_direction_models(smooth_pair(evaluated), 350.0, options);
  ASSERT_NE(models.builder, nullptr);
  ProposalSettings settings;
  settings.batch = 3;
  const auto next = expect_a_full_batch_of_three(models, evaluated, settings);
  models.builder = nullptr;
  EXPECT_EQ(propose_angles(models, 4.0, evaluated, settings), (std::vector<double>{4.0}));
}

// The window near the root is kRootWindowSd root sd wide when the root sd (0.0625 deg here) is
// above the tolerance (0.05 deg): the second pick, 3.825 deg, lies 0.175 deg off the estimate,
// beyond 3 tolerances (0.15 deg) but within 3 root sd (0.1875 deg). Measured angles.
TEST(BatchProposal, TheWindowNearTheRootIsSetByTheRootSdWhenItExceedsTheTolerance) {
  const std::vector<double> evaluated{-17.0, -5.0, 5.0, 17.0};
  const auto models = fit_direction_models(smooth_pair(evaluated), 350.0, {});
  const MismatchModel mismatch(models.model(Direction::downstream),
                               models.model(Direction::upstream), {});
  EXPECT_NEAR(root_posterior(mismatch, 4.0).sd_deg, 0.0625, 0.0005);
  ProposalSettings settings;
  settings.batch = 3;
  const auto next = propose_angles(models, 4.0, evaluated, settings);
  ASSERT_EQ(next.size(), 3u);
  EXPECT_DOUBLE_EQ(next[0], 4.0);
  EXPECT_NEAR(next[1], 3.825, 1e-9);  // grid angles: -17 + 0.017 i
  EXPECT_NEAR(next[2], 3.876, 1e-9);
  EXPECT_GT(std::abs(next[1] - 4.0), kRootWindowSd * settings.tolerance_deg);
}

TEST(BatchProposal, ABatchOfModelsThatCannotBeConditionedIsTheEstimateAlone) {
  // Root sd sqrt(2 * 4) / 6 = 0.47 deg: not pinned, but lines cannot take a believed point.
  const auto models = lines(4.0);
  ProposalSettings settings;
  settings.batch = 4;
  EXPECT_EQ(propose_angles(models, 5.0, {-17.0, 0.0, 17.0}, settings), (std::vector<double>{5.0}));
}

TEST(BatchProposal, APinnedRootGivesTheEstimateAloneOrOneAngleNearIt) {
  // sd(D) = sqrt(2 * 0.01) N over |D'| = 6 N/deg: root sd 0.024 deg, within the tolerance.
  const auto models = lines(0.01);
  ProposalSettings settings;
  settings.batch = 4;
  EXPECT_EQ(propose_angles(models, 5.0, {-17.0, 0.0, 17.0}, settings), (std::vector<double>{5.0}));
  // The estimate evaluated already: one angle, near it (not the far-off maximum of a wide band).
  const auto next = propose_angles(models, 5.001, {-17.0, 0.0, 5.0, 17.0}, settings);
  ASSERT_EQ(next.size(), 1u);
  EXPECT_LE(std::abs(next[0] - 5.001), kRootWindowSd * settings.tolerance_deg);
  EXPECT_GE(std::abs(next[0] - 5.0), 0.2 * settings.tolerance_deg);
}

TEST(BatchProposal, APinnedKrigingRootProposesNothingFarOff) {
  // Evaluated close around the root: the Kriging root sd is far below the tolerance.
  const std::vector<double> evaluated{-17.0, 0.0, 3.0, 3.4, 3.7, 4.0, 17.0};
  const auto models = fit_direction_models(smooth_pair(evaluated), 350.0, {});
  const MismatchModel mismatch(models.model(Direction::downstream),
                               models.model(Direction::upstream), {});
  const double estimate = 3.55;
  ASSERT_LT(root_posterior(mismatch, estimate).sd_deg, 0.05);
  ProposalSettings settings;
  settings.batch = 4;
  EXPECT_EQ(propose_angles(models, estimate, evaluated, settings), (std::vector<double>{estimate}));
}

// Kriging on n samples of a 1-d function, with the given options (make_builder(): a selection
// for "auto").
surrogate::Kriging kriging_of(const std::vector<double>& x, surrogate::SurrogateOptions options) {
  surrogate::SampleSet data(1);
  for (double a : x) data.add({a}, 20.0 + 5.0 * a + 8.0 * std::sin(a / 3.0));
  const auto model = surrogate::make_builder(options)->train(data);
  return dynamic_cast<const surrogate::Kriging&>(*model);
}

TEST(KrigingConditioning, TheIncrementalUpdateEqualsAFullFactorisationWithHeldHyperparameters) {
  surrogate::SurrogateOptions options = surrogate::user_defaults();  // auto kernel and nugget
  options.trend = surrogate::TrendKind::linear;
  const auto model = kriging_of({-17.0, -9.0, 0.0, 6.0, 17.0}, options);
  surrogate::SampleSet extra(1);
  extra.add({3.0}, 41.0);  // not the believed means: the trend coefficients move too
  extra.add({-4.0}, 5.0);
  extra.add({12.5}, 70.0);
  const auto incremental = model.conditioned_on(extra);
  const auto refactorised = model.conditioned_on(extra, true);
  EXPECT_EQ(incremental.summary().samples, 8u);
  for (double a = -17.0; a <= 17.0; a += 0.7) {
    const auto p = incremental.predict({a});
    const auto q = refactorised.predict({a});
    EXPECT_NEAR(p.mean, q.mean, 1e-10) << a;
    EXPECT_NEAR(p.variance, q.variance, 1e-10) << a;
    EXPECT_NEAR(p.mean_gradient[0], q.mean_gradient[0], 1e-10) << a;
  }
  // Interpolating (the default data are noise-free): the new samples are matched.
  EXPECT_NEAR(incremental.predict({3.0}).mean, 41.0, 1e-6);
  EXPECT_NEAR(incremental.summary().log_likelihood, refactorised.summary().log_likelihood, 1e-8);
}

TEST(KrigingConditioning, BelievingItsOwnMeanKeepsTheMeanAndRemovesTheVarianceThere) {
  const auto model = kriging_of({-17.0, -9.0, 0.0, 6.0, 17.0}, {});  // Matern-5/2, no nugget
  surrogate::SampleSet extra(1);
  extra.add({3.0}, model.predict({3.0}).mean);
  const auto believed = model.conditioned_on(extra);
  EXPECT_LT(believed.predict({3.0}).variance, 1e-10 * model.predict({3.0}).variance);
  for (double a = -17.0; a <= 17.0; a += 0.5) {
    EXPECT_NEAR(believed.predict({a}).mean, model.predict({a}).mean, 1e-9) << a;
    EXPECT_LE(believed.predict({a}).variance, model.predict({a}).variance + 1e-12) << a;
  }
  // The hyperparameters are held: the same length-scale and process variance.
  EXPECT_EQ(believed.summary().hyperparameters, model.summary().hyperparameters);
}

TEST(KrigingConditioning, ARepeatedPointWithoutANuggetIsAnError) {
  const auto model = kriging_of({-17.0, -9.0, 0.0, 6.0, 17.0}, {});
  surrogate::SampleSet extra(1);
  extra.add({6.0}, 10.0);
  EXPECT_THROW(model.conditioned_on(extra), Error);
  surrogate::SampleSet wrong(2);
  wrong.add({1.0, 2.0}, 3.0);
  EXPECT_THROW(model.conditioned_on(wrong), Error);
}

}  // namespace
}  // namespace pantopt::doe
