// pantopt calibrate [--store FILE.db] [--report] [--out FILE] [--parameters FILE]: refits the
// built-in model's calibrated values (pantograph/calibration.hpp) by Ceres least squares.
// Without --store it fits the paper's published tables (data/paper/); with --store, every stored
// ok evaluation's uplift_N, baffle_lift_N and drag/strip/panhead outputs. --report prints the
// target-vs-model table with each bound and PASS/FAIL; --out writes the calibrated parameter file.
// Exit status 1 when a target misses its bound. --parameters gives the template (fixed values and
// those the targets cannot identify; default: the committed set).
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "pantopt/app/commands.hpp"
#include "pantopt/app/output_file.hpp"
#include "pantopt/app/stored_study.hpp"
#include "pantopt/core/error.hpp"
#include "pantopt/core/results_store.hpp"
#include "pantopt/pantograph/aero_model_file.hpp"
#include "pantopt/pantograph/calibration.hpp"
#include "pantopt/pantograph/data_paths.hpp"

namespace pantopt::app {
namespace {

struct CalibrateOptions {
  std::string store_path;
  std::string out_path;
  std::string parameters_path;
  bool report = false;
};

int run_calibrate(const CalibrateOptions& options) {
  // Before the fit: a refused --out costs nothing.
  if (!options.out_path.empty())
    refuse_output_over_data(options.out_path, options.store_path, "--out");
  std::vector<pantograph::CalibrationTarget> targets;
  std::string described;
  if (options.store_path.empty()) {
    targets = pantograph::published_calibration_targets(pantograph::paper_data_dir());
    described = "the paper's Tables 1, 2, 3 and 5 (" + pantograph::paper_data_dir() + ")";
  } else {
    const ResultsStore store = open_existing_store(options.store_path);
    const std::vector<Evaluation> evaluations = load_study_evaluations(store, StudyOptions{});
    targets = pantograph::calibration_targets_from_evaluations(evaluations, "store:");
    if (targets.empty()) {
      throw Error("store " + options.store_path +
                  " holds no ok evaluation to calibrate to; run or import some first");
    }
    described = std::to_string(evaluations.size()) + " stored evaluations of " + options.store_path;
  }
  const std::string template_path = options.parameters_path.empty()
                                        ? pantograph::default_model_parameters_path()
                                        : options.parameters_path;
  const pantograph::CalibrationResult fit = pantograph::calibrate_aero_model(
      targets, pantograph::load_aero_model_parameters(template_path));
  std::cout << "calibrated to " << targets.size() << " targets from " << described << "\n"
            << fit.solver_report << "\n";
  if (!fit.held.empty()) {
    std::cout << "held at the template's values (not identified by the targets):";
    for (const std::string& name : fit.held) std::cout << " " << name;
    std::cout << "\n";
  }
  if (options.report) std::cout << pantograph::format_residual_table(fit.residuals);
  if (!options.out_path.empty()) {
    write_replacing(options.out_path,
                    pantograph::aero_model_parameters_toml(
                        fit.parameters,
                        "built-in model (pantograph/aero_model.hpp), written by `pantopt "
                        "calibrate`\ncalibrated to " +
                            described + "\n" + fit.solver_report));
    std::cout << "wrote " << options.out_path << "\n";
  }
  return fit.all_pass() ? 0 : 1;
}

}  // namespace

void add_calibrate_command(CLI::App& app, int& exit_status) {
  auto options = std::make_shared<CalibrateOptions>();
  auto* command = app.add_subcommand(
      "calibrate", "Refit the built-in model to the paper's tables or to stored evaluations");
  command->add_option("--store", options->store_path,
                      "Results store whose ok evaluations are the targets (default: the paper)");
  command->add_flag("--report", options->report,
                    "Print the published-vs-model table with bounds and PASS/FAIL");
  command->add_option("--out", options->out_path, "Write the calibrated parameter file here");
  command->add_option("--parameters", options->parameters_path,
                      "Template parameter file (default: the committed calibrated set)");
  command->callback([options, &exit_status] { exit_status = run_calibrate(*options); });
}

}  // namespace pantopt::app
