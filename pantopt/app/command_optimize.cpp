// pantopt optimize --store FILE.db [--campaign NAME] [--speed 350] [--static-uplift 80]
// [--window 110:180 | --window en50367-ac] [--model kriging] [--angles -17:17] [--json]: the baffle
// angle that equalises the uplift in both directions, from surrogates of the stored evaluations.
//
// The problem's defaults are the campaign's (stored_study.hpp: study_problem()), else the paper's;
// options given on the command line override them. Which model gives the uplift at --speed V:
//  - the store's successful baffle evaluations are all at V: one surrogate per direction over the
//    angle (doe::fit_direction_models), exactly as before the speed model existed;
//  - otherwise (evaluations at one other speed, or at several speeds, V among them or not): the
//    uplift-coefficient model of doe/speed_model.hpp through its UpliftAtSpeed adapter; from one
//    stored speed that assumes U/q independent of speed (said in text and JSON); outside the
//    stored speeds it is an extrapolation (a warning on stderr, "extrapolated": true).
#include <CLI/CLI.hpp>
#include <array>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <utility>

#include "pantopt/app/commands.hpp"
#include "pantopt/app/number_checks.hpp"
#include "pantopt/app/optimum_report.hpp"
#include "pantopt/app/stored_study.hpp"
#include "pantopt/core/contact_window.hpp"
#include "pantopt/core/error.hpp"
#include "pantopt/core/number_text.hpp"
#include "pantopt/core/results_store.hpp"
#include "pantopt/core/speed.hpp"
#include "pantopt/doe/direction_models.hpp"
#include "pantopt/doe/speed_model.hpp"

