// pantopt run CAMPAIGN.toml [--json] [--log-format plain|json]: a DOE campaign from its initial
// design to a verified optimum, resumable: every finished evaluation in the store is reused
// (doe::run_campaign).
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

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
};

std::unique_ptr<doe::CampaignObserver> make_progress(const std::string& format, std::ostream& out) {
  if (format == "json") return std::make_unique<JsonLinesProgress>(out);
  return std::make_unique<TextProgress>(out);
}

int run_campaign(const RunOptions& options) {
  const doe::CampaignSpec spec = doe::load_campaign_spec(options.campaign_path);
  // Progress goes to stderr with --json, so that stdout is the one JSON object.
  const auto progress = make_progress(options.log_format, options.json ? std::cerr : std::cout);
  nlohmann::json results = nlohmann::json::array();
  doe::run_campaign(spec, progress.get(), [&](const doe::CampaignResult& result, double speed) {
    const nlohmann::json document = to_json(result, spec, speed);
    if (options.json)
      results.push_back(document);
    else
      print_campaign_result(std::cout, result, spec, speed);
    return document.dump();
  });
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
  command
      ->add_option("--log-format", options->log_format,
                   "Progress as plain text lines (default) or one JSON object per event (json)")
      ->check(CLI::IsMember({"plain", "json"}));
  command->callback([options, &exit_status] { exit_status = run_campaign(*options); });
}

}  // namespace pantopt::app
