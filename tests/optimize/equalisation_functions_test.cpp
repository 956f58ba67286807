#include "pantopt/optimize/detail/equalisation_functions.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "optimize/varying_sd_surrogate.hpp"
#include "pantopt/core/error.hpp"
#include "support/analytic_surrogate.hpp"

namespace pantopt::optimize::detail {
namespace {

using pantopt::test_support::AnalyticSurrogate;
using pantopt::test_support::VaryingSdSurrogate;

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

// Means and sds both nonlinear, so that d sd/dx = (d s2/dx) / 2 sd from the wrong formula cannot
// agree with differences.
TEST(EqualisationFunctions, RobustWindowGradientsMatchCentralDifferences) {
  EqualisationProblem problem;
  problem.robust_k = 2.0;
  const VaryingSdSurrogate down([](double x) { return 30.0 + 4.0 * x + 0.02 * x * x * x; },
                                [](double x) { return 4.0 + 0.06 * x * x; },
                                [](double x) { return 2.0 + std::sin(x / 4.0); },
                                [](double x) { return std::cos(x / 4.0) / 4.0; });
  const VaryingSdSurrogate up([](double x) { return 100.0 - 5.0 * x; }, [](double) { return -5.0; },
                              [](double x) { return 0.5 + 0.01 * x * x; },
                              [](double x) { return 0.02 * x; });
  const EqualisationFunctions f(problem, down, up);
  const double h = 1e-5;
  for (double x : {-16.0, -7.3, 0.0, 2.5, 11.0, 16.9}) {
    const AngleState s = f.at(x), plus = f.at(x + h), minus = f.at(x - h);
    for (int d : {kDown, kUp}) {
      const double fd_lower = (f.lower_contact_N(plus, d) - f.lower_contact_N(minus, d)) / (2 * h);
      const double fd_upper = (f.upper_contact_N(plus, d) - f.upper_contact_N(minus, d)) / (2 * h);
      EXPECT_NEAR(f.lower_contact_gradient_N_per_deg(s, d), fd_lower, 1e-7) << x << " " << d;
      EXPECT_NEAR(f.upper_contact_gradient_N_per_deg(s, d), fd_upper, 1e-7) << x << " " << d;
      // The sd term itself, not only the mean's slope.
      const double sd = s.direction[d].uplift_sd_N();
      EXPECT_NEAR(f.upper_contact_N(s, d) - f.lower_contact_N(s, d), 4.0 * sd, 1e-12);
    }
    EXPECT_NEAR(f.lower_contact_N(s, kDown),
                80.0 + down.predict({x}).mean - 2.0 * (2.0 + std::sin(x / 4.0)), 1e-12);
  }
}

TEST(EqualisationFunctions, RobustWindowAtKZeroIsTheMeanContactExactly) {
  const VaryingSdSurrogate down = VaryingSdSurrogate::line_with_sd(20.0, 1.5, 4.0, 0.2);
  const VaryingSdSurrogate up = VaryingSdSurrogate::line_with_sd(60.0, -2.0, 1.0, -0.05);
  const EqualisationProblem problem;  // robust_k = 0
  const EqualisationFunctions f(problem, down, up);
  for (double x : {-12.0, 0.3, 7.0}) {
    const AngleState s = f.at(x);
    for (int d : {kDown, kUp}) {
      EXPECT_EQ(f.lower_contact_N(s, d), f.contact_N(s, d));
      EXPECT_EQ(f.upper_contact_N(s, d), f.contact_N(s, d));
      EXPECT_EQ(f.lower_contact_gradient_N_per_deg(s, d), s.direction[d].uplift_gradient_N_per_deg);
      EXPECT_EQ(f.upper_contact_gradient_N_per_deg(s, d), s.direction[d].uplift_gradient_N_per_deg);
    }
  }
}

TEST(EqualisationFunctions, RobustWindowViolationAndZeroSdGuard) {
  EqualisationProblem problem;
  problem.window = {110.0, 180.0, false};
  problem.robust_k = 2.0;
  // sd |x|: zero at 0 deg, where d sd/dx is taken as 0 rather than 0/0.
  const VaryingSdSurrogate down([](double x) { return 20.0 + x; }, [](double) { return 1.0; },
                                [](double x) { return std::abs(x); },
                                [](double x) { return x < 0.0 ? -1.0 : 1.0; });
  const AnalyticSurrogate up = AnalyticSurrogate::line(95.0, 0.0, 4.0);  // contact 175 N, sd 2
  const EqualisationFunctions f(problem, down, up);
  const AngleState zero = f.at(0.0);
  EXPECT_EQ(zero.direction[kDown].uplift_sd_gradient_N_per_deg(), 0.0);
  EXPECT_EQ(f.lower_contact_gradient_N_per_deg(zero, kDown), 1.0);
  // Down 80 + 20 = 100 N (10 below); up 175 + 2 * 2 = 179 N, inside.
  EXPECT_DOUBLE_EQ(f.direction_violation_N(zero, kDown), 10.0);
  EXPECT_DOUBLE_EQ(f.direction_violation_N(zero, kUp), 0.0);
  // At 15 deg: down 115 - 2 * 15 = 85 N, 25 below.
  EXPECT_DOUBLE_EQ(f.direction_violation_N(f.at(15.0), kDown), 25.0);
  EqualisationProblem three = problem;
  three.robust_k = 3.0;  // up 175 + 6 = 181 N: 1 above
  const EqualisationFunctions g(three, down, up);
  EXPECT_DOUBLE_EQ(g.direction_violation_N(g.at(15.0), kUp), 1.0);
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
  // A window that is not finite is refused; an empty one (min above max) is a problem no angle
  // satisfies, which the solver answers (Equalisation.AnEmptyWindowIsAnsweredByTheLeastViolation).
  EqualisationProblem window;
  window.window = {110.0, std::numeric_limits<double>::infinity(), false};
  EXPECT_THROW(EqualisationFunctions(window, ok, ok), Error);
  window.window = {std::nan(""), 180.0, false};
  EXPECT_THROW(EqualisationFunctions(window, ok, ok), Error);
  window.window = {180.0, 110.0, false};
  EXPECT_NO_THROW(EqualisationFunctions(window, ok, ok));
  EqualisationProblem starts;
  starts.starts = 0;
  EXPECT_THROW(EqualisationFunctions(starts, ok, ok), Error);
  for (double k : {-1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    EqualisationProblem robust;
    robust.robust_k = k;
    try {
      EqualisationFunctions(robust, ok, ok);
      FAIL() << "robust_k " << k << " must be refused";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("robust_k"), std::string::npos) << e.what();
    }
  }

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
