#include "pantopt/optimize/detail/equalisation_functions.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "pantopt/core/error.hpp"
#include "support/analytic_surrogate.hpp"

namespace pantopt::optimize::detail {
namespace {

using pantopt::test_support::AnalyticSurrogate;

// Nonlinear models, so that a gradient from the wrong formula cannot agree with differences.
AnalyticSurrogate cubic_down() {
  return {[](double x) { return 30.0 + 4.0 * x + 0.02 * x * x * x; },
          [](double x) { return 4.0 + 0.06 * x * x; }, 4.0};
}
AnalyticSurrogate wavy_up() {
  return {[](double x) { return 100.0 - 5.0 * x + 3.0 * std::sin(x / 3.0); },
          [](double x) { return -5.0 + std::cos(x / 3.0); }, 9.0};
}

TEST(EqualisationFunctions, ObjectiveAndContactGradientsMatchCentralDifferences) {
  const EqualisationProblem problem;
  const AnalyticSurrogate down = cubic_down(), up = wavy_up();
  const EqualisationFunctions f(problem, down, up);
  const double h = 1e-5;
  for (double x : {-16.0, -7.3, 0.0, 2.5, 11.0, 16.9}) {
    const AngleState s = f.at(x), plus = f.at(x + h), minus = f.at(x - h);
    const double fd_objective = (plus.objective_N2() - minus.objective_N2()) / (2 * h);
    EXPECT_NEAR(s.objective_gradient_N2_per_deg(), fd_objective,
                1e-7 * std::max(1.0, std::abs(fd_objective)))
        << x;
    for (int d : {kDown, kUp}) {
      const double fd_contact = (f.contact_N(plus, d) - f.contact_N(minus, d)) / (2 * h);
      EXPECT_NEAR(s.direction[d].uplift_gradient_N_per_deg, fd_contact, 1e-7) << x << " " << d;
    }
  }
}

TEST(EqualisationFunctions, ContactAndViolationFollowTheWindow) {
  EqualisationProblem problem;
  problem.window = {110.0, 180.0, false};
  const AnalyticSurrogate down = AnalyticSurrogate::line(20.0, 1.0, 0.0);
  const AnalyticSurrogate up = AnalyticSurrogate::line(110.0, 0.0, 0.0);
  const EqualisationFunctions f(problem, down, up);
  const AngleState s = f.at(5.0);  // down 80 + 25 = 105 N (5 below), up 190 N (10 above)
  EXPECT_DOUBLE_EQ(f.contact_N(s, kDown), 105.0);
  EXPECT_DOUBLE_EQ(f.direction_violation_N(s, kDown), 5.0);
  EXPECT_DOUBLE_EQ(f.direction_violation_N(s, kUp), 10.0);
  EXPECT_DOUBLE_EQ(f.violation_N(s), 10.0);
  EXPECT_DOUBLE_EQ(f.violation_N(f.at(20.0)), 10.0);  // down 120 N inside, up still 190 N
}

TEST(EqualisationFunctions, PassesExtraInputsAfterTheAngle) {
  EqualisationProblem problem;
  problem.extra_inputs = {350.0};
  const AnalyticSurrogate down = AnalyticSurrogate::line(0.0, 1.0, 0.0);
  const AnalyticSurrogate up = AnalyticSurrogate::line(0.0, 1.0, 0.0);
  const EqualisationFunctions f(problem, down, up);
  f.at(3.0);
  EXPECT_EQ(down.last_input(), (std::vector<double>{3.0, 350.0}));
  EXPECT_EQ(up.last_input(), (std::vector<double>{3.0, 350.0}));
}

TEST(EqualisationFunctions, RejectsUnusableProblemsAndPredictions) {
  const AnalyticSurrogate ok = AnalyticSurrogate::line(0.0, 1.0, 0.0);
  EqualisationProblem bounds;
  bounds.angle_min_deg = 5.0;
  bounds.angle_max_deg = 5.0;
  EXPECT_THROW(EqualisationFunctions(bounds, ok, ok), Error);
  EqualisationProblem window;
  window.window = {180.0, 110.0, false};
  EXPECT_THROW(EqualisationFunctions(window, ok, ok), Error);
  EqualisationProblem starts;
  starts.starts = 0;
  EXPECT_THROW(EqualisationFunctions(starts, ok, ok), Error);

  const EqualisationProblem problem;
  const AnalyticSurrogate nan_model([](double) { return std::nan(""); }, [](double) { return 0.0; },
                                    0.0);
  const EqualisationFunctions f(problem, ok, nan_model);
  try {
    f.at(1.0);
    FAIL() << "a NaN prediction must throw";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("upstream surrogate at angle 1 deg"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace pantopt::optimize::detail
