// pantopt fit --store FILE.db [--model kriging|linear|quadratic] [--json]: one surrogate per
// running direction, fitted to the stored evaluations at a speed; prints their summaries and
// records them in the store. The speed and the surrogate settings default to the campaign's
// (stored_study.hpp: study_problem(); the speed when the campaign has one), else the paper's;
// --speed, --air-density, --noise-over-speed, --model, --kernel, --trend and --nugget given
// override them. The models at the speed
// are those `pantopt optimize` answers with (app/speed_answer.hpp): over the angle from the
// evaluations at that speed when every stored evaluation is there, else the uplift-coefficient
// model over speed (doe/speed_model.hpp), whose basis (speed model, stored speeds, assumptions)
// the output then names.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "pantopt/app/commands.hpp"
#include "pantopt/app/fit_summary_json.hpp"
#include "pantopt/app/json_format.hpp"
#include "pantopt/app/optimum_report.hpp"
#include "pantopt/app/speed_answer.hpp"
#include "pantopt/app/stored_study.hpp"
#include "pantopt/core/number_text.hpp"
#include "pantopt/core/results_store.hpp"

namespace pantopt::app {
namespace {

struct FitOptions {
  StudyOptions study;
  ProblemOptions problem;  // --air-density and --noise-over-speed only
  bool json = false;
};

void run_fit(const FitOptions& options) {
  ResultsStore store = open_existing_store(options.study.store_path);
  const StudyProblem study = study_problem(store, options.study);
  const double speed_kmh = study_speed_kmh(study, options.study);
  SpeedAnswers answers(load_study_evaluations(store, options.study),
                       resolve_problem({}, options.problem, options.study, study,
                                       {"--speed", "--air-density", "--noise-over-speed", "--model",
                                        "--kernel", "--trend", "--nugget"}));
  const std::string model_name = answers.problem().model_name();
  const SpeedAnswer answer = answers.models_at(speed_kmh, std::cerr);
  nlohmann::json document = {
      {"speed_kmh", speed_kmh}, {"model", model_name}, {"problem_source", study.source}};
  if (answer.basis.speed_model) add_speed_model(document, *answer.basis.speed_model);
  const bool record = can_record(store, "the fits are", std::cerr);
  for (Direction d : kDirections) {
    const auto summary = answer.models[index(d)]->summary();
    const auto summary_json = to_json(summary);
    if (record) {
      // The stored fit says what it is a fit of: the speed and, over speeds, the speed model.
      nlohmann::json recorded = summary_json;
      recorded["speed_kmh"] = speed_kmh;
      if (answer.basis.speed_model) add_speed_model(recorded, *answer.basis.speed_model);
      store.record_fit(std::nullopt, to_string(d), model_name, json_text(recorded));
    }
    document[to_string(d)] = summary_json;
    if (!options.json) print_fit_summary(std::cout, to_string(d), summary);
  }
  if (options.json) {
    std::cout << json_text(versioned(document), 2) << "\n";
  } else {
    std::cout << "speed " << format_compact(speed_kmh) << " km/h, problem: " << study.source
              << "\n";
    if (answer.basis.speed_model) print_speed_model(std::cout, *answer.basis.speed_model);
  }
}

}  // namespace

void add_fit_command(CLI::App& app, int& exit_status) {
  auto options = std::make_shared<FitOptions>();
  auto* command = app.add_subcommand(
      "fit", "Fit one surrogate per running direction to the stored evaluations and summarise it");
  add_study_options(*command, options->study);
  add_speed_model_options(*command, options->problem);
  command->add_flag("--json", options->json, "Print one JSON object");
  command->callback([options, command, &exit_status] {
    note_given_options(*command, options->study);
    run_fit(*options);
    exit_status = 0;
  });
}

}  // namespace pantopt::app
