// pantopt import --store FILE.db TABLE...: evaluations from earlier studies into the store. A row
// whose uplift is beyond the plausible magnitude (core/evaluation.hpp: 1e6 N) is stored as failed
// with the reason, as a campaign stores such a result, so that no fit ever sees it.
// A table is CSV (core/evaluation_csv.hpp) or the JSON of `pantopt export --format json` (a file
// whose first non-blank character is '{'). Rows that name their campaign and fingerprint (an
// export) are filed under them, unless --campaign is given. The whole
// import is one transaction (all tables or nothing, also when pantopt is killed half-way).
// Replicates (rows at the same point of one campaign and fingerprint: direction, speed and angle
// to 1e-6 deg) are kept as rows of their own, numbered 0, 1, ... in the order they come (over all
// tables), and the count printed says how many points and replicates were stored; fits use every
// replicate.
#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <tuple>

#include "pantopt/app/commands.hpp"
#include "pantopt/app/evaluation_json.hpp"
#include "pantopt/app/json_format.hpp"
#include "pantopt/core/error.hpp"
#include "pantopt/core/evaluation_csv.hpp"
#include "pantopt/core/number_text.hpp"
#include "pantopt/core/results_store.hpp"
#include "pantopt/core/terminal_text.hpp"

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

// The rows of an export's JSON document {"evaluations": [...]}.
std::vector<StoredEvaluation> read_json_table(const std::string& path, const std::string& text) {
  const nlohmann::json document = nlohmann::json::parse(text, nullptr, false);
  if (document.is_discarded()) throw Error(path + ": not valid JSON");
  const auto list = document.find("evaluations");
  if (!document.is_object() || list == document.end() || !list->is_array())
    throw Error(path +
                ": expected an object with an array \"evaluations\" (pantopt export "
                "--format json)");
  // A document of a later format may mean other things by the same fields: refused.
  const auto version = document.find("format_version");
  if (version != document.end() &&
      !(version->is_number_integer() && version->get<long long>() >= 1 &&
        version->get<long long>() <= kJsonFormatVersion))
    throw Error(path + ": format_version " + quoted_value(version->dump()) +
                " is not one this pantopt reads (whole numbers from 1 to " +
                std::to_string(kJsonFormatVersion) +
                "): import it with the pantopt that wrote it, or export it from there as CSV");
  std::vector<StoredEvaluation> rows;
  for (std::size_t i = 0; i < list->size(); ++i)
    rows.push_back(
        evaluation_from_json((*list)[i], path + ": evaluation " + std::to_string(i + 1)));
  return rows;
}

std::vector<StoredEvaluation> read_table(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open evaluations table: " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  const std::string content = text.str();
  const auto first = content.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && content[first] == '{') return read_json_table(path, content);
  std::istringstream csv(content);
  return read_stored_evaluations_csv(csv, path);
}

void run_import(const ImportOptions& options) {
  // Every table is read before the store is opened: a bad file leaves the store as it was (and
  // creates none), instead of half an import.
  std::vector<std::vector<StoredEvaluation>> tables;
  for (const auto& path : options.csv_paths) tables.push_back(read_table(path));
  ResultsStore store(options.store_path);
  std::vector<std::string> reports;
  // (campaign, fingerprint, point key) -> replicates stored so far in this import
  std::map<std::tuple<std::string, std::string, std::string>, int> replicates;
  store.in_one_transaction([&] {
    for (std::size_t i = 0; i < tables.size(); ++i) {
      const auto& path = options.csv_paths[i];
      const auto& rows = tables[i];
      const std::string file_campaign =
          options.campaign.empty() ? "import:" + std::filesystem::path(path).stem().string()
                                   : options.campaign;
      std::set<std::string> names;
      int implausible = 0;
      int repeats = 0;
      for (const auto& stored : rows) {
        const std::string name =
            options.campaign.empty() && !stored.campaign.empty() ? stored.campaign : file_campaign;
        const std::string fingerprint =
            stored.fingerprint.empty() ? kImportFingerprint : stored.fingerprint;
        const auto campaign_id = store.ensure_campaign(name, "imported from " + path, "");
        names.insert(name);
        Evaluation row = with_plausible_uplift(stored.evaluation, kDefaultMaxAbsUpliftN,
                                               "the limit of pantopt import");
        implausible += row.status != stored.evaluation.status;
        row.replicate = replicates[{name, fingerprint, row.point.key()}]++;
        repeats += row.replicate > 0;
        store.record_evaluation(campaign_id, fingerprint, row);
      }
      if (names.empty()) {  // an empty table still makes its campaign, as before exports existed
        store.ensure_campaign(file_campaign, "imported from " + path, "");
        names.insert(file_campaign);
      }
      std::string report = "imported " + std::to_string(rows.size()) + " evaluations from " + path +
                           " into campaign" + (names.size() > 1 ? "s " : " ");
      std::string separator;
      for (const auto& name : names) {
        report += separator + "'" + name + "'";
        separator = ", ";
      }
      report += " of " + options.store_path;
      std::vector<std::string> notes;
      if (repeats > 0)
        notes.push_back(std::to_string(rows.size() - repeats) + " points, " +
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
      "import",
      "Import evaluations from CSV tables (e.g. data/paper/uplift_350kmh.csv) or exports");
  command->add_option("--store", options->store_path, "Results store (SQLite file)")->required();
  command
      ->add_option("csv", options->csv_paths,
                   "CSV files of evaluations, or JSON files of pantopt export")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("--campaign", options->campaign,
                      "Campaign to file the rows under (default: an export's campaign column, "
                      "else import:<file stem>)");
  command->callback([options, &exit_status] {
    run_import(*options);
    exit_status = 0;
  });
}

}  // namespace pantopt::app
