#include "pantopt/optimize/detail/ipopt_solve.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>

#include "pantopt/core/error.hpp"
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
  IpoptSession ipopt(f, {false, 1.0 / 100.0, {}});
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
  IpoptSession first(f, {false, 1.0 / 100.0, {}});
  const SolveOutcome alone = first.solve_equalisation(3.0);
  IpoptSession second(f, {false, 1.0 / 100.0, {}});
  second.solve_equalisation(-12.0);
  second.solve_least_violation(0.0);
  second.solve_equalisation(14.0);
  const SolveOutcome after = second.solve_equalisation(3.0);
  EXPECT_EQ(after.status, alone.status);
  EXPECT_EQ(after.iterations, alone.iterations);
  EXPECT_EQ(after.angle_deg, alone.angle_deg);
}

// A solve that fails before Ipopt's algorithm (here: a linear solver this Ipopt cannot load) is
// an outcome, not an exception, and the next start begins with a fresh problem: re-solving the
// old one would throw INVALID_WARMSTART.
TEST(IpoptSession, ASolveThatCannotStartIsAnOutcomeAndTheNextStartsAfresh) {
  const EqualisationProblem problem;
  const AnalyticSurrogate down = cubic_down(), up = wavy_up();
  const EqualisationFunctions f(problem, down, up);
  IpoptSettings settings{false, 1.0 / 100.0, {{"linear_solver", "ma27"}}};
  IpoptSession ipopt(f, settings);
  for (double start_deg : {3.0, -5.0}) {
    const SolveOutcome o = ipopt.solve_equalisation(start_deg);
    if (o.converged) GTEST_SKIP() << "this Ipopt loads HSL's ma27: nothing fails to start";
    EXPECT_FALSE(o.converged);
    EXPECT_EQ(o.status, "Invalid_Option");
    EXPECT_EQ(o.angle_deg, start_deg);
    EXPECT_EQ(o.iterations, 0);
  }
}

// An option Ipopt does not know, or a value it does not accept, stops the session at once with
// the option named.
TEST(IpoptSession, AnOptionIpoptRefusesIsAnErrorNamingIt) {
  const EqualisationProblem problem;
  const AnalyticSurrogate down = cubic_down(), up = wavy_up();
  const EqualisationFunctions f(problem, down, up);
  for (const auto& [name, value] :
       {std::pair<std::string, std::string>{"no_such_option", "yes"}, {"mu_strategy", "bogus"}}) {
    try {
      IpoptSession ipopt(f, {false, 1.0, {{name, value}}});
      ADD_FAILURE() << name << " was accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(name + " = \"" + value + "\""), std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace pantopt::optimize::detail
