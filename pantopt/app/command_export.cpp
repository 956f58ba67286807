// pantopt export --store FILE.db [--campaign NAME] [--format csv|json] [--out FILE]: every stored
// evaluation (ok, failed and pending) with all its fields, in the form `pantopt import` reads back:
// CSV with the export columns of core/evaluation_csv.hpp, or JSON {"format_version": 1,
// "evaluations": [...]} with one app/evaluation_json.hpp object per row. Rows keep the store's
// order; export -> import into a new store -> export gives the same bytes.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "pantopt/app/commands.hpp"
#include "pantopt/app/evaluation_json.hpp"
#include "pantopt/app/json_format.hpp"
#include "pantopt/app/number_checks.hpp"
#include "pantopt/app/output_file.hpp"
#include "pantopt/app/stored_study.hpp"
#include "pantopt/core/error.hpp"
#include "pantopt/core/evaluation_csv.hpp"
#include "pantopt/core/results_store.hpp"

namespace pantopt::app {
namespace {

struct ExportOptions {
  std::string store_path;
  std::string campaign;  // empty: every campaign
  std::string format = "csv";
  std::string out_path;  // empty: stdout
};

std::vector<StoredEvaluation> rows_to_export(const ResultsStore& store,
                                             const std::string& campaign) {
  EvaluationFilter filter;
  if (!campaign.empty()) {
    filter.campaign_id = named_campaign(store, campaign).id;
  }
  return store.evaluations(filter);
}

void write_export(std::ostream& out, const std::vector<StoredEvaluation>& rows,
                  const std::string& format) {
  if (format == "csv") {
    write_stored_evaluations_csv(out, rows);
    return;
  }
  nlohmann::json list = nlohmann::json::array();
  for (const auto& row : rows) list.push_back(evaluation_json(row));
  out << json_text(versioned(nlohmann::json{{"evaluations", list}}), 2) << "\n";
}

void run_export(const ExportOptions& options) {
  if (!options.out_path.empty())
    refuse_output_over_data(options.out_path, options.store_path, "--out");
  const ResultsStore store = open_existing_store(options.store_path);
  const auto rows = rows_to_export(store, options.campaign);
  if (options.out_path.empty()) {
    write_export(std::cout, rows, options.format);
    std::cout.flush();
    if (!std::cout) throw Error("writing the export to stdout failed");
    return;
  }
  std::ostringstream text;
  write_export(text, rows, options.format);
  write_replacing(options.out_path, text.str());
}

}  // namespace

void add_export_command(CLI::App& app, int& exit_status) {
  auto options = std::make_shared<ExportOptions>();
  auto* command = app.add_subcommand(
      "export", "Write every stored evaluation with all its fields, as pantopt import reads them");
  command->add_option("--store", options->store_path, "Results store (SQLite file)")->required();
  command->add_option("--campaign", options->campaign, "Only this campaign's rows (default: all)")
      ->check(campaign_name());
  command->add_option("--format", options->format, "csv (default) or json")
      ->check(CLI::IsMember({"csv", "json"}));
  command->add_option("--out", options->out_path, "File to write (default: stdout)");
  command->callback([options, &exit_status] {
    run_export(*options);
    exit_status = 0;
  });
}

}  // namespace pantopt::app
