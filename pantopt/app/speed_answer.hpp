// Speed answer: the equalisation answer at one speed from a stored study, the one computation
// behind `pantopt optimize` (one speed) and `pantopt sweep` (each speed of a list).
//
// The problem: the campaign's (stored_study.hpp: study_problem()), else the paper's; each of
// --static-uplift, --window, --angles, --air-density and the surrogate options given replaces its
// part (resolve_problem()). The model of the uplift at speed V (SpeedAnswers::at()):
//  - the study's successful baffle evaluations are all at V: one surrogate per direction over the
//    angle (doe::fit_direction_models);
//  - otherwise: the uplift-coefficient model of doe/speed_model.hpp through its UpliftAtSpeed
//    adapter (fitted once per SpeedAnswers and reused for every speed), with its assumptions and
//    its extrapolated flag in the answer's SpeedModelBasis, and a warning on the given stream when
//    V lies outside the speeds evaluated in both directions (SpeedModels::evaluated_range_kmh()).
// The window at V is ContactWindow::limits_at(V) (the EN 50367 AC rule and a window table change
// with the speed), the static uplift StaticUplift::at(V) (constant, or a table over speed); the
// air density (rho in q = rho v^2 / 2) is the campaign's air_density_kg_m3 or --air-density, used
// by the uplift-coefficient model (a per-speed fit needs none).
//
// Example:
//   #include <CLI/CLI.hpp>
//   #include <iostream>
//   #include "pantopt/core/results_store.hpp"
//   CLI::App command{"optimize"};
//   StudyOptions study;
//   ProblemOptions options;
//   add_study_options(command, study);
//   add_problem_options(command, options);  // --static-uplift, --window, --angles, --robust, ...
//   const GivenProblem given = check_given_problem(options, study);
//   ResultsStore store = open_existing_store(study.store_path);
//   const StudyProblem stored = study_problem(store, study);
//   SpeedAnswers answers(load_study_evaluations(store, study),
//                        resolve_problem(given, options, study, stored));
//   SpeedAnswer answer = answers.at(350.0, std::cerr);
//   bool usable = answer.optimum.is_usable();
//   std::optional<AngleBand> band = answer.band();  // the angles inside the window at 350 km/h
#pragma once

#include <CLI/CLI.hpp>
#include <array>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "pantopt/app/optimum_report.hpp"
#include "pantopt/app/stored_study.hpp"
#include "pantopt/core/contact_window.hpp"
#include "pantopt/core/evaluation.hpp"
#include "pantopt/core/number_text.hpp"
#include "pantopt/core/paper_case.hpp"
#include "pantopt/core/static_uplift.hpp"
#include "pantopt/doe/speed_model.hpp"
#include "pantopt/optimize/equalisation.hpp"
#include "pantopt/pantograph/baffle_aero.hpp"
#include "pantopt/surrogate/surrogate.hpp"

namespace pantopt::app {

// --static-uplift, --window, --angles, --air-density, --noise-over-speed, --robust and
// --ipopt-output as the command line gives them.
struct ProblemOptions {
  std::string static_uplift = format_compact(paper_case::kStaticUpliftN);  // N, or a table
  double air_density_kg_m3 = pantograph::kAirDensity_kg_m3;
  std::string noise_over_speed = doe::to_string(doe::SpeedNoise::force);
  std::string window =
      format_compact(paper_case::kWindowMinN) + ":" + format_compact(paper_case::kWindowMaxN);
  std::string angles =
      format_compact(paper_case::kAngleMinDeg) + ":" + format_compact(paper_case::kAngleMaxDeg);
  bool verbose_ipopt = false;
  // --robust K: the window holds mean contact +/- K predictive sd (optimize::EqualisationProblem).
  double robust_k = 0.0;
};

// --robust K's largest value: K sd beyond 10 is no margin a Gaussian model tells apart (the chance
// of 10 sd is 1e-23), and larger K only overflows.
inline constexpr double kMaxRobustK = 10.0;

// Registers --static-uplift, --window, --angles, --robust and the speed model's options (each
// command registers its own flags, e.g. --ipopt-output for verbose_ipopt).
void add_problem_options(CLI::App& command, ProblemOptions& options);

// Registers --air-density and --noise-over-speed only: the options of the uplift-coefficient
// model over speed, for the commands that fit models without solving (fit, predict).
void add_speed_model_options(CLI::App& command, ProblemOptions& options);

// The static uplift, window and angle bounds given on the command line, read before the store is
// opened.
struct GivenProblem {
  std::optional<StaticUplift> static_uplift;
  std::optional<ContactWindow> window;
  std::optional<std::pair<double, double>> angles_deg;
};

// Throws pantopt::Error naming the text of a bad --static-uplift, --window or --angles.
GivenProblem check_given_problem(const ProblemOptions& options, const StudyOptions& study);

// The problem after the campaign's defaults and the options given, at every speed.
struct ResolvedProblem {
  StaticUplift static_uplift = StaticUplift::constant(paper_case::kStaticUpliftN);
  ContactWindow window = ContactWindow::paper_default();
  double air_density_kg_m3 = pantograph::kAirDensity_kg_m3;
  doe::SpeedNoise noise_over_speed = doe::SpeedNoise::force;
  double angle_min_deg = paper_case::kAngleMinDeg;
  double angle_max_deg = paper_case::kAngleMaxDeg;
  surrogate::SurrogateOptions surrogate = surrogate::user_defaults();
  bool trend_given = false;  // --trend was given: it is the (angle, speed) model's trend too
  bool print_ipopt = false;
  double robust_k = 0.0;  // --robust: copied into each answer's EqualisationProblem
  // problem_source, problem_overrides (the options given among `override_names`) and
  // problem_text; no speed model.
  AnswerBasis basis;

