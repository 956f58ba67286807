// CampaignResult: what a campaign at one speed found: the reported (evaluated) angle, whether it
// was verified and why the campaign stopped, the evaluations it spent and its iterations.
//
// Example:
//   #include <iostream>
//   CampaignResult result;  // from CampaignRunner::run()
//   if (result.stop == StopReason::verified) std::cout << result.optimum.angle_deg << " deg\n";
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "pantopt/core/evaluation.hpp"
#include "pantopt/doe/stop_reason.hpp"
#include "pantopt/optimize/equalisation.hpp"

namespace pantopt::doe {

struct IterationRecord {
  double angle_deg = 0.0;
  double sd_deg = 0.0;
  int evaluations = 0;  // finished evaluations when the estimate was made
};

struct CampaignResult {
  double speed_kmh = 0.0;     // the speed the campaign ran at
  optimize::Optimum optimum;  // the surrogates' values at the reported angle
  bool verified = false;
  StopReason stop = StopReason::budget_spent;
  std::string stop_reason;  // stop_message() of `stop`, for people
  // max(|c - estimate|, |D(c)| / slope) at the reported angle c (Verification::error_deg); none
  // when not verified (the reported angle is then the estimate, not an evaluated one)
  std::optional<double> verification_error_deg;
  // sd of the mismatch's noise over its slope at the estimate (0 without a nugget): how precisely
  // one evaluation pair there locates the zero
  double noise_floor_deg = 0.0;
  // The root sd the last verification accepted: max(tolerance, noise floor) / 2
  // (Verification::accepted_sd_deg; 0 before the first fit)
  double accepted_sd_deg = 0.0;
  std::optional<double> evaluated_down_uplift_N;  // at optimum.angle_deg
  std::optional<double> evaluated_up_uplift_N;
  int evaluations = 0;  // finished evaluations of the campaign, failed included
  std::vector<Evaluation> failed;
  std::vector<double> angles_evaluated;  // distinct angles, in evaluation order
  std::vector<IterationRecord> iterations;
  // What the surrogates of the answer assume, in sentences (SpeedModels::assumptions() of the
  // campaign over speeds' fit in the round the speed finished, e.g. how the noise varies with
  // speed); empty for one speed.
  std::vector<std::string> assumptions;
};

}  // namespace pantopt::doe
