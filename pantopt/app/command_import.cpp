// pantopt import --store FILE.db TABLE...: evaluations from earlier studies into the store. A row
// whose uplift is beyond the plausible magnitude (core/evaluation.hpp: 1e6 N) is stored as failed
// with the reason, as a campaign stores such a result, so that no fit ever sees it.
// A table is CSV (core/evaluation_csv.hpp) or the JSON of `pantopt export --format json` (a file
// whose first non-blank character is '{'). Rows that name their campaign and fingerprint (an
// export) are filed under them, unless --campaign is given; a campaign name with a control
// character (newline, escape) is refused, as in campaign files. The whole import is one
// transaction (all tables or nothing, also when pantopt is killed half-way), taken under the
// store's RunLock, so that it never changes the results of a `pantopt run` working on the store.
// Replicates (rows at the same point of one campaign and fingerprint: direction, speed and angle
// to 1e-6 deg) are kept as rows of their own, numbered 0, 1, ... in the order they come (over all
// tables), and the count printed says how many points and replicates were stored; fits use every
// replicate.
// A row numbered like a stored one is that row again: unchanged (same status, uplift, baffle lift
// and outputs) it is left as it is, so that importing a table twice changes nothing; changed, the
// import is refused before anything is written, naming the first such row, unless --replace
// (the table's row replaces the stored one) or --add-replicates (every row is numbered after the
// replicates stored at its point, as if the tables had come in the command that stored those).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>
#include <utility>
#include <vector>

#include "pantopt/app/commands.hpp"
#include "pantopt/app/evaluation_json.hpp"
#include "pantopt/app/json_format.hpp"
#include "pantopt/app/number_checks.hpp"
#include "pantopt/core/error.hpp"
#include "pantopt/core/evaluation_csv.hpp"
#include "pantopt/core/input_file.hpp"
#include "pantopt/core/number_text.hpp"
#include "pantopt/core/results_store.hpp"
#include "pantopt/core/run_lock.hpp"
#include "pantopt/core/terminal_text.hpp"

namespace pantopt::app {
namespace {

struct ImportOptions {
  std::string store_path;
  std::vector<std::string> csv_paths;
  std::string campaign;
  bool replace = false;         // a changed row replaces the stored one
  bool add_replicates = false;  // every row is numbered after the replicates stored at its point
};

// Imported rows are keyed by the campaign "import:<file stem>" (or --campaign) and the fingerprint
// "import", so importing the same table twice finds the rows it stored.
constexpr const char* kImportFingerprint = "import";

// The rule of campaign files (doe/campaign/campaign_table.cpp) for an imported campaign name:
// throws "<prefix>'NAME' must not hold control characters ...".
void check_campaign_name(const std::string& name, const std::string& prefix) {
  if (has_control_character(name))
    throw Error(prefix + quoted_value(name) +
                " must not hold control characters (newlines, tabs, escapes)");
}

// The rows of an export's JSON document {"evaluations": [...]}.
std::vector<TableRow> read_json_table(const std::string& path, const std::string& text) {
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
  std::vector<TableRow> rows;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const std::string where = path + ": evaluation " + std::to_string(i + 1);
    rows.push_back({evaluation_from_json((*list)[i], where), where});
  }
  return rows;
}

std::vector<TableRow> read_table_rows(const std::string& path) {
  const std::string content = read_input_file(path, "evaluations table");
  // After a byte order mark, as the CSV reader reads a table.
  const auto first = content.find_first_not_of(" \t\r\n", utf8_bom_size(content));
  if (first != std::string::npos && content[first] == '{')
    return read_json_table(path, content.substr(first));
  std::istringstream csv(content);
  return read_table_rows_csv(csv, path);
}

// What the import does with a row.
enum class Action { add, keep, replace };

// A table's row as the import stores it: under its campaign and fingerprint, its uplift made
// plausible, numbered as a replicate (evaluation.replicate) by plan_import().
struct ImportRow {
  std::string where;
  std::string campaign;
  std::string fingerprint;
  Evaluation evaluation;
  Action action = Action::add;
};

struct ImportCounts {
  int added = 0;
  int kept = 0;
  int replaced = 0;
  int repeats = 0;       // replicates of an earlier row of this import
  int after_stored = 0;  // --add-replicates: numbered after replicates stored before
  int implausible = 0;   // stored as failed
};

struct ImportTable {
  std::string path;
  std::string campaign;  // --campaign, else import:<file stem>
  std::vector<ImportRow> rows;
  ImportCounts counts;
};

ImportTable read_import_table(const std::string& path, const std::string& campaign_option) {
  ImportTable table;
  table.path = path;
  table.campaign = campaign_option.empty() ? "import:" + std::filesystem::path(path).stem().string()
                                           : campaign_option;
  for (auto& read : read_table_rows(path)) {
    const StoredEvaluation& stored = read.stored;
    ImportRow row;
    row.campaign =
        campaign_option.empty() && !stored.campaign.empty() ? stored.campaign : table.campaign;
    check_campaign_name(row.campaign, read.where + ": campaign ");
    row.where = std::move(read.where);
    row.fingerprint = stored.fingerprint.empty() ? kImportFingerprint : stored.fingerprint;
    row.evaluation = with_plausible_uplift(stored.evaluation, kDefaultMaxAbsUpliftN,
                                           "the limit of pantopt import");
    table.counts.implausible += row.evaluation.status != stored.evaluation.status;
    table.rows.push_back(std::move(row));
  }
  if (table.rows.empty()) check_campaign_name(table.campaign, path + ": campaign ");
  return table;
}

// How `incoming` would change `stored`, "uplift_N 10 stored, 11 in the table"; empty when both
// have the same status, uplift, baffle lift and outputs.
std::string change(const Evaluation& stored, const Evaluation& incoming) {
  if (stored.status != incoming.status)
    return "status " + to_string(stored.status) + " stored, " + to_string(incoming.status) +
           " in the table";
  using Value = std::optional<double>;
  std::vector<std::tuple<std::string, Value, Value>> values = {
      {"uplift_N", stored.uplift_N, incoming.uplift_N},
      {"baffle_lift_N", stored.baffle_lift_N, incoming.baffle_lift_N}};
  std::set<std::string> outputs;
  for (const Evaluation* e : {&stored, &incoming})
    for (const auto& entry : e->outputs) outputs.insert(entry.first);
  const auto output = [](const Evaluation& e, const std::string& name) {
    const auto found = e.outputs.find(name);
    return found == e.outputs.end() ? Value() : Value(found->second);
  };
  for (const auto& name : outputs)
    values.emplace_back("output " + quoted_value(name), output(stored, name),
                        output(incoming, name));
  const auto shown = [](const Value& value) {
    return value ? format_round_trip(*value) : std::string("none");
  };
  for (const auto& [what, before, after] : values)
    if (before != after)
      return what + " " + shown(before) + " stored, " + shown(after) + " in the table";
  return {};
}

// point key -> replicate -> the evaluation stored under one campaign and fingerprint.
using StoredReplicates = std::map<std::string, std::map<int, Evaluation>>;

// The stored rows of each campaign and fingerprint the import writes to, read once.
class StoredRows {
 public:
  explicit StoredRows(const ResultsStore& store) : store_(store) {}