  std::string model_name() const { return surrogate::to_string(surrogate.kind); }
};

// `override_names`: the options that replace a campaign's values when given (optimize: --speed,
// --static-uplift, ...), listed in the basis in that order. Throws pantopt::Error like
// surrogate_options().
ResolvedProblem resolve_problem(const GivenProblem& given, const ProblemOptions& options,
                                const StudyOptions& study, const StudyProblem& stored,
                                const std::vector<std::string>& override_names = {
                                    "--speed", "--static-uplift", "--window", "--angles",
                                    "--air-density", "--noise-over-speed", "--model", "--kernel",
                                    "--trend", "--nugget"});

// The band's grid: this many equal intervals over the angle bounds; each edge is then refined by
// bisection to kBandEdgeToleranceDeg.
inline constexpr int kBandGridIntervals = 2000;
inline constexpr double kBandEdgeToleranceDeg = 1e-9;

struct SpeedAnswer {
  double speed_kmh = 0.0;
  optimize::Optimum optimum;
  // The answer's basis: the problem's, plus the speed model when the uplift at this speed comes
  // from the uplift-coefficient model.
  AnswerBasis basis;
  // As solved: the window's limits and the static uplift at this speed.
  optimize::EqualisationProblem problem;
  ContactWindow window = ContactWindow::paper_default();  // the window in force (its kind)
  StaticUplift static_uplift = StaticUplift::constant(paper_case::kStaticUpliftN);
  // The uplift per direction over the angle at this speed (index(Direction)).
  std::array<std::shared_ptr<const surrogate::Surrogate>, 2> models;

  // The lowest and highest angle within the bounds at which both directions' contact forces lie
  // inside the window at this speed (EqualisationSolver::at(): 1e-6 N): the inside angles of a
  // grid of kBandGridIntervals intervals and the answer's own angle when it is inside (a limit
  // that touches the contact at the equal-uplift angle leaves that angle alone inside), each
  // outermost one refined by bisection towards its outside grid neighbour. Nothing when no angle
  // is inside. `contiguous` (when given) is set false when a grid angle between the edges is
  // outside the window.
  std::optional<AngleBand> band(bool* contiguous = nullptr) const;
  // to_json(optimum, ...) with add_in_force() and add_basis(), and robust_k when --robust K > 0
  // was given: `pantopt optimize --json`'s object.
  nlohmann::json to_json(const std::string& model_name) const;
};

class SpeedAnswers {
 public:
  SpeedAnswers(std::vector<Evaluation> evaluations, ResolvedProblem problem);

  const ResolvedProblem& problem() const { return problem_; }
  // The answer at speed_kmh (> 0); the warning of an extrapolation in speed goes to `warnings`.
  // Throws pantopt::Error when the models cannot be fitted.
  SpeedAnswer at(double speed_kmh, std::ostream& warnings);
  // The answer's speed, basis and models only (no problem, no solve): what `pantopt fit` shows.
  SpeedAnswer models_at(double speed_kmh, std::ostream& warnings);

 private:
  std::vector<Evaluation> evaluations_;
  std::vector<double> stored_speeds_kmh_;
  ResolvedProblem problem_;
  std::optional<doe::SpeedModels> speed_models_;  // fitted at the first speed that needs them
};

}  // namespace pantopt::app
