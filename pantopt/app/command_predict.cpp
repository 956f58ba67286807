// pantopt predict --store FILE.db [--campaign NAME] [--angles -17:17:0.5 | A1,A2,...] [--speed V]
// [--air-density RHO] [--noise-over-speed force|coefficient] [--model ...] [--csv | --json]: the
// fitted surrogates' mean and standard deviation of the uplift per running direction on a grid of
// angles, for users' own plots.
//
// The models are those `pantopt optimize --speed V` solves with (speed_answer.hpp:
// SpeedAnswers::at(V)): one surrogate per direction over the angle when every successful baffle
// evaluation is at V, else the uplift-coefficient model at V. sd is the square root of the
// predictive variance (Kriging: the posterior's; least squares: the fitted mean's). --angles
// defaults to the problem's angle bounds in steps of 0.5 deg; angles outside them are predicted
// too (an extrapolation), angles beyond +/-90 deg are refused (core/design_point.hpp) as the
// option is parsed.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "pantopt/app/commands.hpp"
#include "pantopt/app/json_format.hpp"
#include "pantopt/app/number_checks.hpp"
#include "pantopt/app/speed_answer.hpp"
#include "pantopt/app/stored_study.hpp"
#include "pantopt/core/design_point.hpp"
#include "pantopt/core/error.hpp"
#include "pantopt/core/number_text.hpp"
#include "pantopt/core/results_store.hpp"