  const StoredReplicates& of(const std::string& campaign, const std::string& fingerprint) {
    const auto [entry, inserted] = rows_.try_emplace({campaign, fingerprint});
    if (inserted)
      if (const auto record = store_.campaign(campaign)) {
        EvaluationFilter filter;
        filter.campaign_id = record->id;
        filter.fingerprint = fingerprint;
        for (auto& stored : store_.evaluations(filter))
          entry->second[stored.evaluation.point.key()][stored.evaluation.replicate] =
              std::move(stored.evaluation);
      }
    return entry->second;
  }

 private:
  const ResultsStore& store_;
  std::map<std::pair<std::string, std::string>, StoredReplicates> rows_;
};

// Numbers every row as a replicate (0, 1, ... in the order the rows come over all tables; with
// --add-replicates after the replicates stored at its point) and compares it with the stored row
// of that number: a new row is added, an unchanged one kept. Throws, before anything is written,
// naming the first row that would change a stored row, unless --replace.
void plan_import(std::vector<ImportTable>& tables, const ResultsStore& store,
                 const ImportOptions& options) {
  StoredRows stored(store);
  // (campaign, fingerprint, point key) -> rows of this import at that point so far
  std::map<std::tuple<std::string, std::string, std::string>, int> numbered;
  std::string first_change;
  int changes = 0;
  for (auto& table : tables)
    for (auto& row : table.rows) {
      const std::string key = row.evaluation.point.key();
      const auto& campaign_rows = stored.of(row.campaign, row.fingerprint);
      const auto replicates = campaign_rows.find(key);
      const int first = options.add_replicates && replicates != campaign_rows.end()
                            ? replicates->second.rbegin()->first + 1
                            : 0;
      const int earlier = numbered[{row.campaign, row.fingerprint, key}]++;
      row.evaluation.replicate = first + earlier;
      table.counts.repeats += earlier > 0;
      table.counts.after_stored += first > 0;
      const Evaluation* stored_row = nullptr;
      if (replicates != campaign_rows.end()) {
        const auto found = replicates->second.find(row.evaluation.replicate);
        if (found != replicates->second.end()) stored_row = &found->second;
      }
      if (stored_row == nullptr) {
        row.action = Action::add;
        ++table.counts.added;
        continue;
      }
      const std::string what = change(*stored_row, row.evaluation);
      row.action = what.empty() ? Action::keep : Action::replace;
      ++(what.empty() ? table.counts.kept : table.counts.replaced);
      if (!what.empty() && changes++ == 0)
        first_change = row.where + ": " + row.evaluation.point.describe() +
                       (row.evaluation.replicate > 0
                            ? " (replicate " + std::to_string(row.evaluation.replicate) + ")"
                            : "") +
                       " of campaign '" + terminal_text(row.campaign) + "': " + what;
    }
  if (changes > 0 && !options.replace)
    throw Error(first_change + "; " + std::to_string(changes) + " row" + (changes == 1 ? "" : "s") +
                " of this import would change rows stored in " + store.path() +
                ", so nothing was imported: give --replace to replace the stored rows by the "
                "table's, or --add-replicates to keep both as replicates");
}

std::string import_report(const ImportTable& table, const std::set<std::string>& names,
                          const std::string& store_path) {
  const ImportCounts& counts = table.counts;
  std::string report = "imported " + std::to_string(table.rows.size()) + " evaluations from " +
                       terminal_text(table.path) + " into campaign" +
                       (names.size() > 1 ? "s " : " ");
  std::string separator;
  for (const auto& name : names) {
    report += separator + "'" + terminal_text(name) + "'";
    separator = ", ";
  }
  report += " of " + terminal_text(store_path) + ": " + std::to_string(counts.added) + " new, " +
            std::to_string(counts.kept) + " unchanged, " + std::to_string(counts.replaced) +
            " replaced";
  std::vector<std::string> notes;
  if (counts.repeats > 0)
    notes.push_back(std::to_string(table.rows.size() - counts.repeats) + " points, " +
                    std::to_string(counts.repeats) + " replicate" +
                    (counts.repeats == 1 ? "" : "s") + " of them kept as rows of their own");
  if (counts.after_stored > 0)
    notes.push_back(std::to_string(counts.after_stored) +
                    " added as replicates of rows stored before");
  if (counts.implausible > 0)
    notes.push_back(std::to_string(counts.implausible) + " stored as failed: |uplift_N| beyond " +
                    format_compact(kDefaultMaxAbsUpliftN) + " N");
  for (std::size_t k = 0; k < notes.size(); ++k)
    report += (k == 0 ? " (" : "; ") + notes[k] + (k + 1 == notes.size() ? ")" : "");
  return report;
}

std::string empty_table_report(const ImportTable& table) {
  return "imported 0 evaluations from " + terminal_text(table.path) +
         ": the table has no rows, nothing stored";
}

void run_import(const ImportOptions& options) {
  // Every table is read before the store is opened: a bad file leaves the store as it was (and
  // creates none), instead of half an import.
  std::vector<ImportTable> tables;
  for (const auto& path : options.csv_paths)
    tables.push_back(read_import_table(path, options.campaign));
  if (std::all_of(tables.begin(), tables.end(), [](const auto& t) { return t.rows.empty(); })) {
    for (const auto& table : tables) std::cout << empty_table_report(table) << "\n";
    return;  // no store is opened (or made)
  }
  // No run's results change under it (a file that is no store is refused before the lock file
  // is made beside it).
  ResultsStore::refuse_foreign_file(options.store_path);
  const RunLock lock = RunLock::acquire(options.store_path, LockHolder::import);
  ResultsStore store(options.store_path);
  std::vector<std::string> reports;
  store.in_one_transaction([&] {
    plan_import(tables, store, options);  // may refuse: nothing is written before it
    std::map<std::string, std::int64_t> campaign_ids;
    const auto campaign_id = [&](const std::string& name, const std::string& path) {
      const auto [entry, inserted] = campaign_ids.try_emplace(name);
      if (inserted) entry->second = store.ensure_campaign(name, "imported from " + path, "");
      return entry->second;
    };
    for (const auto& table : tables) {
      std::set<std::string> names;
      for (const auto& row : table.rows) {
        names.insert(row.campaign);
        if (row.action != Action::keep)
          store.record_evaluation(campaign_id(row.campaign, table.path), row.fingerprint,
                                  row.evaluation);
      }
      // An empty table makes no campaign: an empty one would count as a campaign of the store,
      // and fit, optimize and sweep would then no longer default to the one that holds the rows.
      reports.push_back(names.empty() ? empty_table_report(table)
                                      : import_report(table, names, options.store_path));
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
  command
      ->add_option("--campaign", options->campaign,
                   "Campaign to file the rows under (default: an export's campaign column, "
                   "else import:<file stem>)")
      ->check(parsed_by([](const std::string& name) { check_campaign_name(name, "campaign "); },
                        "NAME"));
  auto* replace = command->add_flag(
      "--replace", options->replace,
      "Replace stored rows the tables change (same point and replicate, another status, uplift "
      "or output; refused without it or --add-replicates)");
  command
      ->add_flag("--add-replicates", options->add_replicates,
                 "Keep stored rows and add every row as a further replicate of its point")
      ->excludes(replace);
  command->callback([options, &exit_status] {
    run_import(*options);
    exit_status = 0;
  });
}

}  // namespace pantopt::app
