// CampaignObserver: what a campaign tells about its progress, as it happens. Every method has a
// no-op default; override the ones you need. Called on the coordinator's thread, in this order:
// on_campaign_started (from run_campaign), then on_design (per speed of a one-speed campaign; for
// the lowest and the highest speed of a campaign over speeds), then per batch
// on_evaluation_started / on_evaluation_finished (from the ledger), per refit and speed
// on_iteration, then on_proposal (per speed) before the next batch, and on_campaign_finished
// when a speed is finished. In a campaign over speeds a verified speed may be re-opened:
// on_speed_reopened, before that round's on_iteration for it, when a later fit no longer verifies
// it (or finds noise that the verifying fit, without a nugget, had not) and checks it again;
// another on_campaign_finished follows when it is finished again. Text and JSON-lines printers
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
  // The store's run lock was taken over from a run that ended without releasing it (killed, or
  // its machine went down): previous_holder is that run's note, "pid 4242 on host, started ...".
  virtual void on_run_lock_taken_over(const std::string& /*previous_holder*/) {}
  // The initial design is about to be evaluated (with any pending points of a killed run).
  virtual void on_design(const CampaignProblem& /*problem*/) {}
  // The models were refitted and solved: the estimate at speed_kmh of iteration `iteration` (from
  // 1, counted per speed), made from `evaluations` finished evaluations of the campaign.
  virtual void on_iteration(int /*iteration*/, double /*speed_kmh*/,
                            const optimize::Optimum& /*estimate*/, int /*evaluations*/) {}
  // The angles to evaluate next at speed_kmh, in both directions.
  virtual void on_proposal(double /*speed_kmh*/, const std::vector<double>& /*angles_deg*/) {}
  // A job was submitted to the executor (its pending row is in the store).
  virtual void on_evaluation_started(const DesignPoint& /*point*/, const std::string& /*job_id*/) {}
  // The done-th of the batch's `total` jobs finished; its row is in the store.
  virtual void on_evaluation_finished(int /*done*/, int /*total*/,
                                      const Evaluation& /*evaluation*/) {}
  virtual void on_campaign_finished(const CampaignResult& /*result*/) {}
  // A campaign over speeds re-opened a speed it had finished as verified (`reason`, a sentence):
  // a later fit does not verify it, or its root lies beyond the tolerance from the answer, or it
  // found noise that the verifying fit, without a nugget, had not. Another on_campaign_finished
  // follows when the speed is finished again.
  virtual void on_speed_reopened(double /*speed_kmh*/, const std::string& /*reason*/) {}
};

// The observer that hears nothing: what a null observer pointer stands for.
inline CampaignObserver& no_observer() {
  static CampaignObserver none;
  return none;
}

}  // namespace pantopt::doe
