#include "pantopt/doe/speed_range_runner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <random>
#include <regex>
#include <string>
#include <vector>

#include "pantopt/core/error.hpp"
#include "pantopt/core/local_executor.hpp"
#include "pantopt/core/results_store.hpp"
#include "pantopt/doe/campaign_runner.hpp"
#include "support/temp_dir.hpp"

namespace pantopt::doe {
namespace {

// Uplift curves shaped like the paper's, scaled by (v/350)^2, with a Reynolds-like drift: the
// upstream curve moves by 0.004 deg per km/h, so the equal-uplift angle moves with the speed
// (about -0.6 deg from 250 to 400 km/h).
double down_uplift_N(double a, double v) {
  return (v / 350.0) * (v / 350.0) * (12.0 + 6.5 * a + 0.08 * a * a);
}
double up_uplift_N(double a, double v) {
  const double shift_deg = 0.004 * (v - 300.0);
  return (v / 350.0) * (v / 350.0) * (80.0 - 60.0 * std::tanh((a + shift_deg) / 12.0));
}

double true_root_deg(double v) {
  double lo = -17.0, hi = 17.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (down_uplift_N(mid, v) - up_uplift_N(mid, v) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

class DriftEvaluator : public Evaluator {
 public:
  std::string fingerprint() const override { return "formula:drift"; }
  Evaluation evaluate(const DesignPoint& p, const EvaluationContext&) const override {
    ++calls;
    Evaluation e;
    e.point = p;
    e.status = EvaluationStatus::ok;
    e.uplift_N = p.direction == Direction::downstream ? down_uplift_N(*p.angle_deg, p.speed_kmh)
                                                      : up_uplift_N(*p.angle_deg, p.speed_kmh);
    return e;
  }
  mutable std::atomic<int> calls{0};
};

// The drift curves plus noise constant in N (sd 1 N at every speed), the same at the same point
// like a repeatable CFD run.
class NoisyDriftEvaluator : public DriftEvaluator {
 public:
  std::string fingerprint() const override { return "formula:noisy-drift"; }
  Evaluation evaluate(const DesignPoint& p, const EvaluationContext& context) const override {
    Evaluation e = DriftEvaluator::evaluate(p, context);
    std::seed_seq seed{static_cast<long long>(std::llround(*p.angle_deg * 1e6)),
                       static_cast<long long>(index(p.direction)),
                       static_cast<long long>(std::llround(p.speed_kmh))};
    std::mt19937 rng(seed);
    *e.uplift_N += 1.0 * std::normal_distribution<double>(0.0, 1.0)(rng);
    return e;
  }
};

// The drift curves, exact for the first `exact_calls` evaluations, then with noise of sd
// noise_sd_N in N, the same at the same point (draw: which of many such noise fields). Raw mt19937
// output through Box-Muller (no std:: distribution, whose sequence differs between libraries).
// Call order is deterministic with max_parallel 1.
class LateNoiseEvaluator : public DriftEvaluator {
 public:
  LateNoiseEvaluator(int exact_calls, double noise_sd_N, int draw)
      : exact_calls_(exact_calls), noise_sd_N_(noise_sd_N), draw_(draw) {}
  std::string fingerprint() const override { return "formula:drift-late-noise"; }
  Evaluation evaluate(const DesignPoint& p, const EvaluationContext& context) const override {
    Evaluation e = DriftEvaluator::evaluate(p, context);
    if (calls.load() <= exact_calls_) return e;
    std::seed_seq seed{static_cast<long long>(std::llround(p.angle_deg.value_or(0.0) * 1e6)),
                       static_cast<long long>(index(p.direction)),
                       static_cast<long long>(std::llround(p.speed_kmh)),
                       static_cast<long long>(draw_)};
    std::mt19937 rng(seed);
    const double u1 = (static_cast<double>(rng()) + 1.0) / 4294967296.0;  // (0, 1]
    const double u2 = static_cast<double>(rng()) / 4294967296.0;
    *e.uplift_N += noise_sd_N_ * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
    return e;
  }

 private:
  static constexpr double kPi = 3.14159265358979323846;
  int exact_calls_;
  double noise_sd_N_;
  int draw_;
};

// The runner's events, in order: kind "iteration" (with its number), "finished" (with verified
// and the noise floor) or "reopened", each at its speed.
struct EventLog : CampaignObserver {
  struct Event {
    double speed_kmh;
    std::string kind;  // iteration, finished, reopened
    int iteration = 0;
    bool verified = false;
    double noise_floor_deg = 0.0;
  };
  std::vector<Event> events;
  void on_iteration(int iteration, double speed_kmh, const optimize::Optimum&, int) override {
    events.push_back({speed_kmh, "iteration", iteration});
  }
  void on_campaign_finished(const CampaignResult& r) override {
    events.push_back({r.speed_kmh, "finished", 0, r.verified, r.noise_floor_deg});
  }
  void on_speed_reopened(double speed_kmh, const std::string& reason) override {
    events.push_back({speed_kmh, "reopened"});
    reasons.push_back(reason);
  }
  std::vector<std::string> reasons;  // of the re-openings, in order
};

struct Fixture {
  test_support::TempDir dir;
  ResultsStore store{dir.file("campaign.db")};
  std::int64_t campaign = store.ensure_campaign("speeds", "", "");
};

const std::vector<double> kSpeedsKmh = {250.0, 300.0, 350.0, 400.0};

std::vector<CampaignProblem> problems_at(const std::vector<double>& speeds_kmh) {
  std::vector<CampaignProblem> problems;
  for (double v : speeds_kmh) {
    CampaignProblem problem;
    problem.speed_kmh = v;
    problem.window = {0.0, 1000.0, false};
    problems.push_back(problem);
  }
  return problems;
}

// At 200, 300 and 400 km/h with the campaign files' surrogate (nugget "auto", kernel "auto").
std::vector<CampaignProblem> campaign_file_problems(int max_evaluations) {
  auto problems = problems_at({200.0, 300.0, 400.0});
  for (auto& p : problems) {
    p.refine.max_evaluations = max_evaluations;
    p.surrogate = surrogate::user_defaults();
  }
  return problems;
}

std::vector<CampaignResult> run_over_speeds(Fixture& f, const Evaluator& evaluator,
                                            std::vector<CampaignProblem> problems,
                                            int max_parallel = 1,
                                            CampaignObserver* observer = nullptr) {
  LocalExecutor executor(max_parallel);
  EvaluationLedger ledger(f.store, f.campaign, evaluator, executor, f.dir.file("work"), nullptr);
  return SpeedRangeRunner(std::move(problems), ledger, observer).run();
}

TEST(SpeedRangeRunner, VerifiesEverySpeedInFewerEvaluationsThanOneCampaignPerSpeed) {
  Fixture f;
  DriftEvaluator evaluator;
  const auto results = run_over_speeds(f, evaluator, problems_at(kSpeedsKmh));
  ASSERT_EQ(results.size(), kSpeedsKmh.size());
  int per_speed_total = 0;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const auto& r = results[i];
    EXPECT_DOUBLE_EQ(r.speed_kmh, kSpeedsKmh[i]);  // in the order given
    ASSERT_TRUE(r.verified) << kSpeedsKmh[i] << " km/h: " << r.stop_reason;
    EXPECT_NEAR(r.optimum.angle_deg, true_root_deg(kSpeedsKmh[i]), 0.05) << kSpeedsKmh[i];
    // The reported angle was evaluated in both directions at its own speed.
    ASSERT_TRUE(r.evaluated_down_uplift_N.has_value());
    EXPECT_DOUBLE_EQ(*r.evaluated_down_uplift_N, down_uplift_N(r.optimum.angle_deg, kSpeedsKmh[i]));
    per_speed_total += r.evaluations;
  }
  // Each result counts the evaluations at its speed; together, every evaluation once.
  EXPECT_EQ(per_speed_total, evaluator.calls.load());

  int separate_total = 0;
  for (const auto& problem : problems_at(kSpeedsKmh)) {
    Fixture g;
    DriftEvaluator separate;
    LocalExecutor executor(1);
    EvaluationLedger ledger(g.store, g.campaign, separate, executor, g.dir.file("work"), nullptr);
    const auto r = CampaignRunner(problem, ledger, nullptr).run();
    EXPECT_TRUE(r.verified);
    separate_total += separate.calls.load();
  }
  // Measured: 24 against 40 (10 per speed).
  EXPECT_LT(evaluator.calls.load(), separate_total);
}

// Noisy evaluations: each result counts every evaluation at its speed, those evaluated there
// after its verification for the other speeds included (measured: two speeds get 6 more after
// theirs; before the counts were taken at the end, they were missing).
TEST(SpeedRangeRunner, NoisyEvaluationsAreCountedAtTheirSpeedAfterItsVerificationToo) {
  Fixture f;
  NoisyDriftEvaluator evaluator;
  const std::vector<double> speeds_kmh = {200.0, 300.0, 400.0};
  auto problems = problems_at(speeds_kmh);
  for (auto& p : problems) p.refine.max_evaluations = 90;  // 30 per speed, as campaign files
  const auto results = run_over_speeds(f, evaluator, problems);
  int per_speed_total = 0;
  for (const auto& r : results) {
    EvaluationFilter filter;
    filter.campaign_id = f.campaign;
    filter.speed_kmh = r.speed_kmh;
    EXPECT_EQ(r.evaluations, static_cast<int>(f.store.evaluations(filter).size())) << r.speed_kmh;
    per_speed_total += r.evaluations;
  }
  EXPECT_EQ(per_speed_total, evaluator.calls.load());
}

// A rerun of a finished noisy campaign replays its rounds on the stored points (each fit sees
// the points asked for so far): nothing is evaluated again and every answer stays as it was.
// (Fitting every stored evaluation from the first round on re-verified the speeds verified early
// on pairs evaluated after them: 10 more evaluations, an answer moved by 0.14 deg.)
TEST(SpeedRangeRunner, RerunningANoisyCampaignReplaysItsRounds) {
  Fixture f;
  NoisyDriftEvaluator first;
  auto problems = problems_at({200.0, 300.0, 400.0});
  for (auto& p : problems) p.refine.max_evaluations = 40;
  const auto a = run_over_speeds(f, first, problems);
  NoisyDriftEvaluator second;
  const auto b = run_over_speeds(f, second, problems);
  EXPECT_EQ(second.calls.load(), 0);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(b[i].verified, a[i].verified) << a[i].speed_kmh;
    EXPECT_EQ(b[i].stop, a[i].stop) << a[i].speed_kmh;
    EXPECT_DOUBLE_EQ(b[i].optimum.angle_deg, a[i].optimum.angle_deg) << a[i].speed_kmh;
    EXPECT_EQ(b[i].evaluations, a[i].evaluations) << a[i].speed_kmh;
  }
}

// A speed verified by a fit without a nugget (evaluations that look exact) is checked again by a
// later fit that finds noise: re-opened, its iterations counted on, finished once more, and
// counted and replayed like any other speed. The evaluations are exact for the first 18 (300
// km/h is verified by then, by an interpolating fit), then noisy (2 N): in each of draws 0-5
// tried at 1 and 2 N, a later fit found the noise and re-opened a speed. Draws 0 and 1 kill every
// re-open mutant (with draw 2 too the test took 26 s, 324 s under the sanitizers; now 8 and 110).
TEST(SpeedRangeRunner, ASpeedVerifiedByAFitWithoutANuggetIsReopenedWhenALaterFitFindsNoise) {
  for (int draw : {0, 1}) {
    SCOPED_TRACE("draw " + std::to_string(draw));
    Fixture f;
    LateNoiseEvaluator evaluator(18, 2.0, draw);
    const auto problems = campaign_file_problems(90);
    EventLog log;
    const auto results = run_over_speeds(f, evaluator, problems, 1, &log);
    int reopened = 0;
    // The noise found re-opens a speed verified by a fit without a nugget.
    EXPECT_TRUE(std::any_of(log.reasons.begin(), log.reasons.end(), [](const std::string& why) {
      return why.find("by a fit without a nugget; this fit finds noise") != std::string::npos;
    }));
    // A later fit that verifies another pair re-opens the speed only when its root lies beyond
    // the tolerance (0.05 deg) from the answer: two acceptable pairs do not take turns.
    const std::regex instead(
        R"(verified at ([-0-9.e+]+) deg(?: by a fit without a nugget)?; this fit's root is )"
        R"(([-0-9.e+]+) deg.* instead)");
    for (const std::string& why : log.reasons) {
      std::smatch m;
      if (why.find(" instead") == std::string::npos) continue;
      ASSERT_TRUE(std::regex_search(why, m, instead)) << why;
      EXPECT_GT(std::abs(std::stod(m[1]) - std::stod(m[2])), 0.05) << why;
    }
    for (const auto& r : results) {
      const double v = r.speed_kmh;
      int finished = 0, reopens = 0, last_iteration = 0;
      const EventLog::Event* last_finished = nullptr;
      bool finished_now = false;  // finished, and not re-opened since
      for (const auto& e : log.events) {
        if (e.speed_kmh != v) continue;
        if (e.kind == "iteration") {
          // Counted on through a re-opening: 1, 2, 3, ... at each speed.
          EXPECT_EQ(e.iteration, last_iteration + 1) << v;
          last_iteration = e.iteration;
          EXPECT_FALSE(finished_now) << v << " km/h: an iteration after its finish";
        } else if (e.kind == "finished") {
          ++finished;
          last_finished = &e;
          finished_now = true;
        } else {
          ++reopens;
          // Only a verified speed is re-opened.
          ASSERT_NE(last_finished, nullptr) << v;
          EXPECT_TRUE(last_finished->verified) << v;
          EXPECT_TRUE(finished_now) << v;
          finished_now = false;
        }
      }
      EXPECT_EQ(finished, 1 + reopens) << v << " km/h: one finish per re-opening";
      EXPECT_EQ(static_cast<int>(r.iterations.size()), last_iteration) << v;
      reopened += reopens;
      if (reopens > 0) {
        // Verified again (now by a fit that sees the noise), or not verified and saying why.
        if (r.verified) {
          EXPECT_GT(r.noise_floor_deg, 0.0) << v;
          EXPECT_EQ(r.stop_reason.find("re-opened"), std::string::npos) << r.stop_reason;
        } else {
          EXPECT_NE(r.stop_reason.find("re-opened: verified at"), std::string::npos)
              << r.stop_reason;
        }
      }
      EvaluationFilter filter;
      filter.campaign_id = f.campaign;
      filter.speed_kmh = v;
      EXPECT_EQ(r.evaluations, static_cast<int>(f.store.evaluations(filter).size())) << v;
    }
    EXPECT_GE(reopened, 1);
    // A rerun replays the rounds, re-openings included: nothing evaluated, the same answers.
    LateNoiseEvaluator again(18, 2.0, draw);
    const auto rerun = run_over_speeds(f, again, problems);
    EXPECT_EQ(again.calls.load(), 0);
    for (std::size_t i = 0; i < results.size(); ++i) {
      EXPECT_EQ(rerun[i].verified, results[i].verified) << results[i].speed_kmh;
      EXPECT_DOUBLE_EQ(rerun[i].optimum.angle_deg, results[i].optimum.angle_deg);
    }
  }
}

// Noisy from the first evaluation (0.3 N, draw 5): 300 km/h, verified at 5.884 deg by a fit with
// a nugget, is no longer verified by a later fit whose root (5.837 deg) knows the other speeds'
// pairs too: re-opened, then verified again at the pair the later fit verifies (the truth is
// 5.859: 0.022 deg off against 0.025 before; the answer now agrees with the campaign's own
// later model). Draws 0-7 at 0.3 N re-open none to two speeds; draw 0, this test's draw before
// verification asked for two root sds within the tolerance, now re-opens 300 km/h for a pair
// nearer the later root instead.
TEST(SpeedRangeRunner, AVerifiedSpeedIsReopenedWhenALaterFitNoLongerVerifiesIt) {
  Fixture f;
  LateNoiseEvaluator evaluator(0, 0.3, 5);
  const auto problems = campaign_file_problems(90);
  EventLog log;
  const auto results = run_over_speeds(f, evaluator, problems, 1, &log);
  ASSERT_EQ(log.reasons.size(), 1u);
  EXPECT_NE(log.reasons[0].find("verified at 5.88416 deg; this fit's root is 5.83748 deg"),
            std::string::npos)
      << log.reasons[0];
  EXPECT_NE(log.reasons[0].find("and does not verify it"), std::string::npos) << log.reasons[0];
  const auto reopened = std::find_if(log.events.begin(), log.events.end(),
                                     [](const EventLog::Event& e) { return e.kind == "reopened"; });
  ASSERT_NE(reopened, log.events.end());
  EXPECT_DOUBLE_EQ(reopened->speed_kmh, 300.0);
  // It had been verified by a fit with a nugget (a noise floor), then once more after.
  const auto before = std::find_if(std::make_reverse_iterator(reopened), log.events.rend(),
                                   [](const EventLog::Event& e) { return e.kind == "finished"; });
  ASSERT_NE(before, log.events.rend());
  EXPECT_GT(before->noise_floor_deg, 0.0);
  EXPECT_EQ(std::count_if(reopened, log.events.end(),
                          [](const EventLog::Event& e) {
                            return e.kind == "finished" && e.speed_kmh == 300.0 && e.verified;
                          }),
            1);
  for (const auto& r : results) {
    ASSERT_TRUE(r.verified) << r.speed_kmh << ": " << r.stop_reason;
    EXPECT_EQ(r.stop_reason.find("re-opened"), std::string::npos) << r.stop_reason;
  }
  EXPECT_NEAR(results[1].optimum.angle_deg, true_root_deg(300.0), 0.025);
  // A rerun replays it: nothing evaluated, the same answers.
  LateNoiseEvaluator again(0, 0.3, 5);
  const auto rerun = run_over_speeds(f, again, problems);
  EXPECT_EQ(again.calls.load(), 0);
  for (std::size_t i = 0; i < results.size(); ++i)
    EXPECT_DOUBLE_EQ(rerun[i].optimum.angle_deg, results[i].optimum.angle_deg);
}

// Re-opened in the round that spends the budget (24: the fit after the first three noisy pairs
// finds the noise): the speed ends unverified, and its stop reason says what it had been.
TEST(SpeedRangeRunner, AReopenedSpeedThatEndsUnverifiedSaysItHadBeenVerifiedWithoutANugget) {
  Fixture f;
  LateNoiseEvaluator evaluator(18, 2.0, 0);
  const auto problems = campaign_file_problems(24);
  EventLog log;
  const auto results = run_over_speeds(f, evaluator, problems, 1, &log);
  const auto reopened = std::find_if(log.events.begin(), log.events.end(),
                                     [](const EventLog::Event& e) { return e.kind == "reopened"; });
  ASSERT_NE(reopened, log.events.end());
  const auto& r = *std::find_if(results.begin(), results.end(), [&](const CampaignResult& c) {
    return c.speed_kmh == reopened->speed_kmh;
  });
  EXPECT_FALSE(r.verified);
  EXPECT_EQ(r.stop, StopReason::budget_spent);
  EXPECT_NE(r.stop_reason.find("evaluation budget of 24 spent"), std::string::npos)
      << r.stop_reason;
  EXPECT_NE(r.stop_reason.find("(re-opened: verified at "), std::string::npos) << r.stop_reason;
  EXPECT_NE(r.stop_reason.find("by a fit without a nugget, before a later fit found noise)"),
            std::string::npos)
      << r.stop_reason;
}

TEST(SpeedRangeRunner, TheDesignRunsAtTheLowestAndHighestSpeedOnly) {
  Fixture f;
  DriftEvaluator evaluator;
  run_over_speeds(f, evaluator, problems_at({300.0, 400.0, 250.0, 350.0}));
  EvaluationFilter filter;
  filter.campaign_id = f.campaign;
  for (const auto& stored : f.store.evaluations(filter)) {
    const auto& p = stored.evaluation.point;
    const bool design_angle = *p.angle_deg == -17.0 || *p.angle_deg == 0.0 || *p.angle_deg == 17.0;
    if (p.speed_kmh == 300.0 || p.speed_kmh == 350.0) {
      EXPECT_FALSE(design_angle) << p.describe();
    }
  }
  // All six design points at each extreme speed.
  for (double v : {250.0, 400.0}) {
    filter.speed_kmh = v;
    int design_points = 0;
    for (const auto& stored : f.store.evaluations(filter)) {
      const double a = *stored.evaluation.point.angle_deg;
      design_points += a == -17.0 || a == 0.0 || a == 17.0;
    }
    EXPECT_EQ(design_points, 6) << v;
  }
}

TEST(SpeedRangeRunner, TheBudgetCountsEveryEvaluationOfTheCampaign) {
  Fixture f;
  DriftEvaluator evaluator;
  auto problems = problems_at(kSpeedsKmh);
  for (auto& p : problems) p.refine.max_evaluations = 14;  // the design (12) and one pair
  const auto results = run_over_speeds(f, evaluator, problems);
  EXPECT_EQ(evaluator.calls.load(), 14);
  int spent = 0;
  for (const auto& r : results) {
    EXPECT_NE(r.stop, StopReason::proposals_already_evaluated);
    spent += r.stop == StopReason::budget_spent;
    if (r.stop == StopReason::budget_spent) {
      EXPECT_NE(r.stop_reason.find("14"), std::string::npos) << r.stop_reason;
    }
  }
  EXPECT_GE(spent, 3);  // one pair verifies at most one speed
}

// A window that no design angle meets (the downstream contact force is below 200 N at each) and a
// budget spent on the design: each speed's stop says that the infeasibility is not shown.
TEST(SpeedRangeRunner, ABudgetSpentWhileExploringSaysTheInfeasibilityIsNotShown) {
  Fixture f;
  DriftEvaluator evaluator;
  auto problems = problems_at({300.0, 400.0});
  for (auto& p : problems) {
    p.window = {200.0, 300.0, false};  // 80 N static
    p.initial_angles_deg = {-17.0, -10.0, -3.0};
    p.refine.max_evaluations = 12;  // the design at both speeds
    for (double a : p.initial_angles_deg)
      ASSERT_LT(p.static_uplift_N + down_uplift_N(a, p.speed_kmh), p.window.min_N) << a;
  }
  const auto results = run_over_speeds(f, evaluator, problems);
  ASSERT_EQ(results.size(), 2u);
  for (const auto& r : results) {
    EXPECT_EQ(r.stop, StopReason::budget_spent) << r.speed_kmh;
    EXPECT_NE(r.stop_reason.find("; no evaluated angle keeps the contact force in its window, but "
                                 "the unexplored angle "),
              std::string::npos)
        << r.speed_kmh << ": " << r.stop_reason;
  }
}

TEST(SpeedRangeRunner, AParallelBatchProposesOneAngleAtEachSpeedLeft) {
  Fixture f;
  DriftEvaluator evaluator;
  auto problems = problems_at(kSpeedsKmh);
  for (auto& p : problems) p.refine.batch = 8;
  const auto results = run_over_speeds(f, evaluator, problems, 4);
  for (const auto& r : results) {
    ASSERT_TRUE(r.verified) << r.speed_kmh << ": " << r.stop_reason;
    EXPECT_NEAR(r.optimum.angle_deg, true_root_deg(r.speed_kmh), 0.05) << r.speed_kmh;
  }
  // The first refinement batch holds one angle per speed: 4 pairs after the design's 12.
  ASSERT_GE(results[1].iterations.size(), 2u);
  EXPECT_EQ(results[1].iterations[0].evaluations, 12);
  EXPECT_EQ(results[1].iterations[1].evaluations, 20);
}

TEST(SpeedRangeRunner, ResumingEvaluatesNothingAgain) {
  Fixture f;
  DriftEvaluator first;
  const auto a = run_over_speeds(f, first, problems_at(kSpeedsKmh));
  DriftEvaluator second;
  const auto b = run_over_speeds(f, second, problems_at(kSpeedsKmh));
  EXPECT_EQ(second.calls.load(), 0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(b[i].verified);
    EXPECT_DOUBLE_EQ(b[i].optimum.angle_deg, a[i].optimum.angle_deg);
  }
}

TEST(SpeedRangeRunner, RefusesOneSpeedAndARepeatedSpeed) {
  Fixture f;
  DriftEvaluator evaluator;
  LocalExecutor executor(1);
  EvaluationLedger ledger(f.store, f.campaign, evaluator, executor, f.dir.file("work"), nullptr);
  EXPECT_THROW(SpeedRangeRunner(problems_at({350.0}), ledger, nullptr), Error);
  EXPECT_THROW(SpeedRangeRunner(problems_at({300.0, 350.0, 300.0}), ledger, nullptr), Error);
}

}  // namespace
}  // namespace pantopt::doe
