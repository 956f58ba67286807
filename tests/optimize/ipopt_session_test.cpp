#include "pantopt/optimize/detail/ipopt_solve.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/analytic_surrogate.hpp"

namespace pantopt::optimize::detail {
namespace {

using pantopt::test_support::AnalyticSurrogate;

// m_down - m_up = 0.02 x^3 + 9 x - 3 sin(x/3) - 70: one root near 7.18 deg, inside the window.
AnalyticSurrogate cubic_down() {
  return {[](double x) { return 30.0 + 4.0 * x + 0.02 * x * x * x; },
          [](double x) { return 4.0 + 0.06 * x * x; }, 1.0};
}
AnalyticSurrogate wavy_up() {
  return {[](double x) { return 100.0 - 5.0 * x + 3.0 * std::sin(x / 3.0); },
          [](double x) { return -5.0 + std::cos(x / 3.0); }, 1.0};
}

// The Hessian (second derivatives by differences of the exact gradients) makes each step a
// Newton step: from a start a grid step (0.034 deg) off the root, and from the far bound.
TEST(IpoptSession, ConvergesInFewIterationsWithTheHessian) {
  const EqualisationProblem problem;
  const AnalyticSurrogate down = cubic_down(), up = wavy_up();
  const EqualisationFunctions f(problem, down, up);
  IpoptSession ipopt(f, {false, 1.0 / 100.0});
  const SolveOutcome near = ipopt.solve_equalisation(7.2);
  EXPECT_EQ(near.status, "Solve_Succeeded");
  EXPECT_TRUE(near.converged);
  EXPECT_LE(near.iterations, 15);
  EXPECT_NEAR(f.at(near.angle_deg).mismatch_N(), 0.0, 1e-6);
  const SolveOutcome far = ipopt.solve_equalisation(-16.0);
  EXPECT_TRUE(far.converged) << far.status;
  EXPECT_LE(far.iterations, 30);
  EXPECT_NEAR(far.angle_deg, near.angle_deg, 1e-7);
}

// One application re-solves the problem from each start: a start gives the same angle to the bit
// whatever was solved before it (also after the least-violation problem took the application).
TEST(IpoptSession, ReSolvingFromAStartRepeatsItsResult) {
  const EqualisationProblem problem;
  const AnalyticSurrogate down = cubic_down(), up = wavy_up();
  const EqualisationFunctions f(problem, down, up);
  IpoptSession first(f, {false, 1.0 / 100.0});
  const SolveOutcome alone = first.solve_equalisation(3.0);
  IpoptSession second(f, {false, 1.0 / 100.0});
  second.solve_equalisation(-12.0);
  second.solve_least_violation(0.0);
  second.solve_equalisation(14.0);
  const SolveOutcome after = second.solve_equalisation(3.0);
  EXPECT_EQ(after.status, alone.status);
  EXPECT_EQ(after.iterations, alone.iterations);
  EXPECT_EQ(after.angle_deg, alone.angle_deg);
}

}  // namespace
}  // namespace pantopt::optimize::detail
