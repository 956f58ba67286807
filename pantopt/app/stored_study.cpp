#include "pantopt/app/stored_study.hpp"

#include <CLI/CLI.hpp>
#include <filesystem>

#include "pantopt/app/number_checks.hpp"
#include "pantopt/core/error.hpp"
#include "pantopt/core/number_text.hpp"
#include "pantopt/core/results_store.hpp"
#include "pantopt/doe/campaign/campaign_spec.hpp"
#include "pantopt/doe/campaign_setup.hpp"

namespace pantopt::app {

void add_study_options(CLI::App& command, StudyOptions& options) {
  command.add_option("--store", options.store_path, "Results store (SQLite file)")->required();
  command.add_option("--campaign", options.campaign, "Use only this campaign's evaluations");
  command.add_option("--model", options.model, "Surrogate: kriging, linear or quadratic")
      ->check(CLI::IsMember({"kriging", "linear", "quadratic"}))
      ->capture_default_str();
  command
      .add_option("--kernel", options.kernel,
                  "Kriging correlation: matern52, gaussian, or auto (the likelier of the two)")
      ->check(CLI::IsMember({"matern52", "gaussian", "auto"}))
      ->capture_default_str();
  command.add_option("--trend", options.trend, "Kriging trend: constant, linear or quadratic")
      ->check(CLI::IsMember({"constant", "linear", "quadratic"}))
      ->capture_default_str();
  command
      .add_option(
          "--nugget", options.nugget,
          "Kriging nugget: none, estimated, auto, or a fixed value relative to the variance")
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
  SurrogateSpec spec;
  spec.model = options.model;
  spec.kernel = options.kernel;
  spec.trend = options.trend;
  spec.nugget = options.nugget;
  if (options.nugget != "none" && options.nugget != "estimated" && options.nugget != "auto") {
    const auto value = parse_finite_number(options.nugget);
    if (!value || !(*value >= 0.0))
      throw Error("--nugget '" + options.nugget +
                  "': expected none, estimated, auto or a non-negative number");
    spec.nugget = "fixed";
    spec.nugget_value = *value;
  }
  return doe::surrogate_options(spec);
}

}  // namespace pantopt::app
