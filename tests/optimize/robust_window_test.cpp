// The robust window (EqualisationProblem::robust_k = K): mean contact +/- K predictive sd held
// inside the window, on surrogates whose answers are known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "optimize/varying_sd_surrogate.hpp"
#include "pantopt/optimize/equalisation.hpp"

namespace pantopt::optimize {
namespace {

using pantopt::test_support::VaryingSdSurrogate;

// Contacts 100 + 6x (sd 1) and 130 + 3x (sd 2 + 0.1x) in 110-150 N: the mismatch 3x - 30 is
// smallest at the largest angle the upper limit allows. Mean: 130 + 3x = 150 at 20/3 deg.
// K = 2: 130 + 3x + 2 (2 + 0.1x) = 150 at 16 / 3.2 = 5 deg (downstream 100 + 6x +/- 2 stays
// inside there: 130 +/- 2 N).
TEST(RobustWindow, KTwoMovesTheOptimumOntoTheShiftedUpperLimit) {
  const VaryingSdSurrogate down = VaryingSdSurrogate::line_with_sd(20.0, 6.0, 1.0, 0.0);
  const VaryingSdSurrogate up = VaryingSdSurrogate::line_with_sd(50.0, 3.0, 2.0, 0.1);
  EqualisationProblem problem;
  problem.window = {110.0, 150.0, false};

  const Optimum mean = EqualisationSolver(problem, down, up).run();
  EXPECT_EQ(mean.status, "Solve_Succeeded");
  EXPECT_NEAR(mean.angle_deg, 20.0 / 3.0, 1e-6);
  EXPECT_EQ(mean.active_constraints, std::vector<std::string>{"upstream contact <= 150 N"});

  problem.robust_k = 2.0;
  const Optimum robust = EqualisationSolver(problem, down, up).run();
  EXPECT_EQ(robust.status, "Solve_Succeeded");
  EXPECT_TRUE(robust.feasible);
  EXPECT_TRUE(robust.is_usable());
  EXPECT_NEAR(robust.angle_deg, 5.0, 1e-6);
  EXPECT_NEAR(robust.up.contact_N, 145.0, 1e-5);  // the mean
  EXPECT_NEAR(robust.up.uplift_sd_N, 2.5, 1e-7);
  EXPECT_NEAR(robust.up.contact_N + 2.0 * robust.up.uplift_sd_N, 150.0, 1e-5);
  EXPECT_LE(robust.up.contact_N + 2.0 * robust.up.uplift_sd_N, 150.0 + 1e-6);
  EXPECT_EQ(robust.active_constraints,
            std::vector<std::string>{"upstream contact + 2 sd <= 150 N (robust K=2)"});
  EXPECT_TRUE(robust.broken_limits.empty());
  // Only the window moves: the root's sd is the same formula (the mismatch slope is 3 N/deg).
  EXPECT_NEAR(robust.root_sd_deg, std::sqrt(1.0 + 2.5 * 2.5) / 3.0, 1e-9);
}

// Contacts 100 + 6x (sd 1) and 120 + 2x (sd 2 - 0.1x) in 135-200 N: equal at 5 deg (130 N, below
// the window); the mismatch 4x - 20 grows with x, so the answer is the smallest angle the lower
// limits allow. Mean: upstream 120 + 2x = 135 at 7.5 deg. K = 2: 120 + 2x - 2 (2 - 0.1x) = 135 at
// 19 / 2.2 deg; downstream 100 + 6x - 2 >= 135 from 37/6 deg, below that.
TEST(RobustWindow, KTwoMovesTheOptimumOntoTheShiftedLowerLimit) {
  const VaryingSdSurrogate down = VaryingSdSurrogate::line_with_sd(20.0, 6.0, 1.0, 0.0);
  const VaryingSdSurrogate up = VaryingSdSurrogate::line_with_sd(40.0, 2.0, 2.0, -0.1);
  EqualisationProblem problem;
  problem.window = {135.0, 200.0, false};
  EXPECT_NEAR(EqualisationSolver(problem, down, up).run().angle_deg, 7.5, 1e-6);

  problem.robust_k = 2.0;
  const Optimum robust = EqualisationSolver(problem, down, up).run();
  EXPECT_EQ(robust.status, "Solve_Succeeded");
  EXPECT_TRUE(robust.feasible);
  EXPECT_NEAR(robust.angle_deg, 19.0 / 2.2, 1e-6);
  EXPECT_NEAR(robust.up.contact_N - 2.0 * robust.up.uplift_sd_N, 135.0, 1e-5);
  EXPECT_EQ(robust.active_constraints,
            std::vector<std::string>{"upstream contact - 2 sd >= 135 N (robust K=2)"});
}

// Contacts 120 + 5x and 200 - 5x (sd 3 each) cross at 160 N (8 deg), inside 110-165 N. With K = 2
// mean + 6 N breaks 165 N wherever the two meet, by 1 + 5 |x - 8| N at the larger: infeasible,
// least violation 1 N at 8 deg.
TEST(RobustWindow, KTwoCanMakeAFeasibleRootInfeasible) {
  const VaryingSdSurrogate down = VaryingSdSurrogate::line_with_sd(40.0, 5.0, 3.0, 0.0);
  const VaryingSdSurrogate up = VaryingSdSurrogate::line_with_sd(120.0, -5.0, 3.0, 0.0);
  EqualisationProblem problem;
  problem.window = {110.0, 165.0, false};
  const Optimum mean = EqualisationSolver(problem, down, up).run();
  EXPECT_TRUE(mean.feasible);
  EXPECT_NEAR(mean.angle_deg, 8.0, 1e-6);

  problem.robust_k = 2.0;
  const EqualisationSolver solver(problem, down, up);
  const Optimum robust = solver.run();
  EXPECT_FALSE(robust.feasible);
  EXPECT_EQ(robust.solve_status, SolveStatus::infeasible) << robust.status;
  EXPECT_NEAR(robust.angle_deg, 8.0, 1e-6);
  EXPECT_NEAR(robust.violation_N, 1.0, 1e-6);
  ASSERT_EQ(robust.broken_limits.size(), 2u);
  EXPECT_EQ(robust.broken_limits[0].message,
            "downstream contact + 2 sd 166.0 N > 165 N by 1 N (robust K=2)");
  EXPECT_EQ(robust.broken_limits[1].message,
            "upstream contact + 2 sd 166.0 N > 165 N by 1 N (robust K=2)");
  // The numbers are those of the robust window: mean 160 N + 2 sd = 166 N against 165 N.
  for (const BrokenLimit& b : robust.broken_limits) {
    EXPECT_EQ(b.limit, WindowSide::max) << b.message;
    EXPECT_NEAR(b.contact_N, 166.0, 1e-6) << b.message;
    EXPECT_DOUBLE_EQ(b.limit_N, 165.0) << b.message;
    EXPECT_NEAR(b.by_N, 1.0, 1e-6) << b.message;
  }
  EXPECT_EQ(robust.broken_limits[0].direction, Direction::downstream);
  EXPECT_EQ(robust.broken_limits[1].direction, Direction::upstream);
  // The check at a given angle uses the same robust window.
  EqualisationProblem mean_window = problem;
  mean_window.robust_k = 0.0;
  EXPECT_TRUE(EqualisationSolver(mean_window, down, up).at(8.0).feasible);
  EXPECT_FALSE(solver.at(8.0).feasible);
}

// K = 0 is the default and the problem of today: the same angle and texts, bit for bit, as a
// problem that never mentions robust_k.
TEST(RobustWindow, KZeroIsTheMeanWindow) {
  const VaryingSdSurrogate down = VaryingSdSurrogate::line_with_sd(20.0, 6.0, 6.0, 0.3);
  const VaryingSdSurrogate up = VaryingSdSurrogate::line_with_sd(50.0, 3.0, 1.0, 0.1);
  EqualisationProblem plain;
  plain.window = {110.0, 150.0, false};
  EqualisationProblem zero = plain;
  zero.robust_k = 0.0;
  const Optimum a = EqualisationSolver(plain, down, up).run();
  const Optimum b = EqualisationSolver(zero, down, up).run();
  EXPECT_EQ(a.angle_deg, b.angle_deg);
  EXPECT_EQ(a.up.contact_N, b.up.contact_N);
  EXPECT_EQ(a.active_constraints, b.active_constraints);
  EXPECT_NEAR(a.up.contact_N, 150.0, 1e-5);  // the mean on the limit, the sd ignored
}

}  // namespace
}  // namespace pantopt::optimize
