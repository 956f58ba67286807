// pantopt run CAMPAIGN.toml [--json]: a DOE campaign from its initial design to a verified
// optimum, resumable: every finished evaluation in the store is reused.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <memory>

#include "pantopt/app/campaign_progress.hpp"
#include "pantopt/app/campaign_report.hpp"
#include "pantopt/app/commands.hpp"
#include "pantopt/core/local_executor.hpp"
#include "pantopt/core/results_store.hpp"
#include "pantopt/doe/campaign/campaign_spec.hpp"
#include "pantopt/doe/campaign_setup.hpp"
#include "pantopt/doe/evaluation_ledger.hpp"
#include "pantopt/doe/stored_results_check.hpp"

namespace pantopt::app {
namespace {

struct RunOptions {
  std::string campaign_path;
  bool json = false;
};

int run_campaign(const RunOptions& options) {
  const doe::CampaignSpec spec = doe::load_campaign_spec(options.campaign_path);
  const auto evaluator = doe::make_evaluator(spec.evaluator);
  const std::string fingerprint = evaluator->fingerprint();
  std::filesystem::create_directories(std::filesystem::path(spec.store_path).parent_path());
  ResultsStore store(spec.store_path);
  const bool resumed = store.campaign(spec.name).has_value();
  const auto campaign_id = store.ensure_campaign(spec.name, spec.text, spec.text_hash);
  doe::check_stored_results_apply(store, campaign_id, spec, fingerprint);
  store.update_campaign_spec(campaign_id, spec.text, spec.text_hash);

  // Progress goes to stderr with --json, so that stdout is the one JSON object.
  std::ostream& progress = options.json ? std::cerr : std::cout;
  progress << (resumed ? "resuming" : "starting") << " campaign '" << spec.name << "' ("
           << spec.store_path << ")\n";
  TextProgress printer(progress);
  LocalExecutor executor(spec.executor.max_parallel);
  doe::EvaluationLedger ledger(store, campaign_id, *evaluator, executor, spec.work_dir, &printer);
  nlohmann::json results = nlohmann::json::array();
  for (double speed_kmh : spec.problem.speeds_kmh) {
    doe::CampaignRunner runner(doe::campaign_problem(spec, speed_kmh), ledger, &printer);
    const auto result = runner.run();
    auto document = to_json(result, spec, speed_kmh);
    store.record_optimum(campaign_id, surrogate::to_string(spec.surrogate.kind), speed_kmh,
                         document.dump());
    if (options.json)
      results.push_back(document);
    else
      print_campaign_result(std::cout, result, spec, speed_kmh);
  }
  if (options.json) std::cout << (results.size() == 1 ? results[0] : results).dump(2) << "\n";
  return 0;
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_status) {
  auto options = std::make_shared<RunOptions>();
  auto* command = app.add_subcommand(
      "run", "Run a DOE campaign file to a verified optimum (resumes from the store)");
  command->add_option("campaign", options->campaign_path, "Campaign file (TOML)")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_flag("--json", options->json,
                    "Print one final JSON object on stdout (progress goes to stderr)");
  command->callback([options, &exit_status] { exit_status = run_campaign(*options); });
}

}  // namespace pantopt::app
