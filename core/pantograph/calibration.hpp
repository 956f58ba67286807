// calibration: fits the reduced model's eight parameters (reduced_model.hpp) by Ceres least squares
// to published uplifts and installed baffle lifts (the paper's Tables 3 and 5,
// data/paper/uplift_350kmh.csv). Every published number is one residual, model - published in N,
// all weighted equally; the parameters are bounded to physical ranges. The start point is generic
// (no offsets, 20 deg stalls, 0.01 m^2 areas, no-baffle uplifts as published), so the result
// depends only on the data (random starts reach the same minimum).
//
//   std::vector<PublishedUplift> rows = read_published_uplifts(default_published_uplifts_path());
//   CalibrationResult fit = calibrate_reduced_model(rows);
//   std::cout << format_residual_table(fit);
//   save_reduced_model_parameters(fit.parameters, "reduced-350.toml", "calibrated ...");
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "pantopt/core/design_point.hpp"
#include "pantopt/core/pantograph/reduced_model.hpp"

namespace pantopt {

struct PublishedUplift {
  DesignPoint point;                    // angle empty = no baffle
  double uplift_N = 0.0;                // aerodynamic uplift at the contact
  std::optional<double> baffle_lift_N;  // installed baffle's lift, when published
  std::string source;                   // e.g. "table3"
};

// Reads a CSV with '#' comment lines and the header columns direction, angle_deg, speed_kmh,
// uplift_N, baffle_lift_N (others ignored, source kept if present). Throws pantopt::Error naming
// file and line for a missing column or an unparsable value.
std::vector<PublishedUplift> read_published_uplifts(const std::string& csv_path);

struct CalibrationResidual {
  DesignPoint point;
  std::string quantity;  // "uplift_N" or "baffle_lift_N"
  std::string source;
  double published_N = 0.0;
  double model_N = 0.0;
  double residual_N() const { return model_N - published_N; }
};

struct CalibrationResult {
  ReducedModelParameters parameters;
  std::vector<CalibrationResidual> residuals;  // in row order, uplift before baffle lift
  double rms_N = 0.0;
  double max_abs_N = 0.0;
  bool converged = false;
  int iterations = 0;
  std::string solver_report;  // Ceres' brief report
};

// Throws pantopt::Error when rows hold fewer published numbers than parameters, or lack a row with
// a baffle for a direction, or a speed is not positive.
CalibrationResult calibrate_reduced_model(const std::vector<PublishedUplift>& rows,
                                          double reference_speed_kmh = 350.0);

// One line per residual: direction, angle, speed, quantity, published, model, residual; then rms
// and max.
std::string format_residual_table(const CalibrationResult& result);

}  // namespace pantopt
