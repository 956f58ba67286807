#include "pantopt/doe/campaign_runner.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <sstream>

#include "pantopt/core/results_store.hpp"
#include "support/temp_dir.hpp"

namespace pantopt::doe {
namespace {

// An in-process evaluator from two formulas, counting its calls; angles in `failing_deg` fail.
class FormulaEvaluator : public Evaluator {
 public:
  using Curve = std::function<double(double)>;
  FormulaEvaluator(Curve down, Curve up, std::vector<double> failing_deg = {})
      : down_(std::move(down)), up_(std::move(up)), failing_(std::move(failing_deg)) {}
  std::string fingerprint() const override { return "formula:test"; }
  Evaluation evaluate(const DesignPoint& p, const EvaluationContext&) const override {
    ++calls;
    Evaluation e;
    e.point = p;
    for (double bad : failing_)
      if (std::abs(*p.angle_deg - bad) < 1e-9) {
        e.status = EvaluationStatus::failed;
        e.message = "solver diverged";
        return e;
      }
    e.status = EvaluationStatus::ok;
    e.uplift_N = p.direction == Direction::downstream ? down_(*p.angle_deg) : up_(*p.angle_deg);
    return e;
  }
  mutable std::atomic<int> calls{0};

 private:
  Curve down_, up_;
  std::vector<double> failing_;
};

// Shaped like the paper's curves: downstream rising and bending, upstream falling and flattening
// above about 10 deg. Their crossing, by bisection, is the answer to find.
double down_uplift(double a) { return 12.0 + 6.5 * a + 0.08 * a * a; }
double up_uplift(double a) { return 80.0 - 60.0 * std::tanh(a / 12.0); }

double true_root() {
  double lo = -17.0, hi = 17.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (down_uplift(mid) - up_uplift(mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

struct Fixture {
  test_support::TempDir dir;
  ResultsStore store{dir.file("campaign.db")};
  std::int64_t campaign = store.ensure_campaign("test", "", "");
};

CampaignResult run_campaign(Fixture& f, const Evaluator& evaluator, CampaignProblem problem,
                            int max_parallel = 1) {
  EvaluationLedger ledger(f.store, f.campaign, evaluator, LocalExecutor(max_parallel),
                          f.dir.file("work"), nullptr);
  return CampaignRunner(problem, ledger, std::getenv("PANTOPT_TEST_VERBOSE") ? &std::cout : nullptr)
      .run();
}

CampaignProblem open_window_problem() {
  CampaignProblem problem;
  problem.window = {0.0, 1000.0, false};
  return problem;
}

TEST(CampaignRunner, VerifiesTheEqualisationAngleWithFewEvaluations) {
  Fixture f;
  FormulaEvaluator evaluator(down_uplift, up_uplift);
  const auto result = run_campaign(f, evaluator, open_window_problem());
  ASSERT_TRUE(result.verified) << result.stop_reason;
  EXPECT_NEAR(result.optimum.angle_deg, true_root(), 0.05);
  EXPECT_LE(result.evaluations, 12);
  EXPECT_EQ(result.evaluations, evaluator.calls.load());
  // The reported angle was evaluated in both directions, and those values are reported.
  ASSERT_TRUE(result.evaluated_down_uplift_N && result.evaluated_up_uplift_N);
  EXPECT_DOUBLE_EQ(*result.evaluated_down_uplift_N, down_uplift(result.optimum.angle_deg));
  EXPECT_DOUBLE_EQ(*result.evaluated_up_uplift_N, up_uplift(result.optimum.angle_deg));
  EXPECT_LE(result.iterations.back().sd_deg, 0.05);
}

TEST(CampaignRunner, ResumingAFinishedCampaignEvaluatesNothingAgain) {
  Fixture f;
  FormulaEvaluator first(down_uplift, up_uplift);
  const auto a = run_campaign(f, first, open_window_problem());
  FormulaEvaluator second(down_uplift, up_uplift);
  const auto b = run_campaign(f, second, open_window_problem());
  EXPECT_EQ(second.calls.load(), 0);
  EXPECT_EQ(b.evaluations, a.evaluations);
  EXPECT_DOUBLE_EQ(b.optimum.angle_deg, a.optimum.angle_deg);
}

TEST(CampaignRunner, PendingRowsOfAKilledRunAreEvaluatedAgain) {
  Fixture f;
  Evaluation pending;
  pending.point = {0.0, Direction::upstream, 350.0};
  pending.status = EvaluationStatus::pending;
  f.store.record_evaluation(f.campaign, "formula:test", pending);
  FormulaEvaluator evaluator(down_uplift, up_uplift);
  const auto result = run_campaign(f, evaluator, open_window_problem());
  EXPECT_TRUE(result.verified);
  EvaluationFilter filter;
  filter.campaign_id = f.campaign;
  int pending_left = 0;
  for (const auto& s : f.store.evaluations(filter))
    pending_left += s.evaluation.status == EvaluationStatus::pending;
  EXPECT_EQ(pending_left, 0);
  EXPECT_EQ(static_cast<int>(f.store.evaluations(filter).size()), result.evaluations);
}

TEST(CampaignRunner, AHalfFinishedRefinementPairOfAKilledRunIsCompleted) {
  Fixture f;
  // A refinement angle (not in the design) finished downstream, still pending upstream.
  Evaluation done;
  done.point = {7.3, Direction::downstream, 350.0};
  done.status = EvaluationStatus::ok;
  done.uplift_N = down_uplift(7.3);
  f.store.record_evaluation(f.campaign, "formula:test", done);
  Evaluation pending;
  pending.point = {7.3, Direction::upstream, 350.0};
  pending.status = EvaluationStatus::pending;
  f.store.record_evaluation(f.campaign, "formula:test", pending);
  FormulaEvaluator evaluator(down_uplift, up_uplift);
  const auto result = run_campaign(f, evaluator, open_window_problem());
  EXPECT_TRUE(result.verified);
  const auto row = f.store.find_evaluation(f.campaign, "formula:test", pending.point);
  ASSERT_TRUE(row.has_value());
  EXPECT_EQ(row->evaluation.status, EvaluationStatus::ok);
  EXPECT_DOUBLE_EQ(*row->evaluation.uplift_N, up_uplift(7.3));
}

TEST(CampaignRunner, FailedEvaluationsAreListedAndTheOthersStillVerify) {
  Fixture f;
  FormulaEvaluator evaluator(down_uplift, up_uplift, {17.0});
  const auto result = run_campaign(f, evaluator, open_window_problem());
  EXPECT_TRUE(result.verified) << result.stop_reason;
  EXPECT_NEAR(result.optimum.angle_deg, true_root(), 0.05);
  ASSERT_EQ(result.failed.size(), 2u);  // 17 deg in both directions
  EXPECT_EQ(result.failed[0].message, "solver diverged");
}

TEST(CampaignRunner, ASpentBudgetIsSaidAsSuch) {
  Fixture f;
  FormulaEvaluator evaluator(down_uplift, up_uplift);
  auto problem = open_window_problem();
  problem.refine.max_evaluations = 7;  // the design (6) and not one more pair
  const auto result = run_campaign(f, evaluator, problem);
  EXPECT_FALSE(result.verified);
  EXPECT_NE(result.stop_reason.find("budget"), std::string::npos) << result.stop_reason;
  EXPECT_EQ(result.evaluations, 6);
}

TEST(CampaignRunner, BatchesProposeSeveralDistinctAngles) {
  Fixture f;
  FormulaEvaluator evaluator(down_uplift, up_uplift);
  auto problem = open_window_problem();
  problem.refine.batch = 2;
  const auto result = run_campaign(f, evaluator, problem, 2);
  ASSERT_TRUE(result.verified) << result.stop_reason;
  EXPECT_NEAR(result.optimum.angle_deg, true_root(), 0.05);
  // The first refinement step, with the zero still uncertain, evaluates two angles (4 evaluations).
  ASSERT_GE(result.iterations.size(), 2u);
  EXPECT_EQ(result.iterations[1].evaluations - result.iterations[0].evaluations, 4);
}

}  // namespace
}  // namespace pantopt::doe
