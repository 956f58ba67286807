// CampaignObserver: what a campaign tells about its progress, as it happens. Every method has a
// no-op default; override the ones you need. Called on the coordinator's thread, in this order:
// on_campaign_started (from run_campaign), then per speed on_design, then per batch
// on_evaluation_started / on_evaluation_finished (from the ledger), per refit on_iteration, then
// on_proposal before the next batch, and on_campaign_finished last. Text and JSON-lines printers
// are in app/campaign_progress.hpp.
//
// Example:
//   #include "pantopt/doe/campaign/run_campaign.hpp"
//   struct Counter : CampaignObserver {
//     int finished = 0;
//     void on_evaluation_finished(int, int, const Evaluation&) override { ++finished; }
//   } counter;
//   run_campaign(load_campaign_spec("paper-350.toml"), &counter,
//                [](const CampaignResult&, double) { return std::string("{}"); });
#pragma once

#include <string>
#include <vector>

#include "pantopt/core/design_point.hpp"
#include "pantopt/core/evaluation.hpp"
#include "pantopt/doe/campaign_problem.hpp"
#include "pantopt/doe/campaign_result.hpp"
#include "pantopt/optimize/equalisation.hpp"

namespace pantopt::doe {

class CampaignObserver {
 public:
  virtual ~CampaignObserver() = default;
  // run_campaign() opened the campaign's store: a new campaign, or one resumed from the store.
  virtual void on_campaign_started(const std::string& /*name*/, const std::string& /*store_path*/,
                                   bool /*resumed*/) {}
  // The initial design is about to be evaluated (with any pending points of a killed run).
  virtual void on_design(const CampaignProblem& /*problem*/) {}
  // The models were refitted and solved: the estimate of iteration `iteration` (from 1), made
  // from `evaluations` finished evaluations.
  virtual void on_iteration(int /*iteration*/, const optimize::Optimum& /*estimate*/,
                            int /*evaluations*/) {}
  // The angles to evaluate next, in both directions.
  virtual void on_proposal(const std::vector<double>& /*angles_deg*/) {}
  // A job was submitted to the executor (its pending row is in the store).
  virtual void on_evaluation_started(const DesignPoint& /*point*/, const std::string& /*job_id*/) {}
  // The done-th of the batch's `total` jobs finished; its row is in the store.
  virtual void on_evaluation_finished(int /*done*/, int /*total*/,
                                      const Evaluation& /*evaluation*/) {}
  virtual void on_campaign_finished(const CampaignResult& /*result*/) {}
};

// The observer that hears nothing: what a null observer pointer stands for.
inline CampaignObserver& no_observer() {
  static CampaignObserver none;
  return none;
}

}  // namespace pantopt::doe
