#include "pantopt/app/stored_study.hpp"

#include <unistd.h>
#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <sstream>

#include "pantopt/app/number_checks.hpp"
#include "pantopt/core/did_you_mean.hpp"
#include "pantopt/core/error.hpp"
#include "pantopt/core/number_text.hpp"
#include "pantopt/core/results_store.hpp"
#include "pantopt/core/terminal_text.hpp"

namespace pantopt::app {

void add_study_options(CLI::App& command, StudyOptions& options) {
  namespace sg = surrogate;
  command.add_option("--store", options.store_path, "Results store (SQLite file)")->required();
  command
      .add_option("--campaign", options.campaign,
                  "Use only this campaign's evaluations, and its problem as the defaults")
      ->check(campaign_name());
  command.add_option("--model", options.model, "Surrogate: " + sg::names_text(sg::model_names()))
      ->check(CLI::IsMember(sg::model_names()))
      ->capture_default_str();
  command
      .add_option("--kernel", options.kernel,
                  "Kriging correlation: " + sg::names_text(sg::kernel_setting_names()) +
                      " (auto: the likeliest of the kernels)")
      ->check(CLI::IsMember(sg::kernel_setting_names()))
      ->capture_default_str();
  command
      .add_option("--trend", options.trend, "Kriging trend: " + sg::names_text(sg::trend_names()))
      ->check(CLI::IsMember(sg::trend_names()))
      ->capture_default_str();
  command
      .add_option("--nugget", options.nugget,
                  "Kriging nugget: " + sg::names_text(sg::nugget_setting_names()) +
                      ", or a fixed value >= 0 relative to the variance")
      ->check(parsed_by(
          [](const std::string& text) {
            sg::SurrogateOptions checked;
            sg::set_nugget_setting(checked, text);
          },
          "NUGGET"))
      ->capture_default_str();
  command
      .add_option("--speed", options.speed_kmh,
                  "Train speed in km/h (default: the campaign's when it has one, else the one "
                  "speed of the stored evaluations, else the paper's 350; needed with several)")
      ->transform(speed_number())
      ->capture_default_str();
}

void note_given_options(const CLI::App& command, StudyOptions& options) {
  options.given.clear();
  for (const CLI::Option* option : command.get_options())
    if (option->count() > 0)
      for (const auto& name : option->get_lnames()) options.given.insert("--" + name);
}

namespace {

// A campaign written by `pantopt run` keeps its campaign file (with its hash); an imported table
// keeps a description and no hash.
bool holds_campaign_file(const CampaignRecord& record) {
  return !record.spec_hash.empty() && !record.spec_text.empty();
}

std::string campaign_names(const std::vector<CampaignRecord>& campaigns) {
  std::string names;
  for (const auto& c : campaigns) names += (names.empty() ? "" : ", ") + terminal_text(c.name);
  return names;
}

}  // namespace

CampaignRecord named_campaign(const ResultsStore& store, const std::string& name) {
  const auto record = store.campaign(name);
  if (record) return *record;
  std::vector<std::string> names;
  for (const auto& c : store.campaigns()) names.push_back(c.name);
  throw Error("no campaign '" + name + "' in " + store.path() +
              (names.empty() ? std::string(" (it holds none)") : name_hint(name, names)));
}

StudyProblem study_problem(const ResultsStore& store, const StudyOptions& options) {
  StudyProblem result;
  result.problem.angle_min_deg = paper_case::kAngleMinDeg;
  result.problem.angle_max_deg = paper_case::kAngleMaxDeg;
  result.problem.speeds_kmh = {paper_case::kSpeedKmh};
  result.problem.static_uplift = StaticUplift::constant(paper_case::kStaticUpliftN);
  result.problem.window = ContactWindow::paper_default();

  std::optional<CampaignRecord> record;
  if (!options.campaign.empty()) {
    record = named_campaign(store, options.campaign);
  } else {
    const auto all = store.campaigns();
    if (all.size() == 1) record = all.front();
    if (all.size() > 1)
      std::cerr << "pantopt: warning: " << store.path() << " holds " << all.size() << " campaigns ("
                << campaign_names(all)
                << "): their evaluations are fitted together, under the paper's default problem "
                   "at the speeds they were evaluated at; give --campaign NAME for one "
                   "campaign's evaluations and problem\n";
  }
  if (!record || !holds_campaign_file(*record)) {
    // No campaign file says the speeds: those of the evaluations fitted (the paper's when there
    // are none), so that a store of several speeds needs --speed as such a campaign does, instead
    // of answering at 350 km/h where nothing may have been evaluated.
    EvaluationFilter filter;
    filter.ok_only = true;
    filter.baffle_only = true;  // what the fits use: a no-baffle reference row has no angle
    if (record && !options.campaign.empty()) filter.campaign_id = record->id;
    const std::vector<double> stored = store.speeds_kmh(filter);
    if (!stored.empty()) {
      result.problem.speeds_kmh = stored;
      result.speeds_evaluated_in = store.path();
    }
    return result;
  }

  const std::string file = "campaign '" + record->name + "' (stored in " + store.path() + ")";
  doe::CampaignSpec spec;
  try {
    const auto dir = std::filesystem::absolute(store.path()).parent_path().string();
    spec = doe::parse_campaign_spec(record->spec_text, file, dir);
  } catch (const Error& e) {
    throw Error(std::string(e.what()) +
                " -- the stored campaign file no longer reads as one (this pantopt checks more "
                "than the one that stored it): mend what this names in the campaign file and run "
                "it again with `pantopt run FILE` to store its current text");
  }
  result.source = "campaign " + record->name;
  result.campaign = record->name;
  result.problem = spec.problem;
  result.surrogate = spec.surrogate;
  return result;
}

double study_speed_kmh(const StudyProblem& problem, const StudyOptions& options) {
  if (options.was_given("--speed")) return options.speed_kmh;
  const auto& speeds = problem.problem.speeds_kmh;
  if (speeds.size() == 1) return speeds.front();
  if (speeds.empty()) return paper_case::kSpeedKmh;
  std::ostringstream text;
  for (double v : speeds) text << (text.tellp() > 0 ? ", " : "") << format_compact(v);
  // A usage error (exit status 2), as a missing required option is: this store needs --speed.
  const std::string several = problem.speeds_evaluated_in.empty()
                                  ? problem.source + " has"
                                  : "the evaluations in " + problem.speeds_evaluated_in + " are at";
  throw CLI::ValidationError("--speed", several + " several speeds (" + text.str() +
                                            " km/h): give the one to use with --speed");
}

ResultsStore open_existing_store(const std::string& path) {
  if (!std::filesystem::exists(path))
    throw Error("results store '" + path +
                "' does not exist (create it with `pantopt import` or `pantopt run`)");
  // SQLite writes beside the file (-wal, -shm): both the file and its folder must be writable.
  std::string folder = std::filesystem::path(path).parent_path().string();
  if (folder.empty()) folder = ".";
  if (ResultsStore::hard_link_count(path) > 1 || ::access(path.c_str(), W_OK) != 0 ||
      ::access(folder.c_str(), W_OK) != 0)
    return ResultsStore::open_read_only(path);
  return ResultsStore::open_existing(path);
}

bool can_record(const ResultsStore& store, const std::string& what, std::ostream& notes) {
  if (!store.read_only()) return true;
  const std::uintmax_t links = ResultsStore::hard_link_count(store.path());
  notes << "pantopt: note: " << store.path()
        << (links > 1 ? " has " + std::to_string(links) +
                            " hard links, so it is opened read-only (writing through more than "
                            "one name could corrupt it)"
                      : std::string(" is read-only here"))
        << ": " << what << " not recorded in the store\n";
  return false;
}

std::vector<Evaluation> load_study_evaluations(const ResultsStore& store,
                                               const StudyOptions& options) {
  EvaluationFilter filter;
  filter.ok_only = true;
  if (!options.campaign.empty()) {
    filter.campaign_id = named_campaign(store, options.campaign).id;
  }
  std::vector<Evaluation> evaluations;
  for (auto& stored : store.evaluations(filter))
    evaluations.push_back(std::move(stored.evaluation));
  return evaluations;
}

surrogate::SurrogateOptions surrogate_options(const StudyOptions& options,
                                              const StudyProblem& problem) {
  // Without a campaign the options' own values (given or the defaults) are the settings.
  const auto applies = [&](const char* name) {
    return !problem.campaign || options.was_given(name);
  };
  surrogate::SurrogateOptions result =
      problem.campaign ? problem.surrogate : surrogate::user_defaults();
  if (applies("--model")) result.kind = surrogate::parse_model_kind(options.model);
  if (applies("--kernel")) surrogate::set_kernel_setting(result, options.kernel);
  if (applies("--trend")) result.trend = surrogate::parse_trend_kind(options.trend);
  if (applies("--nugget")) surrogate::set_nugget_setting(result, options.nugget);
  surrogate::validate(result);
  return result;
}

}  // namespace pantopt::app
