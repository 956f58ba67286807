// calibration: fits the built-in model's fourteen calibrated values (aero_model.hpp) by Ceres
// least squares to calibration targets (calibration_targets.hpp): each target is one residual,
// weight x (model - target) / its bound, so the fit is in units of the bounds it must meet.
// Parameters are bounded to physical ranges; the start is generic (no offsets, 20 deg stalls, zero
// lift areas, Re_crit 2e5), so the result depends only on the data. Values the targets cannot
// identify are held at the template's: the drag areas without drag targets, the strips' lift
// without a strip_lift_N target (only the panhead's total reaches the uplift), a direction's baffle
// wing without a baffle row in it (and the stalls without any). Derivatives by central differences
// through the statics (one model evaluation is ~20 us).
//
// Example:
//   #include <iostream>
//   #include "pantopt/pantograph/aero_model_file.hpp"
//   #include "pantopt/pantograph/data_paths.hpp"
//   CalibrationResult fit =
//       calibrate_aero_model(published_calibration_targets(paper_data_dir()),
//                            load_aero_model_parameters(default_model_parameters_path()));
//   std::cout << format_residual_table(fit.residuals);
//   save_aero_model_parameters(fit.parameters, "reduced-350.toml", "calibrated ...");
#pragma once

#include <string>
#include <vector>

#include "pantopt/pantograph/aero_model.hpp"
#include "pantopt/pantograph/calibration_targets.hpp"

namespace pantopt::pantograph {

struct CalibrationResidual {
  CalibrationTarget target;
  double model = 0.0;
  double residual() const { return model - target.value; }
  bool pass() const;  // |residual| <= target.tolerance
};

struct CalibrationResult {
  AeroModelParameters parameters;
  std::vector<CalibrationResidual> residuals;  // in target order
  bool converged = false;
  int iterations = 0;
  std::vector<std::string> held;  // packed names held at the template's values
  std::string solver_report;      // Ceres' brief report
  bool all_pass() const;
};

// The model's value of a target's quantity at the target's point.
double model_value(const AeroModel& model, const CalibrationTarget& target);
std::vector<CalibrationResidual> model_residuals(const AeroModel& model,
                                                 const std::vector<CalibrationTarget>& targets);

// template_parameters gives the fixed values (name, geometry, Cd limits) and the held ones.
// geometry_dir as for AeroModel. Throws pantopt::Error when there are no targets.
CalibrationResult calibrate_aero_model(const std::vector<CalibrationTarget>& targets,
                                       const AeroModelParameters& template_parameters,
                                       const std::string& geometry_dir = "");

// One line per residual: direction, angle, speed, quantity, source, published, model, residual,
// bound, PASS/FAIL; then the count of passes.
std::string format_residual_table(const std::vector<CalibrationResidual>& residuals);

}  // namespace pantopt::pantograph