namespace pantopt::app {
namespace {

constexpr std::size_t kMaxAngles = 100000;
constexpr double kDefaultAngleStepDeg = 0.5;

struct PredictOptions {
  StudyOptions study;
  ProblemOptions problem;  // --air-density and --noise-over-speed only
  std::string angles;      // empty: the problem's bounds, kDefaultAngleStepDeg apart
  bool csv = false;
  bool json = false;
};

struct GridPrediction {
  std::vector<double> angles_deg;
  std::array<std::vector<double>, 2> mean_N;  // index(Direction)
  std::array<std::vector<double>, 2> sd_N;
};

// Every angle plausible (core's angle_out_of_range).
std::vector<double> parse_angles(const std::string& text) {
  return parse_plausible_grid(
      text, {"angles", "an angle", angle_out_of_range, kMaxAngles,
             "MIN:MAX:STEP in deg (MIN <= MAX, STEP > 0) or a list of angles, each within +/-" +
                 format_compact(kMaxAbsAngleDeg) + " deg, e.g. -17:17:0.5 or -5,0,5"});
}

GridPrediction predict_grid(const SpeedAnswer& answer, const std::vector<double>& angles_deg) {
  GridPrediction grid;
  grid.angles_deg = angles_deg;
  for (Direction d : kDirections) {
    const auto& model = *answer.models[index(d)];
    for (double angle : angles_deg) {
      const auto p = model.predict({angle});
      grid.mean_N[index(d)].push_back(p.mean);
      grid.sd_N[index(d)].push_back(std::sqrt(std::max(p.variance, 0.0)));
    }
  }
  return grid;
}

void print_csv(std::ostream& out, const GridPrediction& grid, double speed_kmh) {
  out << "angle_deg,speed_kmh,downstream_mean_N,downstream_sd_N,upstream_mean_N,upstream_sd_N\n";
  const auto down = index(Direction::downstream), up = index(Direction::upstream);
  for (std::size_t i = 0; i < grid.angles_deg.size(); ++i)
    out << format_round_trip(grid.angles_deg[i]) << ',' << format_round_trip(speed_kmh) << ','
        << format_round_trip(grid.mean_N[down][i]) << ',' << format_round_trip(grid.sd_N[down][i])
        << ',' << format_round_trip(grid.mean_N[up][i]) << ','
        << format_round_trip(grid.sd_N[up][i]) << '\n';
}

void print_text(std::ostream& out, const GridPrediction& grid, double speed_kmh,
                const std::string& model_name) {
  out << "uplift by " << model_name << " at " << format_compact(speed_kmh)
      << " km/h (mean +/- sd, N)\n";
  out << "  angle_deg          downstream                upstream\n";
  const auto down = index(Direction::downstream), up = index(Direction::upstream);
  for (std::size_t i = 0; i < grid.angles_deg.size(); ++i) {
    char line[160];
    std::snprintf(line, sizeof line, "  %9.3f  %10.3f +/- %8.3f  %10.3f +/- %8.3f\n",
                  grid.angles_deg[i], grid.mean_N[down][i], grid.sd_N[down][i], grid.mean_N[up][i],
                  grid.sd_N[up][i]);
    out << line;
  }
}

nlohmann::json to_json(const GridPrediction& grid, const SpeedAnswer& answer,
                       const std::string& model_name, const std::string& problem_source) {
  nlohmann::json document = {{"format_version", kJsonFormatVersion},
                             {"speed_kmh", answer.speed_kmh},
                             {"model", model_name},
                             {"problem_source", problem_source},
                             {"speed_model", answer.basis.speed_model.has_value()},
                             {"extrapolated", answer.basis.speed_model.has_value() &&
                                                  answer.basis.speed_model->extrapolated},
                             {"angles_deg", grid.angles_deg}};
  for (Direction d : kDirections)
    document[to_string(d)] = {{"mean_N", grid.mean_N[index(d)]}, {"sd_N", grid.sd_N[index(d)]}};
  return document;
}

int run_predict(const PredictOptions& options) {
  const auto& study_options = options.study;
  std::optional<std::vector<double>> angles;
  if (!options.angles.empty()) angles = parse_angles(options.angles);  // checked as it was parsed

  const ResultsStore store = open_existing_store(study_options.store_path);
  const StudyProblem study = study_problem(store, study_options);
  const double speed_kmh = study_speed_kmh(study, study_options);
  ResolvedProblem problem = resolve_problem({}, options.problem, study_options, study,
                                            {"--speed", "--air-density", "--noise-over-speed",
                                             "--model", "--kernel", "--trend", "--nugget"});
  if (!angles) {
    std::ostringstream range;
    range << format_round_trip(problem.angle_min_deg) << ':'
          << format_round_trip(problem.angle_max_deg) << ':' << kDefaultAngleStepDeg;
    angles = parse_angles(range.str());
  }
  SpeedAnswers answers(load_study_evaluations(store, study_options), std::move(problem));
  const std::string model_name = answers.problem().model_name();
  const SpeedAnswer answer = answers.at(speed_kmh, std::cerr);
  const GridPrediction grid = predict_grid(answer, *angles);
  if (options.json)
    std::cout << json_text(to_json(grid, answer, model_name, study.source), 2) << "\n";
  else if (options.csv)
    print_csv(std::cout, grid, speed_kmh);
  else
    print_text(std::cout, grid, speed_kmh, model_name);
  return 0;
}

}  // namespace

void add_predict_command(CLI::App& app, int& exit_status) {
  auto options = std::make_shared<PredictOptions>();
  auto* command = app.add_subcommand(
      "predict", "The surrogates' uplift mean and sd per direction on a grid of angles");
  add_study_options(*command, options->study);
  add_speed_model_options(*command, options->problem);
  command
      ->add_option("--angles", options->angles,
                   "Angles in deg: MIN:MAX:STEP or A1,A2,... (default: the problem's angle "
                   "bounds in steps of 0.5)")
      ->check(parsed_by(parse_angles, "angles"));
  auto* csv = command->add_flag("--csv", options->csv, "Print CSV (one row per angle)");
  command->add_flag("--json", options->json, "Print one JSON object")->excludes(csv);
  command->callback([options, command, &exit_status] {
    note_given_options(*command, options->study);
    exit_status = run_predict(*options);
  });
}

}  // namespace pantopt::app
