#include "pantopt/optimize/detail/grid_starts.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "pantopt/optimize/detail/ipopt_solve.hpp"
#include "pantopt/optimize/equalisation.hpp"
#include "support/analytic_surrogate.hpp"

namespace pantopt::optimize::detail {
namespace {

using pantopt::test_support::AnalyticSurrogate;

// down = up + D; static uplift 0 so contact = uplift; angles -10..10 deg.
EqualisationProblem wide_problem(double max_N) {
  EqualisationProblem problem;
  problem.angle_min_deg = -10.0;
  problem.angle_max_deg = 10.0;
  problem.static_uplift_N = 0.0;
  problem.window = {-1e4, max_N, false};
  return problem;
}

std::vector<double> starts_for(const EqualisationProblem& problem, const AnalyticSurrogate& down,
                               const AnalyticSurrogate& up, int limit) {
  const EqualisationFunctions f(problem, down, up);
  std::vector<double> angles;
  for (int i = -10; i <= 10; ++i) angles.push_back(i);
  return grid_starts(f, f.at_all(angles), limit);
}

// D = x^2 - 9: roots at -3 (up 130 N, outside max 120 N) and 3 (up 70 N): the feasible one first.
TEST(GridStarts, InsideTheWindowFirst) {
  const AnalyticSurrogate up = AnalyticSurrogate::line(100.0, -10.0, 1.0);
  const AnalyticSurrogate down{[](double x) { return 100.0 - 10.0 * x + x * x - 9.0; },
                               [](double x) { return -10.0 + 2.0 * x; }, 1.0};
  EXPECT_EQ(starts_for(wide_problem(120.0), down, up, 5), (std::vector<double>{3.0, -3.0}));
  EXPECT_EQ(starts_for(wide_problem(1e4), down, up, 5), (std::vector<double>{-3.0, 3.0}));
}

// D = x^3 - 13x + 20: a local minimum of D^2 at 2 (D = 2) before the root's neighbour -4 (D = 8),
// by objective; `limit` keeps the best.
TEST(GridStarts, ThenByObjectiveAtMostLimit) {
  const AnalyticSurrogate up = AnalyticSurrogate::line(100.0, 0.0, 1.0);
  const AnalyticSurrogate down{[](double x) { return 100.0 + x * x * x - 13.0 * x + 20.0; },
                               [](double x) { return 3.0 * x * x - 13.0; }, 1.0};
  EXPECT_EQ(starts_for(wide_problem(1e4), down, up, 5), (std::vector<double>{2.0, -4.0}));
  EXPECT_EQ(starts_for(wide_problem(1e4), down, up, 1), (std::vector<double>{2.0}));
}

// D = 5 everywhere: one start for the plateau, its first angle (never empty).
TEST(GridStarts, OneAnglePerPlateau) {
  const AnalyticSurrogate up = AnalyticSurrogate::line(100.0, 0.0, 1.0);
  const AnalyticSurrogate down = AnalyticSurrogate::line(105.0, 0.0, 1.0);
  EXPECT_EQ(starts_for(wide_problem(1e4), down, up, 5), (std::vector<double>{-10.0}));
}

// D = 1 up to 0 deg, then 1 - 4x: the sign change between 0 and 1 gives 0 (nearer zero), not a
// local minimum of D^2 (equal to its left neighbour); the plateau gives -10.
TEST(GridStarts, TheSignChangeNeighbourNearerZero) {
  const AnalyticSurrogate up = AnalyticSurrogate::line(100.0, 0.0, 1.0);
  const AnalyticSurrogate down{[](double x) { return 101.0 - (x > 0.0 ? 4.0 * x : 0.0); },
                               [](double x) { return x > 0.0 ? -4.0 : 0.0; }, 1.0};
  EXPECT_EQ(starts_for(wide_problem(1e4), down, up, 5), (std::vector<double>{-10.0, 0.0}));
}

// Gauss-Newton (2 D'^2 alone) vanishes at a local minimum of |D|: from next to the one of
// D = -x^3 + 13x + 18.1 at -2.08 deg (D = 0.06, away from any root) the exact Hessian takes 12
// and 11 iterations from -2.0 and -2.3 deg; Gauss-Newton took 170 and 21 and ended more than
// 1e-4 deg from it.
TEST(IpoptHessian, NextToALocalMinimumOfTheMismatch) {
  const EqualisationProblem problem = wide_problem(1e4);
  const AnalyticSurrogate up = AnalyticSurrogate::line(100.0, 0.0, 1.0);
  const AnalyticSurrogate down{[](double x) { return 100.0 - x * x * x + 13.0 * x + 18.1; },
                               [](double x) { return -3.0 * x * x + 13.0; }, 1.0};
  const EqualisationFunctions f(problem, down, up);
  IpoptSession ipopt(f, {false, 1.0 / 400.0, {}});
  for (double start : {-2.0, -2.3}) {
    const SolveOutcome o = ipopt.solve_equalisation(start);
    EXPECT_TRUE(o.converged) << o.status;
    EXPECT_NEAR(o.angle_deg, -std::sqrt(13.0 / 3.0), 1e-4);
    EXPECT_LE(o.iterations, 12);
  }
}

long solves_in(const EqualisationProblem& problem, const AnalyticSurrogate& down,
               const AnalyticSurrogate& up, Optimum& o) {
  const long before = IpoptSession::equalisation_solves_in_process();
  o = EqualisationSolver(problem, down, up).run();
  return IpoptSession::equalisation_solves_in_process() - before;
}

// D = -x^3 + 13x + 18.1: the first start (-2.08, D^2 = 0.0035 below the root's 4.16, 0.036)
// converges to the local minimum of |D| at -2.08 deg (D = 0.06), not a root: the second start
// reaches the root near 4.16 deg and ends the starts. From angle_min the solve ends at the local
// minimum too.
TEST(EqualisationStarts, ALocalMinimumDoesNotEndTheStarts) {
  const AnalyticSurrogate up = AnalyticSurrogate::line(100.0, 0.0, 1.0);
  const AnalyticSurrogate down{[](double x) { return 100.0 - x * x * x + 13.0 * x + 18.1; },
                               [](double x) { return -3.0 * x * x + 13.0; }, 1.0};
  Optimum o;
  EXPECT_EQ(solves_in(wide_problem(1e4), down, up, o), 2);
  EXPECT_NEAR(o.mismatch_N, 0.0, 1e-6);
  EXPECT_GT(o.angle_deg, 4.1);
  EXPECT_LT(o.angle_deg, 4.2);
}

// D = x^2 - 9.1 (both roots feasible, off the grid): the first start converges to a root and the
// other is never solved; with starts = 1 one solve and no safeguard.
TEST(EqualisationStarts, TheFirstRootEndsTheStarts) {
  const AnalyticSurrogate up = AnalyticSurrogate::line(100.0, -10.0, 1.0);
  const AnalyticSurrogate down{[](double x) { return 100.0 - 10.0 * x + x * x - 9.1; },
                               [](double x) { return -10.0 + 2.0 * x; }, 1.0};
  EqualisationProblem problem = wide_problem(1e4);
  Optimum o;
  EXPECT_EQ(solves_in(problem, down, up, o), 1);
  EXPECT_NEAR(std::abs(o.angle_deg), std::sqrt(9.1), 1e-6);
  problem.starts = 1;
  EXPECT_EQ(solves_in(problem, down, up, o), 1);
  EXPECT_NEAR(std::abs(o.angle_deg), std::sqrt(9.1), 1e-6);
}

// The Hessian's constraint terms: a curved active limit (max 150 N, up = 30 + 2x + 0.3x^2,
// down = up - (x - 12)) from 5 deg takes 8 iterations with them (10 without, 11 with their sign
// flipped).
TEST(IpoptHessian, CurvedActiveLimitInFewIterations) {
  EqualisationProblem problem;
  problem.window.max_N = 150.0;
  const AnalyticSurrogate up{[](double x) { return 30.0 + 2.0 * x + 0.3 * x * x; },
                             [](double x) { return 2.0 + 0.6 * x; }, 1.0};
  const AnalyticSurrogate down{[](double x) { return 30.0 + 2.0 * x + 0.3 * x * x - (x - 12.0); },
                               [](double x) { return 1.0 + 0.6 * x; }, 1.0};
  const EqualisationFunctions f(problem, down, up);
  IpoptSession ipopt(f, {false, 1.0, {}});
  const SolveOutcome o = ipopt.solve_equalisation(5.0);
  EXPECT_TRUE(o.converged) << o.status;
  EXPECT_LE(o.iterations, 8);
}

}  // namespace
}  // namespace pantopt::optimize::detail
