// pantopt run CAMPAIGN.toml [--json] [--log-format plain|json] [--retry-failed]: a DOE campaign
// from its initial design to a verified optimum, resumable: every finished evaluation in the store
// is reused (doe::run_campaign), failed ones too unless --retry-failed. Exit status 1 when the
// campaign stopped because too many evaluations failed ([evaluator] max_failure_fraction).
// --json: one object; for several speeds {"answers": [...], "campaign", ...} (campaign_report.hpp).
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <utility>

#include "pantopt/app/campaign_progress.hpp"
#include "pantopt/app/campaign_report.hpp"
#include "pantopt/app/commands.hpp"
#include "pantopt/doe/campaign/run_campaign.hpp"

namespace pantopt::app {
namespace {

struct RunOptions {
  std::string campaign_path;
  bool json = false;
  std::string log_format = "plain";
  bool retry_failed = false;
};

std::unique_ptr<doe::CampaignObserver> make_progress(const std::string& format, std::ostream& out) {
  if (format == "json") return std::make_unique<JsonLinesProgress>(out);
  return std::make_unique<TextProgress>(out);
}

int run_campaign(const RunOptions& options) {
  const doe::CampaignSpec spec = doe::load_campaign_spec(options.campaign_path);
  // Plain progress shares stdout with the text result; JSON progress lines, and any progress with
  // --json, go to stderr, so that stdout holds one format.
  const bool progress_on_stderr = options.json || options.log_format == "json";
  const auto progress =
      make_progress(options.log_format, progress_on_stderr ? std::cerr : std::cout);
  nlohmann::json::array_t results;
  const auto document = [&](const doe::CampaignResult& result, double speed_kmh) {
    return to_json(result, spec, speed_kmh).dump();
  };
  doe::CampaignRunOptions run_options;
  run_options.retry_failed = options.retry_failed;
  const doe::CampaignRun run = doe::run_campaign(
      spec, progress.get(), document,
      [&](const doe::SpeedResult& done) {
        if (options.json)
          results.push_back(to_json(done.result, spec, done.speed_kmh));
        else
          print_campaign_result(std::cout, done.result, spec, done.speed_kmh);
      },
      run_options);
  // One speed: its object; several: one object with the per-speed objects in "answers".
  if (options.json) {
    const nlohmann::json document = spec.problem.speeds_kmh.size() == 1 && results.size() == 1
                                        ? std::move(results.front())
                                        : campaign_json(spec, std::move(results));
    std::cout << document.dump(2) << "\n";
  }
  // An unverified answer is still an answer (exit 0); a pipeline that keeps failing is not.
  for (const auto& speed : run.speeds)
    if (speed.result.stop == doe::StopReason::too_many_failures) return 1;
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
  command
      ->add_option("--log-format", options->log_format,
                   "Progress as plain text lines (default) or one JSON object per event on "
                   "stderr (json)")
      ->check(CLI::IsMember({"plain", "json"}));
  command->add_flag("--retry-failed", options->retry_failed,
                    "Evaluate the campaign's failed points again (once each), e.g. after the "
                    "pipeline was fixed");
  command->callback([options, &exit_status] { exit_status = run_campaign(*options); });
}

}  // namespace pantopt::app
