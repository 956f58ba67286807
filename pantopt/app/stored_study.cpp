#include "pantopt/app/stored_study.hpp"

#include <CLI/CLI.hpp>
#include <filesystem>

#include "pantopt/app/number_checks.hpp"
#include "pantopt/core/error.hpp"
#include "pantopt/core/results_store.hpp"

namespace pantopt::app {

void add_study_options(CLI::App& command, StudyOptions& options) {
  namespace sg = surrogate;
  command.add_option("--store", options.store_path, "Results store (SQLite file)")->required();
  command.add_option("--campaign", options.campaign, "Use only this campaign's evaluations");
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
      ->capture_default_str();
  command.add_option("--speed", options.speed_kmh, "Train speed in km/h of the evaluations used")
      ->check(positive_number())
      ->capture_default_str();
}

ResultsStore open_existing_store(const std::string& path) {
  if (!std::filesystem::exists(path))
    throw Error("results store '" + path +
                "' does not exist (create it with `pantopt import` or `pantopt run`)");
  return ResultsStore(path);
}

std::vector<Evaluation> load_study_evaluations(const ResultsStore& store,
                                               const StudyOptions& options) {
  EvaluationFilter filter;
  filter.ok_only = true;
  if (!options.campaign.empty()) {
    const auto campaign = store.campaign(options.campaign);
    if (!campaign) throw Error("no campaign '" + options.campaign + "' in " + store.path());
    filter.campaign_id = campaign->id;
  }
  std::vector<Evaluation> evaluations;
  for (auto& stored : store.evaluations(filter))
    evaluations.push_back(std::move(stored.evaluation));
  return evaluations;
}

surrogate::SurrogateOptions surrogate_options(const StudyOptions& options) {
  surrogate::SurrogateOptions result = surrogate::user_defaults();
  result.kind = surrogate::parse_model_kind(options.model);
  surrogate::set_kernel_setting(result, options.kernel);
  result.trend = surrogate::parse_trend_kind(options.trend);
  try {
    surrogate::set_nugget_setting(result, options.nugget);
  } catch (const Error& e) {
    throw Error("--nugget " + options.nugget + ": " + e.what());
  }
  surrogate::validate(result);
  return result;
}

}  // namespace pantopt::app
