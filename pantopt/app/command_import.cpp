// pantopt import --store FILE.db CSV...: evaluations from earlier studies into the store. A row
// whose uplift is beyond the plausible magnitude (core/evaluation.hpp: 1e6 N) is stored as failed
// with the reason, as a campaign stores such a result, so that no fit ever sees it. The whole
// import is one transaction (all tables or nothing, also when pantopt is killed half-way).
// Replicates (rows at the same point: direction, speed and angle to 1e-6 deg) are kept as rows of
// their own, numbered 0, 1, ... in the order they come (over all tables into one campaign), and
// the count printed says how many points and replicates were stored; fits use every replicate.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include "pantopt/app/commands.hpp"
#include "pantopt/core/evaluation_csv.hpp"
#include "pantopt/core/number_text.hpp"
#include "pantopt/core/results_store.hpp"

namespace pantopt::app {
namespace {

struct ImportOptions {
  std::string store_path;
  std::vector<std::string> csv_paths;
  std::string campaign;
};

// Imported rows are keyed by the campaign "import:<file stem>" (or --campaign) and the fingerprint
// "import", so importing the same table twice updates rows instead of adding them.
constexpr const char* kImportFingerprint = "import";

void run_import(const ImportOptions& options) {
  // Every table is read before the store is opened: a bad file leaves the store as it was (and
  // creates none), instead of half an import.
  std::vector<std::vector<Evaluation>> tables;
  for (const auto& path : options.csv_paths) tables.push_back(read_evaluations_csv(path));
  ResultsStore store(options.store_path);
  std::vector<std::string> reports;
  // (campaign, point key) -> replicates stored so far in this import
  std::map<std::pair<std::string, std::string>, int> replicates;
  store.in_one_transaction([&] {
    for (std::size_t i = 0; i < tables.size(); ++i) {
      const auto& path = options.csv_paths[i];
      const auto& evaluations = tables[i];
      const std::string name = options.campaign.empty()
                                   ? "import:" + std::filesystem::path(path).stem().string()
                                   : options.campaign;
      const auto campaign_id = store.ensure_campaign(name, "imported from " + path, "");
      int implausible = 0;
      int repeats = 0;
      for (const auto& evaluation : evaluations) {
        Evaluation row =
            with_plausible_uplift(evaluation, kDefaultMaxAbsUpliftN, "the limit of pantopt import");
        implausible += row.status != evaluation.status;
        row.replicate = replicates[{name, row.point.key()}]++;
        repeats += row.replicate > 0;
        store.record_evaluation(campaign_id, kImportFingerprint, row);
      }
      std::string report = "imported " + std::to_string(evaluations.size()) + " evaluations from " +
                           path + " into campaign '" + name + "' of " + options.store_path;
      std::vector<std::string> notes;
      if (repeats > 0)
        notes.push_back(std::to_string(evaluations.size() - repeats) + " points, " +
                        std::to_string(repeats) + " replicate" + (repeats == 1 ? "" : "s") +
                        " of them kept as rows of their own");
      if (implausible > 0)
        notes.push_back(std::to_string(implausible) + " stored as failed: |uplift_N| beyond " +
                        format_compact(kDefaultMaxAbsUpliftN) + " N");
      for (std::size_t k = 0; k < notes.size(); ++k)
        report += (k == 0 ? " (" : "; ") + notes[k] + (k + 1 == notes.size() ? ")" : "");
      reports.push_back(report);
    }
  });
  for (const auto& report : reports) std::cout << report << "\n";
}

}  // namespace

void add_import_command(CLI::App& app, int& exit_status) {
  auto options = std::make_shared<ImportOptions>();
  auto* command = app.add_subcommand(
      "import", "Import evaluations from CSV tables (e.g. data/paper/uplift_350kmh.csv)");
  command->add_option("--store", options->store_path, "Results store (SQLite file)")->required();
  command->add_option("csv", options->csv_paths, "CSV files of evaluations")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("--campaign", options->campaign,
                      "Campaign to file the rows under (default: import:<file stem>)");
  command->callback([options, &exit_status] {
    run_import(*options);
    exit_status = 0;
  });
}

}  // namespace pantopt::app
