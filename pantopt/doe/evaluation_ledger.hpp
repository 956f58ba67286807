// EvaluationLedger: evaluates design points for one campaign through the results store, so that
// nothing is lost on a crash and nothing finished is evaluated twice.
//
// For each requested point it looks up the row of (campaign, point, evaluator fingerprint):
//  - finished (ok or failed): reused as it is, no evaluation runs;
//  - missing or pending (started but never finished, e.g. the coordinator was killed): a pending
//    row is written first (with its run directory), then the job is submitted and its job id
//    written to that row, and its result replaces that row in one transaction the moment it
//    finishes (keeping the job id);
//  - pending with the job id of a previous process that the executor can re-attach to (a batch
//    scheduler's job outlives the coordinator): not submitted again; its result is awaited and
//    recorded the same way. A LocalExecutor cannot re-attach, so the point is evaluated again.
// Run directories are <work_dir>/<point id> (e.g. a4.750000_downstream_v350), the same in every
// run, so a rerun of a killed evaluation reuses its folder. A result whose uplift is beyond a
// plausible magnitude (|uplift_N| > max_abs_uplift_N, default 1e6 N; a pipeline that printed
// 1e308) is stored as failed with that reason, so no fit ever sees it. With retry_failed, failed
// rows are evaluated again, once each. Jobs go to any Executor
// (core/executor.hpp) by submit/poll; only this (the polling) thread writes to the store. The
// observer (may be null) hears of each job started and finished.
//
// Example:
//   #include "pantopt/core/local_executor.hpp"
//   #include "pantopt/pantograph/model_evaluator.hpp"
//   ResultsStore store("study.db");
//   const std::int64_t campaign_id = store.ensure_campaign("study", "", "");
//   const auto evaluator = pantograph::make_model_evaluator("");
//   CampaignObserver observer;  // no-op
//   LocalExecutor executor(2);
//   EvaluationLedger ledger(store, campaign_id, *evaluator, executor, "runs", &observer);
//   const std::vector<DesignPoint> points = {{0.0, Direction::downstream, 350.0},
//                                            {0.0, Direction::upstream, 350.0}};
//   std::vector<Evaluation> results = ledger.evaluate(points);   // in the order of `points`
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "pantopt/core/evaluator.hpp"
#include "pantopt/core/executor.hpp"
#include "pantopt/core/results_store.hpp"
#include "pantopt/doe/campaign_observer.hpp"

namespace pantopt::doe {

struct LedgerSettings {
  double max_abs_uplift_N = kDefaultMaxAbsUpliftN;  // larger results are stored as failed
  // A failed row is evaluated again (once per ledger) instead of being reused:
  // `pantopt run --retry-failed`, after the pipeline was fixed.
  bool retry_failed = false;
};

class EvaluationLedger {
 public:
  // store, evaluator, executor and observer must outlive the ledger. Throws pantopt::Error
  // unless settings.max_abs_uplift_N is positive and finite.
  EvaluationLedger(ResultsStore& store, std::int64_t campaign_id, const Evaluator& evaluator,
                   Executor& executor, std::string work_dir, CampaignObserver* observer,
                   LedgerSettings settings = {});

  std::vector<Evaluation> evaluate(const std::vector<DesignPoint>& points);

  // Finished evaluations of this campaign and evaluator at a speed, in the order they were stored.
  std::vector<Evaluation> finished(double speed_kmh) const;
  // Points started but never finished (the coordinator was killed) at a speed; with
  // retry_failed, the failed points there too (the runners evaluate these with the design).
  std::vector<DesignPoint> pending(double speed_kmh) const;
  int evaluations_run() const { return evaluations_run_; }  // by this ledger, this process

 private:
  std::vector<Evaluation> rows_at(double speed_kmh, bool want_pending) const;

  ResultsStore& store_;
  std::int64_t campaign_id_;
  const Evaluator& evaluator_;
  Executor& executor_;
  std::string work_dir_;
  std::string fingerprint_;
  CampaignObserver* observer_;
  LedgerSettings settings_;
  std::set<std::string> retried_;  // keys of failed rows evaluated again by this ledger
  int evaluations_run_ = 0;
};

}  // namespace pantopt::doe
