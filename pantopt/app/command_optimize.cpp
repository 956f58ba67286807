// pantopt optimize --store FILE.db [--campaign NAME] [--speed 350] [--static-uplift 80 |
// 200=70,...]
// [--window 110:180 | en50367-ac | 200=110:160,...] [--air-density 1.225] [--model kriging]
// [--angles -17:17] [--json]: the baffle angle that equalises the uplift in both directions, from
// surrogates of the stored evaluations; the window and static uplift in force at the speed are
// printed with the answer.
//
// The problem's defaults are the campaign's (stored_study.hpp: study_problem()), else the paper's;
// options given on the command line override them. The answer is speed_answer.hpp's
// SpeedAnswers::at(V), the same as `pantopt sweep` gives per speed. Which model gives the uplift
// at --speed V:
//  - the store's successful baffle evaluations are all at V: one surrogate per direction over the
//    angle (doe::fit_direction_models), exactly as before the speed model existed;
//  - otherwise (evaluations at one other speed, or at several speeds, V among them or not): the
//    uplift-coefficient model of doe/speed_model.hpp through its UpliftAtSpeed adapter; from one
//    stored speed that assumes U/q independent of speed (said in text and JSON); outside the
//    stored speeds it is an extrapolation (a warning on stderr, "extrapolated": true).
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <optional>
#include <utility>

#include "pantopt/app/commands.hpp"
#include "pantopt/app/json_format.hpp"
#include "pantopt/app/optimum_report.hpp"
#include "pantopt/app/speed_answer.hpp"
#include "pantopt/app/stored_study.hpp"
#include "pantopt/core/results_store.hpp"

namespace pantopt::app {
namespace {

struct OptimizeOptions {
  StudyOptions study;
  ProblemOptions problem;
  bool json = false;
};

int run_optimize(const OptimizeOptions& options) {
  const auto& given = options.study;
  // Options given are checked before the store is opened.
  const GivenProblem given_problem = check_given_problem(options.problem, given);

  ResultsStore store = open_existing_store(given.store_path);
  const StudyProblem study = study_problem(store, given);
  const double speed_kmh = study_speed_kmh(study, given);
  ResolvedProblem problem = resolve_problem(given_problem, options.problem, given, study);
  SpeedAnswers answers(load_study_evaluations(store, given), std::move(problem));
  const std::string model_name = answers.problem().model_name();
  const SpeedAnswer answer = answers.at(speed_kmh, std::cerr);
  const auto document = answer.to_json(model_name);
  if (can_record(store, "the optimum is", std::cerr))
    store.record_optimum(std::nullopt, model_name, speed_kmh, json_text(document));
  if (options.json) {
    std::cout << json_text(versioned(document), 2) << "\n";
  } else {
    print_optimum(std::cout, answer.optimum, speed_kmh);
    print_in_force(std::cout, answer.window, answer.static_uplift, speed_kmh);
    print_basis(std::cout, answer.basis);
  }
  return 0;  // an infeasible problem is an answer, reported as such, not an error
}

}  // namespace

void add_optimize_command(CLI::App& app, int& exit_status) {
  auto options = std::make_shared<OptimizeOptions>();
  auto* command = app.add_subcommand(
      "optimize", "Baffle angle that equalises the uplift in both directions within the window");
  add_study_options(*command, options->study);
  add_problem_options(*command, options->problem);
  command->add_flag("--json", options->json, "Print one JSON object");
  command->add_flag("--ipopt-output", options->problem.verbose_ipopt, "Show Ipopt's own output");
  command->callback([options, command, &exit_status] {
    note_given_options(*command, options->study);
    exit_status = run_optimize(*options);
  });
}

}  // namespace pantopt::app
