// Campaign steps: the pieces that the one-speed runner (campaign_runner.cpp) and the multi-speed
// runner (speed_range_runner.cpp) share: the points of a step, the equalisation problem of a
// campaign problem, the report of a verified angle and the totals of a result. Internal to doe.
#pragma once

#include <string>
#include <vector>

#include "pantopt/core/design_point.hpp"
#include "pantopt/core/evaluation.hpp"
#include "pantopt/doe/campaign_problem.hpp"
#include "pantopt/doe/campaign_result.hpp"
#include "pantopt/doe/verification.hpp"
#include "pantopt/optimize/equalisation.hpp"

namespace pantopt::doe::detail {

// Throws pantopt::Error for settings no campaign can run with (tolerance, batch, initial design).
void check_problem(const CampaignProblem& problem);

// Each angle in both running directions at one speed.
std::vector<DesignPoint> both_directions(const std::vector<double>& angles, double speed_kmh);

// The Ipopt problem of a campaign problem (bounds, static uplift, window at its speed).
optimize::EqualisationProblem equalisation_of(const CampaignProblem& problem);

// Every evaluated angle, failed ones included: none is proposed again.
std::vector<double> angles_of(const std::vector<Evaluation>& evaluations);

// The verified angle as the result: the surrogates' values there, the estimate's solve status
// and active limits. Its root sd is the estimate's combined with the distance between the
// surrogates' root and the evaluated angle reported in its place (both are uncertainty of the
// answer: sqrt(sd^2 + (angle - root)^2)).
void report_verified(CampaignResult& result, const optimize::Optimum& estimate,
                     const Verification& verification, const optimize::EqualisationSolver& solver);

// When more than refine.max_failure_fraction of the latest kFailureWindow finished evaluations
// (by finish time; all of them while fewer, from kMinFailureWindow on) failed: the stop sentence
// with the count and the last reason; else empty.
std::string failure_stop(const std::vector<Evaluation>& evaluations,
                         const RefinementSettings& refine);

// Totals over the finished evaluations: count, distinct angles in order, failures.
void summarise(CampaignResult& result, std::vector<Evaluation> evaluations);

}  // namespace pantopt::doe::detail
