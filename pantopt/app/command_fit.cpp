// pantopt fit --store FILE.db [--model kriging|linear|quadratic] [--json]: one surrogate per
// running direction, fitted to the stored evaluations at a speed; prints their summaries and
// records them in the store.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "pantopt/app/commands.hpp"
#include "pantopt/app/fit_summary_json.hpp"
#include "pantopt/app/stored_study.hpp"
#include "pantopt/core/results_store.hpp"
#include "pantopt/doe/direction_models.hpp"

namespace pantopt::app {
namespace {

struct FitOptions {
  StudyOptions study;
  bool json = false;
};

void run_fit(const FitOptions& options) {
  ResultsStore store = open_existing_store(options.study.store_path);
  const auto evaluations = load_study_evaluations(store, options.study);
  const auto models = doe::fit_direction_models(evaluations, options.study.speed_kmh,
                                                surrogate_options(options.study));
  nlohmann::json document = {{"speed_kmh", options.study.speed_kmh},
                             {"model", options.study.model}};
  for (Direction d : kDirections) {
    const auto summary = models.model(d).summary();
    const auto summary_json = to_json(summary);
    store.record_fit(std::nullopt, to_string(d), options.study.model, summary_json.dump());
    document[to_string(d)] = summary_json;
    if (!options.json) print_fit_summary(std::cout, to_string(d), summary);
  }
  if (options.json) std::cout << document.dump(2) << "\n";
}

}  // namespace

void add_fit_command(CLI::App& app, int& exit_status) {
  auto options = std::make_shared<FitOptions>();
  auto* command = app.add_subcommand(
      "fit", "Fit one surrogate per running direction to the stored evaluations and summarise it");
  add_study_options(*command, options->study);
  command->add_flag("--json", options->json, "Print one JSON object");
  command->callback([options, &exit_status] {
    run_fit(*options);
    exit_status = 0;
  });
}

}  // namespace pantopt::app
