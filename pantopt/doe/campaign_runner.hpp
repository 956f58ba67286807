// CampaignRunner: a DOE campaign from its initial design to a verified equalisation angle.
//
// construct -> run() -> CampaignResult, in the style of OpenTURNS algorithms:
//
//   CampaignRunner runner(problem, ledger, &std::cout);
//   CampaignResult result = runner.run();
//
// The loop, at one speed:
//  1. evaluate the initial design in both directions (through the ledger: stored results reused);
//  2. fit one Kriging model per direction to every finished evaluation of the campaign, solve the
//     Ipopt equalisation problem, record the estimate and the root's standard deviation;
//  3. stop when the estimate is VERIFIED: an angle evaluated in both directions lies within
//     tolerance of the estimate, its evaluated mismatch over the local slope of D = U_down - U_up
//     (or, with a window limit active, the move of the refitted optimum) is below tolerance_deg,
//     and so is the root's standard deviation; or when the evaluation budget is spent (said so).
//     With a nugget (noisy evaluations) the tolerance widens by the noise floor sd(noise of D) /
//     |D'|: one evaluation pair cannot locate the zero more precisely than its own noise;
//  4. otherwise evaluate next: the estimate itself (the verification candidate, and a secant-like
//     step towards the zero of D) and, to fill a batch of max_parallel angles or when the estimate
//     is already evaluated, the maxima of the contour criterion on D (expected feasibility or
//     contour improvement) with kriging-believer updates; then back to 2.
// A surrogate's confidence alone never stops the loop: the answer is an evaluated angle.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "pantopt/doe/campaign_problem.hpp"
#include "pantopt/doe/evaluation_ledger.hpp"
#include "pantopt/optimize/equalisation.hpp"
#include "pantopt/surrogate/factory.hpp"

namespace pantopt::doe {

struct IterationRecord {
  double angle_deg = 0.0;
  double sd_deg = 0.0;
  int evaluations = 0;  // finished evaluations when the estimate was made
};

struct CampaignResult {
  optimize::Optimum optimum;  // the surrogates' values at the reported angle
  bool verified = false;
  std::string stop_reason;
  double verification_error_deg = 0.0;  // evaluated mismatch / slope at the reported angle
  // sd of the mismatch's noise over its slope (0 without a nugget): the tolerance was widened by it
  double noise_floor_deg = 0.0;
  std::optional<double> evaluated_down_uplift_N;  // at optimum.angle_deg
  std::optional<double> evaluated_up_uplift_N;
  int evaluations = 0;  // finished evaluations of the campaign, failed included
  std::vector<Evaluation> failed;
  std::vector<double> angles_evaluated;  // distinct angles, in evaluation order
  std::vector<IterationRecord> iterations;
};

class CampaignRunner {
 public:
  CampaignRunner(CampaignProblem problem, EvaluationLedger& ledger, std::ostream* progress);
  CampaignResult run();

 private:
  CampaignProblem problem_;
  EvaluationLedger& ledger_;
  std::ostream* progress_;
};

}  // namespace pantopt::doe
