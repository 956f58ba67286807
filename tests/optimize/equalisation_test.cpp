#include "pantopt/optimize/equalisation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "pantopt/core/error.hpp"
#include "support/analytic_surrogate.hpp"

namespace pantopt::optimize {
namespace {

using pantopt::test_support::AnalyticSurrogate;

std::vector<std::string> messages(const std::vector<BrokenLimit>& broken) {
  std::vector<std::string> texts;
  for (const auto& b : broken) texts.push_back(b.message);
  return texts;
}

// One broken limit's numbers: direction, side, the contact held to the limit, the limit, by how
// much.
void expect_broken(const BrokenLimit& b, Direction direction, WindowSide side, double contact_N,
                   double limit_N) {
  EXPECT_EQ(b.direction, direction) << b.message;
  EXPECT_EQ(b.limit, side) << b.message;
  EXPECT_NEAR(b.contact_N, contact_N, 1e-6) << b.message;
  EXPECT_DOUBLE_EQ(b.limit_N, limit_N) << b.message;
  EXPECT_NEAR(b.by_N, side == WindowSide::max ? contact_N - limit_N : limit_N - contact_N, 1e-6)
      << b.message;
}

// The paper's uplift at 350 km/h, -17, 0, 17 deg, least-squares lines.
AnalyticSurrogate paper_down() {
  return AnalyticSurrogate::fitted_line({-17.0, 0.0, 17.0}, {-44.89, 10.56, 132.50}, 4.0);
}
AnalyticSurrogate paper_up() {
  return AnalyticSurrogate::fitted_line({-17.0, 0.0, 17.0}, {202.47, 81.47, 26.15}, 9.0);
}

// Zero of a continuous function with a sign change on [lo, hi], to 1e-13.
double bisect(const std::function<double(double)>& f, double lo, double hi) {
  const bool rising = f(hi) > f(lo);
  while (hi - lo > 1e-13) {
    const double mid = 0.5 * (lo + hi);
    ((f(mid) > 0.0) == rising ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

// Minimum of a convex function on [lo, hi] by ternary search.
double convex_argmin(const std::function<double(double)>& f, double lo, double hi) {
  while (hi - lo > 1e-11) {
    const double a = lo + (hi - lo) / 3.0, b = hi - (hi - lo) / 3.0;
    if (f(a) < f(b)) {
      hi = b;
    } else {
      lo = a;
    }
  }
  return 0.5 * (lo + hi);
}

TEST(Equalisation, FindsThePaperRootInsideTheWindow) {
  const AnalyticSurrogate down = paper_down(), up = paper_up();
  const double root = bisect([&](double x) { return down.mean(x) - up.mean(x); }, -17.0, 17.0);
  const Optimum o = EqualisationSolver(EqualisationProblem{}, down, up).run();
  EXPECT_TRUE(o.feasible);
  EXPECT_EQ(o.status, "Solve_Succeeded");
  EXPECT_NEAR(o.angle_deg, root, 1e-6);
  EXPECT_NEAR(o.angle_deg, 6.79020, 1e-5);  // (103.3633 - 32.7233) / (5.21735 + 5.18588)
  EXPECT_NEAR(o.mismatch_N, 0.0, 1e-5);
  EXPECT_NEAR(o.down.contact_N, 80.0 + down.mean(root), 1e-5);
  EXPECT_NEAR(o.up.contact_N, o.down.contact_N, 1e-5);
  EXPECT_DOUBLE_EQ(o.down.uplift_sd_N, 2.0);
  EXPECT_DOUBLE_EQ(o.up.uplift_sd_N, 3.0);
  EXPECT_TRUE(o.active_constraints.empty());
  EXPECT_TRUE(o.broken_limits.empty());
  EXPECT_EQ(o.violation_N, 0.0);
}

TEST(Equalisation, RootSdIsMismatchSdOverTheMismatchSlope) {
  const AnalyticSurrogate down = AnalyticSurrogate::line(10.0, 4.0, 4.0);
  const AnalyticSurrogate up = AnalyticSurrogate::line(40.0, -2.0, 9.0);
  const Optimum o = EqualisationSolver(EqualisationProblem{}, down, up).run();
  EXPECT_NEAR(o.angle_deg, 5.0, 1e-6);
  EXPECT_DOUBLE_EQ(o.mismatch_sd_N, std::sqrt(13.0));
  EXPECT_NEAR(o.root_sd_deg, std::sqrt(13.0) / 6.0, 1e-12);
}

TEST(Equalisation, ReportsAnInfiniteRootSdWhenTheMismatchIsFlat) {
  const AnalyticSurrogate same = AnalyticSurrogate::line(50.0, 1.0, 1.0);
  const Optimum o = EqualisationSolver(EqualisationProblem{}, same, same).run();
  EXPECT_TRUE(o.feasible);
  EXPECT_EQ(o.mismatch_N, 0.0);
  EXPECT_TRUE(std::isinf(o.root_sd_deg));
  EXPECT_NE(o.status.find("root_sd_deg infinite"), std::string::npos) << o.status;
}

TEST(Equalisation, FindsANonlinearRootWithTheSurrogateGradients) {
  const AnalyticSurrogate down([](double x) { return 30.0 + 4.0 * x + 0.02 * x * x * x; },
                               [](double x) { return 4.0 + 0.06 * x * x; }, 1.0);
  const AnalyticSurrogate up([](double x) { return 100.0 - 5.0 * x + 3.0 * std::sin(x / 3.0); },
                             [](double x) { return -5.0 + std::cos(x / 3.0); }, 1.0);
  const double root = bisect([&](double x) { return down.mean(x) - up.mean(x); }, -17.0, 17.0);
  const Optimum o = EqualisationSolver(EqualisationProblem{}, down, up).run();
  EXPECT_EQ(o.status, "Solve_Succeeded");
  EXPECT_NEAR(o.angle_deg, root, 1e-6);
  const double slope = 4.0 + 0.06 * root * root + 5.0 - std::cos(root / 3.0);
  EXPECT_NEAR(o.root_sd_deg, std::sqrt(2.0) / slope, 1e-9);
}

// m_down - m_up = x^3/100 - x + 5: a root near -11.9 and a local minimum of its square at
// x = +5.77 (mismatch 1.15 N) that a start at 0 runs into.
TEST(Equalisation, EscapesALocalMinimumOfTheSquaredMismatch) {
  const AnalyticSurrogate down([](double x) { return 50.0 + x * x * x / 100.0 - x; },
                               [](double x) { return 3.0 * x * x / 100.0 - 1.0; }, 1.0);
  const AnalyticSurrogate up = AnalyticSurrogate::line(45.0, 0.0, 1.0);
  const double root = bisect([&](double x) { return down.mean(x) - up.mean(x); }, -17.0, -8.0);
  for (int starts : {1, 5}) {
    EqualisationProblem problem;
    problem.starts = starts;
    const Optimum o = EqualisationSolver(problem, down, up).run();
    EXPECT_TRUE(o.feasible) << starts;
    EXPECT_NEAR(o.angle_deg, root, 1e-6) << starts;
  }
}

// m_down - m_up = (x + 10)(x - 8) / 10 with the upstream contact 80 + 30 + 2x: roots at -10 deg
// (contact 90 N, below the 110 N limit) and 8 deg (126 N). The starts come from the grid scan,
// inside the window first: even one start must find the feasible root.
TEST(Equalisation, FindsTheFeasibleOfTwoRootsWhenTheOtherBreaksTheWindow) {
  const auto up_mean = [](double x) { return 30.0 + 2.0 * x; };
  const AnalyticSurrogate down([=](double x) { return up_mean(x) + (x + 10.0) * (x - 8.0) / 10.0; },
                               [](double x) { return 2.0 + (2.0 * x + 2.0) / 10.0; }, 1.0);
  const AnalyticSurrogate up = AnalyticSurrogate::line(30.0, 2.0, 1.0);
  for (int starts : {1, 5}) {
    EqualisationProblem problem;
    problem.starts = starts;
    const Optimum o = EqualisationSolver(problem, down, up).run();
    EXPECT_EQ(o.solve_status, SolveStatus::solved) << starts << " " << o.status;
    EXPECT_EQ(o.status, "Solve_Succeeded") << starts;
    EXPECT_TRUE(o.feasible) << starts;
    EXPECT_NEAR(o.angle_deg, 8.0, 1e-6) << starts;
    EXPECT_NEAR(o.up.contact_N, 126.0, 1e-5) << starts;
  }
}

// A mismatch with round-off noise of 2e-5 N in the mean (as the Kriging means of
// bench_kriging_gbench at n = 10), smooth gradients, root at -5 deg. Ipopt cannot reach its
// 1e-10 tolerance (5e-11 deg) there; the acceptable level (about 5e-5 deg) must end the solve
// as converged rather than in "no start converged".
TEST(Equalisation, ConvergesWhenTheMismatchCarriesRoundOffNoise) {
  // A hash of the angle in [-1, 1): unrelated values at angles 1e-12 deg apart.
  const auto jitter = [](double x) {
    const double h = std::sin(x * 12.9898) * 43758.5453;
    return 2.0 * (h - std::floor(h)) - 1.0;
  };
  const AnalyticSurrogate down([=](double x) { return 50.0 + 2.0 * x + 2e-5 * jitter(x); },
                               [](double) { return 2.0; }, 1.0);
  const AnalyticSurrogate up = AnalyticSurrogate::line(45.0, 1.0, 1.0);
  const EqualisationSolver solver(EqualisationProblem{}, down, up);
  const Optimum o = solver.run();
  EXPECT_EQ(o.solve_status, SolveStatus::solved) << o.status;
  EXPECT_TRUE(o.is_usable()) << o.status;
  EXPECT_NEAR(o.angle_deg, -5.0, 1e-4);
  // Deterministic: the same inputs give the same angle to the bit.
  EXPECT_EQ(solver.run().angle_deg, o.angle_deg);
}

// Contacts 100 + 6x and 130 + 3x: equal (160 N) at 10 deg, above a 150 N upper limit; both inside
// 110-150 N on [5/3, 20/3] deg, where the mismatch 3x - 30 is smallest at 20/3 deg.
TEST(Equalisation, StopsAtTheWindowEdgeWhenTheRootIsOutside) {
  const AnalyticSurrogate down = AnalyticSurrogate::line(20.0, 6.0, 1.0);
  const AnalyticSurrogate up = AnalyticSurrogate::line(50.0, 3.0, 1.0);
  EqualisationProblem problem;
  problem.window = {110.0, 150.0, false};
  const Optimum o = EqualisationSolver(problem, down, up).run();
  EXPECT_TRUE(o.feasible) << o.status;
  EXPECT_EQ(o.status, "Solve_Succeeded");
  EXPECT_NEAR(o.angle_deg, 20.0 / 3.0, 1e-6);
  EXPECT_NEAR(o.up.contact_N, 150.0, 1e-5);
  EXPECT_LE(o.up.contact_N, 150.0 + 1e-6);
  EXPECT_NEAR(o.mismatch_N, -10.0, 1e-5);
  EXPECT_EQ(o.active_constraints, std::vector<std::string>{"upstream contact <= 150 N"});
  EXPECT_TRUE(o.broken_limits.empty());
}

// Contacts 120 + 5x and 200 - 5x cross at 160 N (8 deg): below 150 N only left of 6 deg and right
// of 10 deg respectively, so no angle fits; the least violation (10 N) is at the crossing.
TEST(Equalisation, CrossingAboveTheWindowIsInfeasible) {
  const AnalyticSurrogate down = AnalyticSurrogate::line(40.0, 5.0, 1.0);
  const AnalyticSurrogate up = AnalyticSurrogate::line(120.0, -5.0, 1.0);
  EqualisationProblem problem;
  problem.window = {110.0, 150.0, false};
  const Optimum o = EqualisationSolver(problem, down, up).run();
  EXPECT_FALSE(o.feasible);
  EXPECT_NEAR(o.angle_deg, 8.0, 1e-6);
  EXPECT_NEAR(o.violation_N, 10.0, 1e-6);
  EXPECT_EQ(messages(o.broken_limits),
            (std::vector<std::string>{"downstream contact 160.0 N > 150 N by 10 N",
                                      "upstream contact 160.0 N > 150 N by 10 N"}));
  ASSERT_EQ(o.broken_limits.size(), 2u);
  expect_broken(o.broken_limits[0], Direction::downstream, WindowSide::max, 160.0, 150.0);
  expect_broken(o.broken_limits[1], Direction::upstream, WindowSide::max, 160.0, 150.0);
  EXPECT_EQ(to_string(o.broken_limits[0].limit), "max");
}

TEST(Equalisation, StopsAtTheAngleBoundWhenTheRootIsBeyondIt) {
  const AnalyticSurrogate down = AnalyticSurrogate::line(40.0, 5.0, 1.0);
  const AnalyticSurrogate up = AnalyticSurrogate::line(120.0, -5.0, 1.0);
  EqualisationProblem problem;
  problem.angle_max_deg = 5.0;
  const Optimum o = EqualisationSolver(problem, down, up).run();
  EXPECT_TRUE(o.feasible);
  EXPECT_NEAR(o.angle_deg, 5.0, 1e-6);
  EXPECT_NEAR(o.mismatch_N, -30.0, 1e-5);
  EXPECT_EQ(o.active_constraints, std::vector<std::string>{"angle <= 5 deg"});
}

// Largest window violation of the two contact forces, computed here from the means.
double largest_violation(const AnalyticSurrogate& down, const AnalyticSurrogate& up,
                         const WindowLimits& window, double x) {
  double v = 0.0;
  for (double contact : {80.0 + down.mean(x), 80.0 + up.mean(x)})
    v = std::max({v, window.min_N - contact, contact - window.max_N});
  return v;
}

TEST(Equalisation, ReportsTheLeastViolatingAngleOfThePaperLinesInA110To120Window) {
  const AnalyticSurrogate down = paper_down(), up = paper_up();
  EqualisationProblem problem;
  problem.window = {110.0, 120.0, false};
  const double expected = convex_argmin(
      [&](double x) { return largest_violation(down, up, problem.window, x); }, -17.0, 17.0);
  const Optimum o = EqualisationSolver(problem, down, up).run();
  EXPECT_FALSE(o.feasible);
  EXPECT_EQ(o.solve_status, SolveStatus::infeasible) << o.status;
  EXPECT_NE(o.status.find("infeasible"), std::string::npos) << o.status;
  EXPECT_NEAR(o.angle_deg, expected, 1e-6);
  EXPECT_NEAR(o.violation_N, largest_violation(down, up, problem.window, expected), 1e-6);
  EXPECT_NEAR(o.violation_N, 28.1502, 1e-4);  // both contacts at 148.1502 N
  ASSERT_EQ(o.broken_limits.size(), 2u);
  EXPECT_EQ(o.broken_limits[0].message, "downstream contact 148.2 N > 120 N by 28.2 N");
  EXPECT_EQ(o.broken_limits[1].message, "upstream contact 148.2 N > 120 N by 28.2 N");
  EXPECT_NEAR(o.broken_limits[0].by_N, o.violation_N, 1e-9);
}

// Contacts 100 + 10x and 100 + x (80 N static) in `window`: the solver's answer and the angle of
// least violation by ternary search.
struct LinesInWindow {
  Optimum optimum;
  double least_violating_deg = 0.0;
  double least_violation_N = 0.0;
};
LinesInWindow solve_lines_in(const WindowLimits& window) {
  const AnalyticSurrogate down = AnalyticSurrogate::line(20.0, 10.0, 1.0);
  const AnalyticSurrogate up = AnalyticSurrogate::line(20.0, 1.0, 1.0);
  EqualisationProblem problem;
  problem.window = window;
  const auto violation = [&](double x) { return largest_violation(down, up, window, x); };
  const double expected = convex_argmin(violation, -17.0, 17.0);
  return {EqualisationSolver(problem, down, up).run(), expected, violation(expected)};
}

// In a 104-106 N window downstream fits at 0.4-0.6 deg, upstream at 4-6 deg. Least violation
// where 10x - 6 = 4 - x; the mismatch root (0 deg) is not it.
TEST(Equalisation, LeastViolatingAngleBalancesOppositeLimits) {
  const LinesInWindow lines = solve_lines_in({104.0, 106.0, false});
  const double expected = lines.least_violating_deg;
  ASSERT_NEAR(expected, 10.0 / 11.0, 1e-9);
  const Optimum& o = lines.optimum;
  EXPECT_FALSE(o.feasible);
  EXPECT_NEAR(o.angle_deg, expected, 1e-6);
  EXPECT_NEAR(o.violation_N, 34.0 / 11.0, 1e-6);
  EXPECT_EQ(messages(o.broken_limits),
            (std::vector<std::string>{"downstream contact 109.1 N > 106 N by 3.09 N",
                                      "upstream contact 100.9 N < 104 N by 3.09 N"}));
  ASSERT_EQ(o.broken_limits.size(), 2u);
  expect_broken(o.broken_limits[0], Direction::downstream, WindowSide::max, 106.0 + 34.0 / 11.0,
                106.0);
  expect_broken(o.broken_limits[1], Direction::upstream, WindowSide::min, 104.0 - 34.0 / 11.0,
                104.0);
  EXPECT_EQ(to_string(o.broken_limits[1].limit), "min");
}

// An empty window (min above max, as the EN 50367 rule below a fixed lower limit at low speed):
// no contact force lies in it, so the least violation answers, at least half the overlap (1 N).
TEST(Equalisation, AnEmptyWindowIsAnsweredByTheLeastViolation) {
  const LinesInWindow lines = solve_lines_in({106.0, 104.0, false});
  const Optimum& o = lines.optimum;
  EXPECT_FALSE(o.feasible);
  EXPECT_EQ(o.solve_status, SolveStatus::infeasible);
  EXPECT_EQ(o.status.rfind("infeasible: the contact window is empty (its min 106 N is above its "
                           "max 104 N), so no contact force lies in it (least violation: ",
                           0),
            0u)
      << o.status;
  EXPECT_NEAR(o.angle_deg, lines.least_violating_deg, 1e-6);
  EXPECT_NEAR(o.violation_N, lines.least_violation_N, 1e-6);
  EXPECT_GE(o.violation_N, 1.0);
  EXPECT_FALSE(o.broken_limits.empty());

  // Empty by less than the feasibility tolerance (1e-6 N): reached, as any narrow window is, with
  // both contact forces 105 N at the crossing, between grid angles (0.5 deg) or on one (0 deg,
  // which the grid scan finds feasible: still no equalisation solve, no "no start converged").
  for (const double crossing_deg : {0.5, 0.0}) {
    SCOPED_TRACE(crossing_deg);
    const AnalyticSurrogate rising = AnalyticSurrogate::line(25.0 - 10.0 * crossing_deg, 10.0, 1.0);
    const AnalyticSurrogate falling = AnalyticSurrogate::line(25.0 + 2.0 * crossing_deg, -2.0, 1.0);
    EqualisationProblem problem;
    problem.window = {105.0 + 1e-7, 105.0, false};
    const Optimum thin = EqualisationSolver(problem, rising, falling).run();
    EXPECT_TRUE(thin.feasible) << thin.status;
    EXPECT_EQ(thin.solve_status, SolveStatus::least_violation_reached_window) << thin.status;
    EXPECT_NE(thin.status.find("equalisation: not run"), std::string::npos) << thin.status;
    EXPECT_NEAR(thin.angle_deg, crossing_deg, 1e-6);
  }
}

// A downstream model whose gradient has the wrong sign: Ipopt uses the surrogate's gradient (no
// finite differences), cannot converge, and the result says so; the reported angle is checked
// against the window, and the grid keeps it near the true root 25/3 deg (grid step 0.034 deg).
TEST(Equalisation, FlagsAResultWhenNoStartConverges) {
  const AnalyticSurrogate down([](double x) { return 10.0 + 4.0 * x; }, [](double) { return -4.0; },
                               1.0);
  const AnalyticSurrogate up = AnalyticSurrogate::line(60.0, -2.0, 1.0);
  const Optimum o = EqualisationSolver(EqualisationProblem{}, down, up).run();
  EXPECT_EQ(o.solve_status, SolveStatus::no_start_converged) << o.status;
  EXPECT_EQ(o.status.rfind("no start converged", 0), 0u) << o.status;
  EXPECT_TRUE(o.feasible);
  EXPECT_GE(o.down.contact_N, 110.0);
  EXPECT_LE(o.up.contact_N, 180.0);
  EXPECT_NEAR(o.angle_deg, 25.0 / 3.0, 0.034);
}

TEST(Equalisation, SolveStatusSaysHowTheAngleWasObtained) {
  const AnalyticSurrogate down = paper_down(), up = paper_up();
  const EqualisationSolver solver(EqualisationProblem{}, down, up);
  const Optimum solved = solver.run();
  EXPECT_EQ(solved.solve_status, SolveStatus::solved);
  EXPECT_TRUE(solved.is_usable());
  const Optimum at = solver.at(6.0);
  EXPECT_EQ(at.solve_status, SolveStatus::evaluated_at_angle);
  EXPECT_EQ(at.status, "evaluated at angle");
  EXPECT_TRUE(at.is_usable());
  EqualisationProblem narrow;
  narrow.window = {110.0, 120.0, false};
  const Optimum infeasible = EqualisationSolver(narrow, down, up).run();
  EXPECT_EQ(infeasible.solve_status, SolveStatus::infeasible);
  EXPECT_FALSE(infeasible.is_usable());
  EXPECT_EQ(to_string(SolveStatus::no_start_converged), "no-start-converged");
}

TEST(Equalisation, PrintsNothingUnlessAskedTo) {
  const AnalyticSurrogate down = paper_down(), up = paper_up();
  ::testing::internal::CaptureStdout();
  EqualisationSolver(EqualisationProblem{}, down, up).run();
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");

  EqualisationProblem loud;
  loud.print_ipopt = true;
  ::testing::internal::CaptureStdout();
  EqualisationSolver(loud, down, up).run();
  const std::string log = ::testing::internal::GetCapturedStdout();
  EXPECT_NE(log.find("Ipopt"), std::string::npos);
  EXPECT_NE(log.find("Number of Iterations"), std::string::npos);
}

TEST(Equalisation, RejectsAnEmptyAngleRange) {
  const AnalyticSurrogate line = AnalyticSurrogate::line(0.0, 1.0, 0.0);
  EqualisationProblem problem;
  problem.angle_min_deg = 10.0;
  problem.angle_max_deg = -10.0;
  EXPECT_THROW(EqualisationSolver(problem, line, line), Error);
}

}  // namespace
}  // namespace pantopt::optimize