namespace pantopt::app {
namespace {

struct OptimizeOptions {
  StudyOptions study;
  double static_uplift_N = paper_case::kStaticUpliftN;
  std::string window =
      format_compact(paper_case::kWindowMinN) + ":" + format_compact(paper_case::kWindowMaxN);
  std::string angles =
      format_compact(paper_case::kAngleMinDeg) + ":" + format_compact(paper_case::kAngleMaxDeg);
  bool json = false;
  bool verbose_ipopt = false;
};

std::pair<double, double> parse_angle_range(const std::string& text) {
  const auto colon = text.find(':', 1);  // skip a leading minus sign
  if (colon != std::string::npos) {
    const auto lo = parse_finite_number(text.substr(0, colon));
    const auto hi = parse_finite_number(text.substr(colon + 1));
    if (lo && hi && *lo < *hi) return {*lo, *hi};
  }
  throw Error("--angles '" + text + "': expected MIN:MAX in deg with MIN < MAX, e.g. -17:17");
}

// The evaluations' baffle speeds are V alone: today's per-speed model applies.
bool only_at_speed(const std::vector<double>& stored_speeds_kmh, double speed_kmh) {
  return stored_speeds_kmh.empty() ||
         (stored_speeds_kmh.size() == 1 && same_speed(stored_speeds_kmh.front(), speed_kmh));
}

std::string problem_text(double static_uplift_N, const ContactWindow& window, double angle_min,
                         double angle_max) {
  return "static uplift " + format_compact(static_uplift_N) + " N, window " + window.describe() +
         ", angles " + format_compact(angle_min) + ".." + format_compact(angle_max) + " deg";
}

int run_optimize(const OptimizeOptions& options) {
  const auto& given = options.study;
  // Options given are checked before the store is opened.
  std::optional<ContactWindow> given_window;
  if (given.was_given("--window")) given_window = ContactWindow::parse(options.window);
  std::optional<std::pair<double, double>> given_angles;
  if (given.was_given("--angles")) given_angles = parse_angle_range(options.angles);

  ResultsStore store = open_existing_store(given.store_path);
  const StudyProblem study = study_problem(store, given);
  const double speed_kmh = study_speed_kmh(study, given);
  const double static_uplift_N =
      given.was_given("--static-uplift") ? options.static_uplift_N : study.problem.static_uplift_N;
  const ContactWindow window = given_window.value_or(study.problem.window);
  const auto [angle_min, angle_max] = given_angles.value_or(
      std::pair<double, double>{study.problem.angle_min_deg, study.problem.angle_max_deg});
  const auto surrogate = surrogate_options(given, study);
  const std::string model_name = surrogate::to_string(surrogate.kind);

  AnswerBasis basis;
  basis.problem_source = study.source;
  basis.problem_text = problem_text(static_uplift_N, window, angle_min, angle_max);
  if (study.campaign)
    for (const char* option : {"--speed", "--static-uplift", "--window", "--angles", "--model",
                               "--kernel", "--trend", "--nugget"})
      if (given.was_given(option)) basis.problem_overrides.push_back(option);

  const auto evaluations = load_study_evaluations(store, given);
  const auto stored_speeds = doe::stored_speeds_kmh(evaluations);
  std::array<std::unique_ptr<surrogate::Surrogate>, 2> models;
  if (only_at_speed(stored_speeds, speed_kmh)) {
    auto per_speed = doe::fit_direction_models(evaluations, speed_kmh, surrogate);
    models = std::move(per_speed.models);
  } else {
    doe::SpeedModelSettings settings;
    settings.surrogate = surrogate;
    // The (angle, speed) model's trend: linear unless --trend says otherwise.
    if (given.was_given("--trend")) settings.trend_with_speed = surrogate.trend;
    settings.air_density_kg_m3 = pantograph::kAirDensity_kg_m3;  // campaign files name none
    const auto speed_models = doe::fit_speed_models(evaluations, settings);
    for (Direction d : kDirections) models[index(d)] = speed_models.at_speed(d, speed_kmh);
    SpeedModelBasis speed_basis;
    speed_basis.kind = doe::to_string(speed_models.kind());
    speed_basis.stored_speeds_kmh = speed_models.stored_speeds_kmh();
    speed_basis.air_density_kg_m3 = speed_models.air_density_kg_m3();
    speed_basis.extrapolated = speed_models.extrapolates(speed_kmh);
    speed_basis.assumptions = speed_models.assumptions();
    if (speed_basis.extrapolated) {
      std::ostringstream range;
      range << format_compact(speed_basis.stored_speeds_kmh.front());
      if (speed_basis.stored_speeds_kmh.size() > 1)
        range << "-" << format_compact(speed_basis.stored_speeds_kmh.back());
      std::cerr << "pantopt: warning: " << format_compact(speed_kmh)
                << " km/h is outside the stored speeds (" << range.str()
                << " km/h): the uplift coefficient is extrapolated in speed\n";
    }
    basis.speed_model = std::move(speed_basis);
  }

  optimize::EqualisationProblem problem;
  problem.angle_min_deg = angle_min;
  problem.angle_max_deg = angle_max;
  problem.static_uplift_N = static_uplift_N;
  problem.window = window.limits_at(speed_kmh);
  problem.print_ipopt = options.verbose_ipopt;
  const auto optimum = optimize::EqualisationSolver(problem, *models[index(Direction::downstream)],
                                                    *models[index(Direction::upstream)])
                           .run();
  auto document = to_json(optimum, model_name, speed_kmh, static_uplift_N);
  add_basis(document, basis);
  store.record_optimum(std::nullopt, model_name, speed_kmh, document.dump());
  if (options.json) {
    std::cout << document.dump(2) << "\n";
  } else {
    print_optimum(std::cout, optimum, speed_kmh);
    print_basis(std::cout, basis);
  }
  return 0;  // an infeasible problem is an answer, reported as such, not an error
}

}  // namespace

void add_optimize_command(CLI::App& app, int& exit_status) {
  auto options = std::make_shared<OptimizeOptions>();
  auto* command = app.add_subcommand(
      "optimize", "Baffle angle that equalises the uplift in both directions within the window");
  add_study_options(*command, options->study);
  command
      ->add_option("--static-uplift", options->static_uplift_N,
                   "Static uplift in N (default: the campaign's, else the paper's)")
      ->check(non_negative_number())
      ->capture_default_str();
  command
      ->add_option("--window", options->window,
                   "Contact-force window: MIN:MAX in N, or en50367-ac[:LOWER] (default: the "
                   "campaign's, else the paper's)")
      ->capture_default_str();
  command
      ->add_option("--angles", options->angles,
                   "Baffle angle bounds MIN:MAX in deg (default: the campaign's, else the paper's)")
      ->capture_default_str();
  command->add_flag("--json", options->json, "Print one JSON object");
  command->add_flag("--ipopt-output", options->verbose_ipopt, "Show Ipopt's own output");
  command->callback([options, command, &exit_status] {
    note_given_options(*command, options->study);
    exit_status = run_optimize(*options);
  });
}

}  // namespace pantopt::app
