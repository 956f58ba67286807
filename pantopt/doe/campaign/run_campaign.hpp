// run_campaign: a campaign file's whole run, as `pantopt run` does it: open (or create) its store,
// check that the stored results still apply to the file, then a CampaignRunner for one speed in
// [problem] speed_kmh or a SpeedRangeRunner (one campaign, one pair of surrogates over angle and
// speed) for several, every evaluation through one EvaluationLedger on the file's executor.
//
// Resumable: running the same file again reuses every finished evaluation in the store and
// re-evaluates only pending and missing points. When the run is over, the caller's `document`
// turns each speed's result into the optimum document (JSON text) recorded in the store's optima
// table; then `on_result` hears that result (for printing it), in the order of speed_kmh. Progress
// goes to the observer, starting with on_campaign_started. While it runs it holds the store's
// RunLock (core/run_lock.hpp). Throws pantopt::Error when another run holds it, for a store that
// cannot be opened or stored results of another evaluator or of speeds the file no longer lists.
//
// Example:
//   #include <iostream>
//   const CampaignSpec spec = load_campaign_spec("data/campaigns/paper-350.toml");
//   CampaignObserver silent;
//   CampaignRun run = run_campaign(spec, &silent, [](const CampaignResult& r, double) {
//     return "{\"angle_deg\": " + std::to_string(r.optimum.angle_deg) + "}";
//   });
//   for (const SpeedResult& s : run.speeds) std::cout << s.result.optimum.angle_deg << "\n";
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "pantopt/core/executor.hpp"
#include "pantopt/doe/campaign/campaign_spec.hpp"
#include "pantopt/doe/campaign_observer.hpp"
#include "pantopt/doe/campaign_result.hpp"

namespace pantopt::doe {

struct SpeedResult {
  double speed_kmh = 0.0;
  CampaignResult result;
};

struct CampaignRun {
  std::int64_t campaign_id = 0;
  bool resumed = false;             // the store already held the campaign
  std::vector<SpeedResult> speeds;  // in the order of spec.problem.speeds_kmh
};

// The optimum document to record for a speed's result (JSON text).
using OptimumDocument = std::function<std::string(const CampaignResult& result, double speed_kmh)>;
// A speed's result, once its optimum document is in the store.
using OnSpeedResult = std::function<void(const SpeedResult& speed)>;

// The executor a campaign file's [executor] table names (kind "local": LocalExecutor; "slurm":
// SlurmExecutor with the evaluator's batch command). Throws pantopt::Error for kind "slurm" with an
// evaluator that has no batch command (the built-in model). `evaluator` must outlive the executor.
std::unique_ptr<Executor> make_executor(const ExecutorSpec& spec, const Evaluator& evaluator);

// observer and on_result may be null.
// What the command line adds to the campaign file.
struct CampaignRunOptions {
  bool retry_failed = false;  // evaluate failed rows again (EvaluationLedger, LedgerSettings)
};

CampaignRun run_campaign(const CampaignSpec& spec, CampaignObserver* observer,
                         const OptimumDocument& document, const OnSpeedResult& on_result = nullptr,
                         const CampaignRunOptions& options = {});

}  // namespace pantopt::doe
