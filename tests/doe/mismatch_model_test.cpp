// MismatchModel and StopReason: the mismatch of two lines with the extra inputs appended; the
// stop codes and sentences `pantopt run` prints.
#include "pantopt/doe/mismatch_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "pantopt/doe/stop_reason.hpp"
#include "support/analytic_surrogate.hpp"

namespace pantopt::doe {
namespace {

using test_support::AnalyticSurrogate;

TEST(MismatchModel, GivesMeanSdAndSlopeOfDownMinusUp) {
  AnalyticSurrogate down = AnalyticSurrogate::line(10.0, 4.0, 4.0);
  AnalyticSurrogate up = AnalyticSurrogate::line(40.0, -2.0, 9.0);
  down.set_noise_variance(1.0);
  up.set_noise_variance(3.0);
  const MismatchModel mismatch(down, up, {350.0});
  const auto p = mismatch.predict(6.0);
  EXPECT_DOUBLE_EQ(p.mean_N, 34.0 - 28.0);
  EXPECT_DOUBLE_EQ(p.sd_N, std::sqrt(13.0));
  EXPECT_DOUBLE_EQ(p.slope_N_per_deg, 6.0);
  EXPECT_EQ(down.last_input(), (std::vector<double>{6.0, 350.0}));
  EXPECT_EQ(mismatch.input(1.5), (std::vector<double>{1.5, 350.0}));
  EXPECT_DOUBLE_EQ(mismatch.noise_sd_N(), 2.0);
}

TEST(StopReason, EachCodeHasItsSentence) {
  EXPECT_EQ(stop_message(StopReason::verified, 4.75, 30), "verified: evaluated at 4.750000 deg");
  EXPECT_EQ(stop_message(StopReason::verified_least_violating, -1.5, 30),
            "verified: evaluated at -1.500000 deg (least-violating angle)");
  EXPECT_EQ(stop_message(StopReason::budget_spent, 0.0, 30),
            "evaluation budget of 30 spent before the optimum was verified");
  EXPECT_EQ(stop_message(StopReason::nothing_left_to_evaluate, 0.0, 30),
            "no angle left to evaluate: the surrogates are certain everywhere, but the estimate "
            "is not verified");
  EXPECT_EQ(stop_message(StopReason::proposals_already_evaluated, 0.0, 30),
            "the proposed angles were all evaluated already");
  EXPECT_EQ(to_string(StopReason::verified_least_violating), "verified-least-violating");
  EXPECT_EQ(to_string(StopReason::budget_spent), "budget-spent");
}

}  // namespace
}  // namespace pantopt::doe
