// verify(), branch by branch, on straight-line surrogates whose mismatch D = U_down - U_up is
// known in closed form: down 10 + 4x, up 40 - 2x, so D = -30 + 6x, root 5 deg, slope 6 N/deg.
#include "pantopt/doe/verification.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "support/analytic_surrogate.hpp"

namespace pantopt::doe {
namespace {

using test_support::AnalyticSurrogate;

constexpr double kTol = 0.05;

struct Lines {
  AnalyticSurrogate down = AnalyticSurrogate::line(10.0, 4.0, 1.0);
  AnalyticSurrogate up = AnalyticSurrogate::line(40.0, -2.0, 1.0);
  double down_at(double x) const { return down.mean(x); }
  double up_at(double x) const { return up.mean(x); }
  // The evaluated pair at x: the lines' values, the downstream one offset by extra_down_N.
  EvaluatedPairs pair_at(double x, double extra_down_N = 0.0) const {
    return {{x, {down_at(x) + extra_down_N, up_at(x)}}};
  }
};

// A feasible estimate in an open window (no limit active), as the solver would report it.
optimize::Optimum estimate_at(double angle_deg, double root_sd_deg) {
  optimize::Optimum o;
  o.angle_deg = angle_deg;
  o.feasible = true;
  o.root_sd_deg = root_sd_deg;
  o.window = {0.0, 1000.0, false};
  o.down.contact_N = 500.0;
  o.up.contact_N = 500.0;
  return o;
}

optimize::EqualisationProblem open_window() {
  optimize::EqualisationProblem p;
  p.window = {0.0, 1000.0, false};
  return p;
}

TEST(Verification, AFeasibleEstimateIsVerifiedByTheNearestEvaluatedAngle) {
  const Lines lines;
  const MismatchModel mismatch(lines.down, lines.up, {});
  EvaluatedPairs pairs = lines.pair_at(5.01);
  pairs[2.0] = {lines.down_at(2.0), lines.up_at(2.0)};
  const auto v = verify(estimate_at(5.0, 0.01), pairs, mismatch, open_window(), kTol);
  EXPECT_EQ(v.verdict, VerificationVerdict::verified);
  ASSERT_TRUE(v.verified());
  EXPECT_DOUBLE_EQ(*v.angle_deg, 5.01);
  EXPECT_DOUBLE_EQ(v.uplifts_N[0], lines.down_at(5.01));
  EXPECT_DOUBLE_EQ(v.uplifts_N[1], lines.up_at(5.01));
  // |c - estimate| = 0.01 deg and the evaluated mismatch 0.06 N over the slope 6 N/deg = 0.01 deg.
  EXPECT_NEAR(v.error_deg, 0.01, 1e-9);
  EXPECT_EQ(v.noise_floor_deg, 0.0);
  EXPECT_EQ(v.accepted_sd_deg, 0.5 * kTol);  // two sds within the tolerance
}

TEST(Verification, ACandidateBeyondToleranceIsRejected) {
  const Lines lines;
  const MismatchModel mismatch(lines.down, lines.up, {});
  const auto v = verify(estimate_at(5.0, 0.01), lines.pair_at(5.06), mismatch, open_window(), kTol);
  EXPECT_EQ(v.verdict, VerificationVerdict::candidate_too_far);
  EXPECT_FALSE(v.verified());
  EXPECT_EQ(unverified_note(v, estimate_at(5.0, 0.01), kTol),
            "; the last check: no angle within the tolerance 0.05 deg of the estimate 5 deg was "
            "evaluated in both directions");
}

// Contact = 80 N static + uplift: 110 N in both directions at the root, 5 deg; the window's upper
// limit of 110.1 N is broken downstream from 5.025 deg on (110 + 4 (x - 5) N).
optimize::EqualisationProblem window_up_to_110_1() {
  optimize::EqualisationProblem p;
  p.static_uplift_N = 80.0;
  p.window = {0.0, 110.1, false};
  return p;
}

TEST(Verification, AnEvaluatedAngleOutsideTheWindowDoesNotVerifyAFeasibleEstimate) {
  const Lines lines;
  const MismatchModel mismatch(lines.down, lines.up, {});
  // 5.03 deg lies within tolerance of the estimate, but its downstream contact is 110.12 N.
  const auto outside =
      verify(estimate_at(5.0, 0.01), lines.pair_at(5.03), mismatch, window_up_to_110_1(), kTol);
  EXPECT_EQ(outside.verdict, VerificationVerdict::candidate_outside_window);
  EXPECT_FALSE(outside.verified());
  // A farther evaluated angle inside the window verifies it: 4.965 deg, contacts 109.86 / 110.07 N.
  EvaluatedPairs pairs = lines.pair_at(5.03);
  pairs[4.965] = {lines.down_at(4.965), lines.up_at(4.965)};
  const auto v = verify(estimate_at(5.0, 0.01), pairs, mismatch, window_up_to_110_1(), kTol);
  EXPECT_EQ(v.verdict, VerificationVerdict::verified);
  ASSERT_TRUE(v.verified());
  EXPECT_DOUBLE_EQ(*v.angle_deg, 4.965);
  // An evaluated angle beyond the problem's angle bounds (an imported row) is not a candidate.
  optimize::EqualisationProblem narrow = window_up_to_110_1();
  narrow.angle_max_deg = 5.01;
  EXPECT_DOUBLE_EQ(*verify(estimate_at(5.0, 0.01), pairs, mismatch, narrow, kTol).angle_deg, 4.965);
  // In an open window the nearer one verifies.
  EXPECT_DOUBLE_EQ(*verify(estimate_at(5.0, 0.01), pairs, mismatch, open_window(), kTol).angle_deg,
                   5.03);
}

TEST(Verification, AnEvaluatedMismatchOverTheSlopeAboveToleranceIsRejected) {
  const Lines lines;
  const MismatchModel mismatch(lines.down, lines.up, {});
  // Evaluated 0.6 N off the line at the estimate itself: 0.6 / 6 = 0.1 deg > 0.05 deg. Without a
  // nugget the evaluated mismatch counts, not the surrogates' (0 there).
  const auto v =
      verify(estimate_at(5.0, 0.01), lines.pair_at(5.0, 0.6), mismatch, open_window(), kTol);
  EXPECT_EQ(v.verdict, VerificationVerdict::mismatch_too_large);
  EXPECT_FALSE(v.verified());
  ASSERT_TRUE(v.checked_deg.has_value());
  EXPECT_EQ(*v.checked_deg, 5.0);
  EXPECT_NEAR(v.error_deg, 0.1, 1e-9);
  EXPECT_EQ(unverified_note(v, estimate_at(5.0, 0.01), kTol),
            "; the last check: the evaluated angle 5 deg nearest the estimate 5 deg is 0.1 deg off "
            "by its mismatch over the slope, beyond the tolerance 0.05 deg");
  // 0.29 N / 6 = 0.048 deg is still accepted.
  const auto close =
      verify(estimate_at(5.0, 0.01), lines.pair_at(5.0, 0.29), mismatch, open_window(), kTol);
  ASSERT_TRUE(close.verified());
  EXPECT_NEAR(close.error_deg, 0.29 / 6.0, 1e-9);
}

TEST(Verification, AnEstimateAtTheRangeEndWithAMismatchThereIsRejected) {
  // The angle range cut to [-17, 3] deg (root at 5 deg): the solver's estimate sits at 3 deg,
  // evaluated there, |c - x*| = 0; the mismatch D(3) = -12 N over the slope (2 deg) decides:
  // e = max(|c - x*|, |D(c)| / |D'(c)|), never the smaller of the two.
  const Lines lines;
  const MismatchModel mismatch(lines.down, lines.up, {});
  const auto v = verify(estimate_at(3.0, 0.01), lines.pair_at(3.0), mismatch, open_window(), kTol);
  EXPECT_EQ(v.verdict, VerificationVerdict::mismatch_too_large);
  EXPECT_FALSE(v.verified());
  EXPECT_FALSE(v.angle_deg.has_value());
}

// Two root sds must lie within the tolerance (one sd let noisy answers verify two tolerances off).
TEST(Verification, ARootSdAboveHalfTheToleranceIsRejected) {
  const Lines lines;
  const MismatchModel mismatch(lines.down, lines.up, {});
  const auto v = verify(estimate_at(5.0, 0.026), lines.pair_at(5.0), mismatch, open_window(), kTol);
  EXPECT_EQ(v.verdict, VerificationVerdict::root_sd_too_large);
  EXPECT_FALSE(v.verified());
  EXPECT_EQ(v.accepted_sd_deg, 0.5 * kTol);
  // An unverified stop says which test failed, with its numbers.
  EXPECT_EQ(unverified_note(v, estimate_at(5.0, 0.026), kTol),
            "; the last check: the root sd 0.026 deg is above the 0.025 deg accepted (half the "
            "tolerance)");
  // Six decimals when three would read alike; an unbounded sd (a flat mismatch) in words.
  EXPECT_EQ(unverified_note(v, estimate_at(5.0, 0.0251), kTol),
            "; the last check: the root sd 0.025100 deg is above the 0.025000 deg accepted (half "
            "the tolerance)");
  EXPECT_EQ(unverified_note(v, estimate_at(5.0, std::numeric_limits<double>::infinity()), kTol),
            "; the last check: the root sd is unbounded (the mismatch is flat at the estimate 5 "
            "deg)");
  // Nothing evaluated in both directions at this speed.
  EXPECT_EQ(unverified_note(verify(estimate_at(5.0, 0.01), {}, mismatch, open_window(), kTol),
                            estimate_at(5.0, 0.01), kTol),
            "; the last check: no angle was evaluated in both directions at this speed");
  EXPECT_TRUE(verify(estimate_at(5.0, 0.025), lines.pair_at(5.0), mismatch, open_window(), kTol)
                  .verified());
}

TEST(Verification, NothingEvaluatedInBothDirectionsVerifiesNothing) {
  const Lines lines;
  const MismatchModel mismatch(lines.down, lines.up, {});
  const auto v = verify(estimate_at(5.0, 0.01), {}, mismatch, open_window(), kTol);
  EXPECT_EQ(v.verdict, VerificationVerdict::nothing_evaluated);
  EXPECT_FALSE(v.verified());
}

TEST(Verification, AnActiveWindowLimitSkipsTheMismatchTerm) {
  const Lines lines;
  const MismatchModel mismatch(lines.down, lines.up, {});
  // The estimate sits on the window's lower limit (downstream contact 110 N): the mismatch need
  // not vanish there, so 0.6 N (0.1 deg over the slope) does not reject it; only |c - x| counts,
  // though the pair at 5.02 deg lies just outside (upstream 80 + 40 - 2 x = 109.96 N): next to a
  // limit an evaluated angle lies on either side of it.
  optimize::EqualisationProblem problem;
  problem.window = {110.0, 180.0, false};
  auto estimate = estimate_at(5.0, 0.01);
  estimate.window = problem.window;
  estimate.down.contact_N = 110.0;
  estimate.up.contact_N = 150.0;
  const auto v = verify(estimate, lines.pair_at(5.02, 0.6), mismatch, problem, kTol);
  EXPECT_EQ(v.verdict, VerificationVerdict::verified);
  ASSERT_TRUE(v.verified());
  EXPECT_NEAR(v.error_deg, 0.02, 1e-9);
  // The same pair, no limit active: outside this window it verifies nothing; in an open one it is
  // rejected on the mismatch.
  EXPECT_EQ(
      verify(estimate_at(5.0, 0.01), lines.pair_at(5.02, 0.6), mismatch, problem, kTol).verdict,
      VerificationVerdict::candidate_outside_window);
  EXPECT_EQ(verify(estimate_at(5.0, 0.01), lines.pair_at(5.02, 0.6), mismatch, open_window(), kTol)
                .verdict,
            VerificationVerdict::mismatch_too_large);
}

// Contacts 80 + uplift in a 104-106 N window. At 1 deg the evaluated pair {30, 20} N breaks it by
// 4 N both ways; at 3 deg {35, 21} N by 9 N. Accepted: least evaluated violation (4 N) within
// the surrogates' least violation + tol x steepest slope (0.05 x 4 N/deg = 0.2 N). The lines are
// certain (variance 0): nowhere could the violation be less than theirs, 4 N at 5 deg.
struct Infeasible {
  Lines lines;
  optimize::EqualisationProblem problem;
  EvaluatedPairs pairs{{1.0, {30.0, 20.0}}, {3.0, {35.0, 21.0}}};
  Infeasible() {
    problem.window = {104.0, 106.0, false};
    lines.down = AnalyticSurrogate::line(10.0, 4.0, 0.0);
    lines.up = AnalyticSurrogate::line(40.0, -2.0, 0.0);
  }
  optimize::Optimum estimate(double violation_N) const {
    optimize::Optimum o;
    o.angle_deg = 1.2;
    o.feasible = false;
    o.violation_N = violation_N;
    o.root_sd_deg = 1.0;  // not looked at
    o.window = problem.window;
    return o;
  }
};

TEST(Verification, TheLeastViolatingEvaluatedAngleIsAcceptedWithinTheSlopeAllowance) {
  const Infeasible c;
  const MismatchModel mismatch(c.lines.down, c.lines.up, {});
  const auto v = verify(c.estimate(3.81), c.pairs, mismatch, c.problem, kTol);
  EXPECT_EQ(v.verdict, VerificationVerdict::verified);
  ASSERT_TRUE(v.verified());
  EXPECT_DOUBLE_EQ(*v.angle_deg, 1.0);
  EXPECT_DOUBLE_EQ(v.uplifts_N[0], 30.0);
  EXPECT_DOUBLE_EQ(v.uplifts_N[1], 20.0);
  EXPECT_NEAR(v.error_deg, 0.2, 1e-12);  // |1.0 - 1.2|
}

TEST(Verification, TheLeastViolatingEvaluatedAngleIsRejectedBeyondTheSlopeAllowance) {
  const Infeasible c;
  const MismatchModel mismatch(c.lines.down, c.lines.up, {});
  const auto v = verify(c.estimate(3.79), c.pairs, mismatch, c.problem, kTol);
  EXPECT_EQ(v.verdict, VerificationVerdict::violation_above_least);
  EXPECT_FALSE(v.verified());
}

// The same lines with an sd of 1 N: at 5 deg, 2 deg from the nearest evaluated pair (beyond 5 %
// of the 34 deg range), the violation could be 4 - 2 x 1 = 2 N, below the evaluated 4 N less the
// 0.2 N allowance: the least violation is not shown yet, and 5 deg is where to look.
TEST(Verification, AnUnexploredAngleThatCouldViolateLessKeepsTheLeastViolationOpen) {
  Infeasible c;
  c.lines.down = AnalyticSurrogate::line(10.0, 4.0, 1.0);
  c.lines.up = AnalyticSurrogate::line(40.0, -2.0, 1.0);
  const MismatchModel mismatch(c.lines.down, c.lines.up, {});
  const auto v = verify(c.estimate(3.81), c.pairs, mismatch, c.problem, kTol);
  EXPECT_EQ(v.verdict, VerificationVerdict::feasibility_uncertain);
  EXPECT_FALSE(v.verified());
  ASSERT_TRUE(v.explore_deg.has_value());
  EXPECT_NEAR(*v.explore_deg, 5.0, 0.1);
  // An evaluated pair there answers for it: then nothing unexplored could do better.
  c.pairs[5.0] = {c.lines.down_at(5.0), c.lines.up_at(5.0)};
  EXPECT_NE(verify(c.estimate(3.81), c.pairs, mismatch, c.problem, kTol).verdict,
            VerificationVerdict::feasibility_uncertain);
}

TEST(Verification, NoiseWidensTheViolationAllowanceByTwoNoiseSd) {
  Infeasible c;
  c.lines.down.set_noise_variance(0.005);
  c.lines.up.set_noise_variance(0.005);  // noise sd 0.1 N: allowance 0.2 + 0.2 N
  const MismatchModel mismatch(c.lines.down, c.lines.up, {});
  EXPECT_TRUE(verify(c.estimate(3.61), c.pairs, mismatch, c.problem, kTol).verified());
  EXPECT_FALSE(verify(c.estimate(3.59), c.pairs, mismatch, c.problem, kTol).verified());
}

TEST(Verification, WithANuggetTheDenoisedMismatchCountsAndTheSdAcceptanceWidens) {
  Lines lines;
  lines.down.set_noise_variance(18.0);
  lines.up.set_noise_variance(18.0);  // noise sd 6 N over the slope 6 N/deg: floor 1 deg
  const MismatchModel mismatch(lines.down, lines.up, {});
  // Evaluated 3 N off the line (0.5 deg over the slope), but the surrogates' denoised mismatch at
  // 5.01 is 0.06 N (0.01 deg); a root sd of 0.3 deg is within half the noise floor.
  const auto v =
      verify(estimate_at(5.0, 0.3), lines.pair_at(5.01, 3.0), mismatch, open_window(), kTol);
  EXPECT_NEAR(v.noise_floor_deg, 1.0, 1e-12);
  EXPECT_NEAR(v.accepted_sd_deg, 0.5, 1e-12);
  EXPECT_EQ(v.verdict, VerificationVerdict::verified);
  ASSERT_TRUE(v.verified());
  EXPECT_NEAR(v.error_deg, 0.01, 1e-9);
  EXPECT_DOUBLE_EQ(v.uplifts_N[0], lines.down_at(5.01) + 3.0);  // the evaluated values
  // Beyond half the noise floor the root sd still rejects.
  const auto beyond =
      verify(estimate_at(5.0, 0.51), lines.pair_at(5.01, 3.0), mismatch, open_window(), kTol);
  EXPECT_EQ(beyond.verdict, VerificationVerdict::root_sd_too_large);
  EXPECT_EQ(unverified_note(beyond, estimate_at(5.0, 0.51), kTol),
            "; the last check: the root sd 0.510 deg is above the 0.500 deg accepted (half the "
            "noise floor 1.000 deg, larger than the tolerance)");
  EXPECT_EQ(unverified_note(v, estimate_at(5.0, 0.3), kTol), "");  // verified: nothing to add
}

// A campaign over speeds gives the smallest floor of its speeds: the root sd is held to half of
// that (0.2 deg here), while the speed's own floor (1 deg) is still reported.
TEST(Verification, AGivenNoiseFloorSetsTheAcceptedSd) {
  Lines lines;
  lines.down.set_noise_variance(18.0);
  lines.up.set_noise_variance(18.0);  // this speed's floor: 1 deg
  const MismatchModel mismatch(lines.down, lines.up, {});
  const auto pair = lines.pair_at(5.01, 3.0);
  const auto strict = verify(estimate_at(5.0, 0.3), pair, mismatch, open_window(), kTol, 0.4);
  EXPECT_NEAR(strict.noise_floor_deg, 1.0, 1e-12);
  EXPECT_NEAR(strict.accepted_sd_deg, 0.2, 1e-12);
  EXPECT_EQ(strict.verdict, VerificationVerdict::root_sd_too_large);
  EXPECT_EQ(unverified_note(strict, estimate_at(5.0, 0.3), kTol),
            "; the last check: the root sd 0.300 deg is above the 0.200 deg accepted (half the "
            "smallest noise floor of the campaign's speeds, 0.400 deg, larger than the "
            "tolerance)");
  EXPECT_TRUE(verify(estimate_at(5.0, 0.15), pair, mismatch, open_window(), kTol, 0.4).verified());
  // The floor a campaign over speeds passes: the smallest positive one of its speeds'.
  EXPECT_EQ(smallest_noise_floor_deg({0.0, 0.7, 0.4, 0.9}), 0.4);
  EXPECT_EQ(smallest_noise_floor_deg({0.0, 0.0}), 0.0);
  // Never below half the tolerance.
  EXPECT_EQ(verify(estimate_at(5.0, 0.3), pair, mismatch, open_window(), kTol, 0.0).accepted_sd_deg,
            0.5 * kTol);
}

// The surrogates' slope at c (6 N/deg) may be borrowed from elsewhere; the evaluated pairs say
// the mismatch climbs 2 N/deg from 2 to 5.02 deg. D(5.02) = 0.12 N is 0.02 deg over the surrogates'
// slope but 0.06 deg over the evaluated one: rejected.
TEST(Verification, AnEvaluatedSlopeFlatterThanTheSurrogatesWidensTheError) {
  const Lines lines;
  const MismatchModel mismatch(lines.down, lines.up, {});
  EvaluatedPairs pairs = lines.pair_at(5.02);  // D = 0.12 N
  const auto alone = verify(estimate_at(5.0, 0.01), pairs, mismatch, open_window(), kTol);
  ASSERT_TRUE(alone.verified());
  EXPECT_NEAR(alone.error_deg, 0.02, 1e-9);
  // D(2) = 0.12 - 2 x 3.02 = -5.92 N, the line's -18 N plus 12.08 N.
  pairs.merge(lines.pair_at(2.0, 12.08));
  const auto v = verify(estimate_at(5.0, 0.01), pairs, mismatch, open_window(), kTol);
  EXPECT_EQ(v.verdict, VerificationVerdict::mismatch_too_large);
  EXPECT_FALSE(v.verified());
  // A steeper evaluated slope than the surrogates' changes nothing (the smaller slope counts).
  EvaluatedPairs steeper = lines.pair_at(5.02);
  steeper.merge(lines.pair_at(2.0, -12.0));  // 10 N/deg
  const auto s = verify(estimate_at(5.0, 0.01), steeper, mismatch, open_window(), kTol);
  ASSERT_TRUE(s.verified());
  EXPECT_NEAR(s.error_deg, 0.02, 1e-9);
}

// The secant says nothing when the pairs do not span a monotone stretch (its sign is not the
// surrogates') or when the noise of D makes it uncertain by more than a quarter of itself.
TEST(Verification, ASecantOfTheOtherSignOrDrownedInNoiseIsIgnored) {
  {
    const Lines lines;
    const MismatchModel mismatch(lines.down, lines.up, {});
    EvaluatedPairs pairs = lines.pair_at(5.02);
    pairs.merge(lines.pair_at(2.0, 23.0));  // D(2) = 5 N > D(5.02): secant -1.6 N/deg
    const auto v = verify(estimate_at(5.0, 0.01), pairs, mismatch, open_window(), kTol);
    ASSERT_TRUE(v.verified());
    EXPECT_NEAR(v.error_deg, 0.02, 1e-9);
  }
  for (const double variance_N2 : {1.0, 0.1}) {
    Lines lines;
    lines.down.set_noise_variance(variance_N2);
    lines.up.set_noise_variance(variance_N2);
    const MismatchModel mismatch(lines.down, lines.up, {});
    EvaluatedPairs pairs = lines.pair_at(5.02);
    pairs.merge(lines.pair_at(2.0, 12.08));  // secant 2 N/deg over 3.02 deg
    // sd of the secant sqrt(2) sd(D) / 3.02: 0.66 N/deg (ignored) or 0.21 N/deg (counted).
    const auto v = verify(estimate_at(5.0, 0.01), pairs, mismatch, open_window(), kTol);
    if (variance_N2 == 1.0) {
      ASSERT_TRUE(v.verified());
      EXPECT_NEAR(v.error_deg, 0.02, 1e-9);
    } else {
      EXPECT_EQ(v.verdict, VerificationVerdict::mismatch_too_large);
    }
  }
}

// The nearest pair that counts decides: at 4 deg the pairs climb 6 N/deg to 5.02 (as the lines),
// at 2 deg they would say 2 N/deg; pairs closer than the tolerance (a near-duplicate, one 0.02
// deg away with a secant of 0.5 N/deg) say nothing.
TEST(Verification, TheNearestPairAtLeastTheToleranceAwayGivesTheEvaluatedSlope) {
  const Lines lines;
  const MismatchModel mismatch(lines.down, lines.up, {});
  EvaluatedPairs pairs = lines.pair_at(5.02);  // D = 0.12 N
  pairs.merge(lines.pair_at(4.0));             // D = -6 N: secant 6 N/deg
  pairs.merge(lines.pair_at(2.0, 12.08));      // D = -5.92 N: secant 2 N/deg
  pairs.merge(lines.pair_at(5.02 + 1e-9, -6e-9 + 1e-10));
  pairs.merge(lines.pair_at(5.04, -0.11));  // D = 0.13 N: secant 0.5 N/deg, 0.02 deg away
  const auto v = verify(estimate_at(5.0, 0.01), pairs, mismatch, open_window(), kTol);
  ASSERT_TRUE(v.verified()) << static_cast<int>(v.verdict);
  EXPECT_DOUBLE_EQ(*v.angle_deg, 5.02);
  EXPECT_NEAR(v.error_deg, 0.02, 1e-6);
  // Without the pair at 4 deg the one at 2 deg counts: rejected.
  pairs.erase(4.0);
  EXPECT_EQ(verify(estimate_at(5.0, 0.01), pairs, mismatch, open_window(), kTol).verdict,
            VerificationVerdict::mismatch_too_large);
}

// A pair beyond a hump of the surrogates' mismatch says nothing about the slope at c: D = 6 (x -
// 5) - (x - 5)^2 peaks at 8 deg, and the pair at 10.5 deg gives a flat secant of 0.48 N/deg.
TEST(Verification, APairBeyondAnExtremumOfTheSurrogatesIsIgnored) {
  const AnalyticSurrogate down(
      [](double x) { return 10.0 + 6.0 * (x - 5.0) - (x - 5.0) * (x - 5.0); },
      [](double x) { return 6.0 - 2.0 * (x - 5.0); }, 1.0);
  const AnalyticSurrogate up = AnalyticSurrogate::line(10.0, 0.0, 1.0);
  const MismatchModel mismatch(down, up, {});
  EvaluatedPairs pairs = {{5.02, {down.mean(5.02), 10.0}}, {10.5, {down.mean(10.5), 10.0}}};
  const auto v = verify(estimate_at(5.0, 0.01), pairs, mismatch, open_window(), kTol);
  ASSERT_TRUE(v.verified()) << static_cast<int>(v.verdict);
  EXPECT_NEAR(v.error_deg, 0.02, 1e-3);
  // The same flat secant on a monotone stretch (the pair at 7.5 deg, 0.48 N/deg lower than the
  // curve says) rejects.
  pairs = {{5.02, {down.mean(5.02), 10.0}}, {7.5, {down.mean(5.02) + 0.48 * 2.48, 10.0}}};
  EXPECT_EQ(verify(estimate_at(5.0, 0.01), pairs, mismatch, open_window(), kTol).verdict,
            VerificationVerdict::mismatch_too_large);
}

TEST(Verification, EvaluatedPairsKeepAnglesOkInBothDirectionsOnly) {
  const auto at = [](std::optional<double> angle, Direction d, EvaluationStatus status,
                     double uplift) {
    Evaluation e;
    e.point = {angle, d, 350.0};
    e.status = status;
    if (status == EvaluationStatus::ok) e.uplift_N = uplift;
    return e;
  };
  const std::vector<Evaluation> evaluations{
      at(1.0, Direction::downstream, EvaluationStatus::ok, 11.0),
      at(1.0, Direction::upstream, EvaluationStatus::ok, 12.0),
      at(2.0, Direction::downstream, EvaluationStatus::ok, 21.0),
      at(2.0, Direction::upstream, EvaluationStatus::failed, 0.0),
      at(3.0, Direction::upstream, EvaluationStatus::ok, 32.0),
      at(std::nullopt, Direction::downstream, EvaluationStatus::ok, 1.0),
      at(std::nullopt, Direction::upstream, EvaluationStatus::ok, 2.0)};
  const auto pairs = evaluated_pairs(evaluations);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs.at(1.0), (std::array<double, 2>{11.0, 12.0}));
}

}  // namespace
}  // namespace pantopt::doe
