// CampaignRunner: a DOE campaign from its initial design to a verified equalisation angle.
//
// construct -> run() -> CampaignResult, in the style of OpenTURNS algorithms:
//
// Example:
//   #include "pantopt/core/local_executor.hpp"
//   #include "pantopt/pantograph/model_evaluator.hpp"
//   ResultsStore store("study.db");
//   const std::int64_t campaign_id = store.ensure_campaign("study", "", "");
//   const auto evaluator = pantograph::make_model_evaluator("");  // the built-in model
//   LocalExecutor executor(1);
//   EvaluationLedger ledger(store, campaign_id, *evaluator, executor, "runs", nullptr);
//   CampaignProblem problem;                       // the paper's case at 350 km/h
//   CampaignRunner runner(problem, ledger, nullptr);  // or an observer (app::TextProgress)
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
// Its policies are in their own files: MismatchModel (mismatch_model.hpp), verify()
// (verification.hpp), propose_angles() (batch_proposal.hpp); progress goes to a CampaignObserver
// (campaign_observer.hpp) and the stop is a StopReason (stop_reason.hpp).
#pragma once

#include "pantopt/doe/campaign_observer.hpp"
#include "pantopt/doe/campaign_problem.hpp"
#include "pantopt/doe/campaign_result.hpp"
#include "pantopt/doe/evaluation_ledger.hpp"

namespace pantopt::doe {

class CampaignRunner {
 public:
  // observer may be null (silent); it must outlive run().
  CampaignRunner(CampaignProblem problem, EvaluationLedger& ledger, CampaignObserver* observer);
  CampaignResult run();

 private:
  CampaignProblem problem_;
  EvaluationLedger& ledger_;
  CampaignObserver* observer_;
};

}  // namespace pantopt::doe
