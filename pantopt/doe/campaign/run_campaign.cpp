#include "pantopt/doe/campaign/run_campaign.hpp"

#include <filesystem>
#include <utility>
#include <vector>

#include "pantopt/core/error.hpp"
#include "pantopt/core/local_executor.hpp"
#include "pantopt/core/results_store.hpp"
#include "pantopt/core/run_lock.hpp"
#include "pantopt/doe/campaign_runner.hpp"
#include "pantopt/doe/campaign_setup.hpp"
#include "pantopt/doe/evaluation_ledger.hpp"
#include "pantopt/doe/speed_range_runner.hpp"
#include "pantopt/doe/stored_results_check.hpp"

namespace pantopt::doe {

std::unique_ptr<Executor> make_executor(const ExecutorSpec& spec, const Evaluator& evaluator) {
  if (spec.kind == ExecutorKind::local) return std::make_unique<LocalExecutor>(spec.max_parallel);
  const BatchCommand* command = evaluator.batch_command();
  if (!command)
    throw Error(
        "[executor] kind = \"slurm\" runs a command per point as a batch job, but the "
        "evaluator (" +
        evaluator.fingerprint().substr(0, 40) +
        ") computes in this process: use [evaluator] kind = \"command\", or [executor] "
        "kind = \"local\"");
  SlurmSettings settings = spec.slurm;
  settings.max_parallel = spec.max_parallel;
  return std::make_unique<SlurmExecutor>(settings, *command);
}

CampaignRun run_campaign(const CampaignSpec& spec, CampaignObserver* observer,
                         const OptimumDocument& document, const OnSpeedResult& on_result,
                         const CampaignRunOptions& options) {
  const auto evaluator = make_evaluator(spec.evaluator);
  std::filesystem::create_directories(std::filesystem::path(spec.store_path).parent_path());
  const RunLock lock = RunLock::acquire(spec.store_path);  // before the store is touched
  ResultsStore store(spec.store_path);
  CampaignRun run;
  run.resumed = store.campaign(spec.name).has_value();
  run.campaign_id = store.ensure_campaign(spec.name, spec.text, spec.text_hash);
  check_stored_results_apply(store, run.campaign_id, spec, evaluator->fingerprint());
  store.update_campaign_spec(run.campaign_id, spec.text, spec.text_hash);
  if (observer) observer->on_campaign_started(spec.name, spec.store_path, run.resumed);

  const auto executor = make_executor(spec.executor, *evaluator);
  EvaluationLedger ledger(store, run.campaign_id, *evaluator, *executor, spec.work_dir, observer,
                          {spec.evaluator.max_abs_uplift_N, options.retry_failed});
  const std::string model_name = surrogate::to_string(spec.surrogate.kind);
  const auto& speeds_kmh = spec.problem.speeds_kmh;
  std::vector<CampaignResult> results;
  if (speeds_kmh.size() == 1) {
    results.push_back(
        CampaignRunner(campaign_problem(spec, speeds_kmh.front()), ledger, observer).run());
  } else {
    std::vector<CampaignProblem> problems;
    for (double speed_kmh : speeds_kmh) problems.push_back(campaign_problem(spec, speed_kmh));
    results = SpeedRangeRunner(std::move(problems), ledger, observer).run();
  }
  for (std::size_t i = 0; i < results.size(); ++i) {
    run.speeds.push_back({speeds_kmh[i], std::move(results[i])});
    store.record_optimum(run.campaign_id, model_name, speeds_kmh[i],
                         document(run.speeds.back().result, speeds_kmh[i]));
    if (on_result) on_result(run.speeds.back());
  }
  return run;
}

}  // namespace pantopt::doe
