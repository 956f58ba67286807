#include "pantopt/doe/campaign/run_campaign.hpp"

#include <filesystem>

#include "pantopt/core/local_executor.hpp"
#include "pantopt/core/results_store.hpp"
#include "pantopt/doe/campaign_runner.hpp"
#include "pantopt/doe/campaign_setup.hpp"
#include "pantopt/doe/evaluation_ledger.hpp"
#include "pantopt/doe/stored_results_check.hpp"

namespace pantopt::doe {

std::unique_ptr<Executor> make_executor(const ExecutorSpec& spec) {
  return std::make_unique<LocalExecutor>(spec.max_parallel);
}

CampaignRun run_campaign(const CampaignSpec& spec, CampaignObserver* observer,
                         const OptimumDocument& document, const OnSpeedResult& on_result) {
  const auto evaluator = make_evaluator(spec.evaluator);
  std::filesystem::create_directories(std::filesystem::path(spec.store_path).parent_path());
  ResultsStore store(spec.store_path);
  CampaignRun run;
  run.resumed = store.campaign(spec.name).has_value();
  run.campaign_id = store.ensure_campaign(spec.name, spec.text, spec.text_hash);
  check_stored_results_apply(store, run.campaign_id, spec, evaluator->fingerprint());
  store.update_campaign_spec(run.campaign_id, spec.text, spec.text_hash);
  if (observer) observer->on_campaign_started(spec.name, spec.store_path, run.resumed);

  const auto executor = make_executor(spec.executor);
  EvaluationLedger ledger(store, run.campaign_id, *evaluator, *executor, spec.work_dir, observer);
  const std::string model_name = surrogate::to_string(spec.surrogate.kind);
  for (double speed_kmh : spec.problem.speeds_kmh) {
    CampaignRunner runner(campaign_problem(spec, speed_kmh), ledger, observer);
    run.speeds.push_back({speed_kmh, runner.run()});
    store.record_optimum(run.campaign_id, model_name, speed_kmh,
                         document(run.speeds.back().result, speed_kmh));
    if (on_result) on_result(run.speeds.back());
  }
  return run;
}

}  // namespace pantopt::doe
