#include "pantopt/doe/campaign_runner.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <sstream>

#include "pantopt/core/local_executor.hpp"
#include "pantopt/core/number_text.hpp"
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

// With PANTOPT_TEST_VERBOSE set, the estimates and evaluations on stdout.
class VerboseObserver : public CampaignObserver {
 public:
  void on_iteration(int iteration, double, const optimize::Optimum& estimate,
                    int evaluations) override {
    std::cout << "iteration " << iteration << ": estimate " << estimate.angle_deg << " deg, sd "
              << estimate.root_sd_deg << " deg, " << evaluations << " evaluations\n";
  }
  void on_evaluation_finished(int done, int total, const Evaluation& e) override {
    std::cout << "  [" << done << "/" << total << "] " << e.point.describe() << "\n";
  }
};

CampaignResult run_campaign(Fixture& f, const Evaluator& evaluator, CampaignProblem problem,
                            int max_parallel = 1, CampaignObserver* observer = nullptr) {
  VerboseObserver verbose;
  if (!observer && std::getenv("PANTOPT_TEST_VERBOSE")) observer = &verbose;
  LocalExecutor executor(max_parallel);
  EvaluationLedger ledger(f.store, f.campaign, evaluator, executor, f.dir.file("work"), observer);
  return CampaignRunner(problem, ledger, observer).run();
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

TEST(CampaignRunner, ARangeThatMissesTheRootIsNotVerifiedAtItsEnd) {
  // The angle range cut to [-17, 3] deg: the curves cross near 5 deg, outside it. At 3 deg the
  // evaluated mismatch is about 34 N: the campaign must not report 3 deg as verified.
  Fixture f;
  FormulaEvaluator evaluator(down_uplift, up_uplift);
  auto problem = open_window_problem();
  problem.angle_max_deg = 3.0;
  problem.initial_angles_deg = {-17.0, -7.0, 3.0};
  problem.refine.max_evaluations = 16;
  ASSERT_GT(true_root(), 3.5);
  const auto result = run_campaign(f, evaluator, problem);
  EXPECT_FALSE(result.verified) << result.optimum.angle_deg << " deg: " << result.stop_reason;
  EXPECT_NE(result.stop, StopReason::verified) << result.stop_reason;
}

// The design's angles all leave the window (the downstream contact force is below 110 N there),
// while angles beyond the design keep both inside it: the campaign must look there, not verify the
// design's least-violating angle as the answer.
TEST(CampaignRunner, ADesignThatMissesTheFeasibleBandIsNotVerifiedInfeasible) {
  Fixture f;
  FormulaEvaluator evaluator(down_uplift, up_uplift);
  CampaignProblem problem;  // 80 N static, window 110-180 N
  problem.initial_angles_deg = {-17.0, -10.0, -3.0};
  for (double a : problem.initial_angles_deg)
    ASSERT_LT(problem.static_uplift_N + down_uplift(a), problem.window.min_N) << a;
  const auto result = run_campaign(f, evaluator, problem);
  ASSERT_TRUE(result.verified) << result.stop_reason;
  EXPECT_TRUE(result.optimum.feasible) << result.stop_reason;
  EXPECT_NEAR(result.optimum.angle_deg, true_root(), 0.05);

  // No angle keeps both inside 200-300 N (the upstream force is below 200 N beyond -13 deg, the
  // downstream one far below it there): that is still verified as infeasible.
  Fixture g;
  problem.window = {200.0, 300.0, false};
  const auto infeasible = run_campaign(g, evaluator, problem);
  EXPECT_TRUE(infeasible.verified) << infeasible.stop_reason;
  EXPECT_FALSE(infeasible.optimum.feasible);
  EXPECT_LE(infeasible.evaluations, 16);
}

// The same design with no budget beyond it: the stop says that the infeasibility is not shown,
// and names the unexplored angle that might meet the window.
TEST(CampaignRunner, ABudgetSpentWhileExploringSaysTheInfeasibilityIsNotShown) {
  Fixture f;
  FormulaEvaluator evaluator(down_uplift, up_uplift);
  CampaignProblem problem;  // 80 N static, window 110-180 N
  problem.initial_angles_deg = {-17.0, -10.0, -3.0};
  problem.refine.max_evaluations = 6;
  const auto result = run_campaign(f, evaluator, problem);
  EXPECT_FALSE(result.verified);
  EXPECT_EQ(result.stop, StopReason::budget_spent);
  EXPECT_NE(result.stop_reason.find("spent before the optimum was verified; no evaluated angle "
                                    "keeps the contact force in its window, but the unexplored "
                                    "angle "),
            std::string::npos)
      << result.stop_reason;
  EXPECT_NE(result.stop_reason.find(" deg might (the infeasibility is not shown)"),
            std::string::npos)
      << result.stop_reason;
}

// Noisy evaluations everywhere about 1 N short of the window, a little more than the slack the
// least-violation rule accepts (2 noise sd of the mismatch): the campaign verifies it infeasible
// instead of exploring the noise's unexplored stretches for ever.
TEST(CampaignRunner, ANoisyMarginalViolationIsVerifiedInfeasibleWithinTheBudget) {
  Fixture f;
  const auto noisy = [](double level) {
    return [level](double a) { return level + 0.3 * std::sin(1234.567 * a + level); };
  };
  FormulaEvaluator evaluator(noisy(69.0), noisy(68.9));
  CampaignProblem problem;  // 80 N static: contact forces about 149.0 and 148.9 N
  problem.window = {150.0, 180.0, false};
  const auto result = run_campaign(f, evaluator, problem);
  EXPECT_TRUE(result.verified) << result.stop_reason;
  EXPECT_FALSE(result.optimum.feasible);
  EXPECT_LE(result.evaluations, 16) << result.stop_reason;
}

TEST(CampaignRunner, ASpentBudgetIsSaidAsSuch) {
  Fixture f;
  FormulaEvaluator evaluator(down_uplift, up_uplift);
  auto problem = open_window_problem();
  problem.refine.max_evaluations = 7;  // the design (6) and not one more pair
  const auto result = run_campaign(f, evaluator, problem);
  EXPECT_FALSE(result.verified);
  EXPECT_EQ(result.stop, StopReason::budget_spent) << result.stop_reason;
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

TEST(CampaignRunner, AVerifiedStopSaysSoAsCodeAndSentence) {
  Fixture f;
  FormulaEvaluator evaluator(down_uplift, up_uplift);
  const auto result = run_campaign(f, evaluator, open_window_problem());
  ASSERT_EQ(result.stop, StopReason::verified) << result.stop_reason;
  EXPECT_EQ(result.stop_reason,
            "verified: evaluated at " + std::to_string(result.optimum.angle_deg) + " deg");
  // The verified optimum keeps the estimate's solve status.
  EXPECT_EQ(result.optimum.solve_status, optimize::SolveStatus::solved);
}

// Records the events in order, one letter each: d(esign) i(teration) p(roposal) s(tarted)
// f(inished) c(ampaign finished).
class RecordingObserver : public CampaignObserver {
 public:
  void on_design(const CampaignProblem& problem) override {
    events += 'd';
    design_angles = problem.initial_angles_deg.size();
  }
  void on_iteration(int iteration, double, const optimize::Optimum& estimate, int) override {
    events += 'i';
    iterations.push_back(iteration);
    estimates.push_back(estimate.angle_deg);
  }
  void on_proposal(double, const std::vector<double>& angles) override {
    events += 'p';
    proposed.push_back(angles);
  }
  void on_evaluation_started(const DesignPoint&, const std::string& job_id) override {
    events += 's';
    job_ids.push_back(job_id);
  }
  void on_evaluation_finished(int done, int total, const Evaluation& e) override {
    events += 'f';
    EXPECT_LE(done, total);
    EXPECT_TRUE(e.ok());
  }
  void on_campaign_finished(const CampaignResult& result) override {
    events += 'c';
    finished_evaluations = result.evaluations;
  }
  std::string events;
  std::size_t design_angles = 0;
  std::vector<int> iterations;
  std::vector<double> estimates;
  std::vector<std::vector<double>> proposed;
  std::vector<std::string> job_ids;
  int finished_evaluations = -1;
};

TEST(CampaignRunner, TheObserverHearsEveryStepInOrder) {
  Fixture f;
  FormulaEvaluator evaluator(down_uplift, up_uplift);
  RecordingObserver observer;
  const auto result = run_campaign(f, evaluator, open_window_problem(), 1, &observer);
  ASSERT_TRUE(result.verified) << result.stop_reason;
  const int design_points = static_cast<int>(observer.design_angles) * 2;
  // d, then the design's jobs started and finished one by one (one worker), then per iteration i
  // and, unless the last, p and its pairs.
  std::string expected = "d";
  for (int i = 0; i < design_points; ++i) expected += "s";
  for (int i = 0; i < design_points; ++i) expected += "f";
  for (std::size_t it = 0; it < result.iterations.size(); ++it) {
    expected += "i";
    if (it + 1 == result.iterations.size()) break;
    expected += "p";
    const std::size_t jobs = 2 * observer.proposed.at(it).size();
    expected += std::string(jobs, 's') + std::string(jobs, 'f');
  }
  expected += "c";
  EXPECT_EQ(observer.events, expected);
  ASSERT_EQ(observer.estimates.size(), result.iterations.size());
  for (std::size_t i = 0; i < result.iterations.size(); ++i) {
    EXPECT_EQ(observer.iterations[i], static_cast<int>(i) + 1);
    EXPECT_DOUBLE_EQ(observer.estimates[i], result.iterations[i].angle_deg);
  }
  EXPECT_EQ(static_cast<int>(observer.job_ids.size()), result.evaluations);
  EXPECT_EQ(observer.finished_evaluations, result.evaluations);
}

TEST(CampaignRunner, ABudgetStopSaysSoAsCodeAndSentence) {
  Fixture f;
  FormulaEvaluator evaluator(down_uplift, up_uplift);
  auto problem = open_window_problem();
  problem.refine.max_evaluations = 7;
  const auto first = run_campaign(f, evaluator, problem);
  EXPECT_EQ(first.stop, StopReason::budget_spent);
  // The design alone (6 evaluations) was fitted: its estimate has no evaluated pair near it.
  const std::string estimate = format_compact(first.iterations.back().angle_deg);
  EXPECT_EQ(first.stop_reason,
            "evaluation budget of 7 spent before the optimum was verified; the last check: no "
            "angle within the tolerance 0.05 deg of the estimate " +
                estimate + " deg was evaluated in both directions");
}

}  // namespace
}  // namespace pantopt::doe
