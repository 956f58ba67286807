// calibration_targets: the numbers the built-in model is calibrated to, each with the bound the
// model must meet: the paper's published tables (data/paper/) or stored evaluations.
//
// Quantities and bounds: uplift_N (3 N), baffle_lift_N (5 N), strip_lift_N and panhead_lift_N
// (3 N), drag_N, strip_drag_N and panhead_drag_N (5 % of the value).
// Published: Tables 3 and 5 (uplift_350kmh.csv: every uplift and installed baffle lift), Table 1
// (mesh_study.csv: the finest mesh's strip and panhead lift and drag, knuckle-downstream, 350
// km/h), Table 2 (drag_validation.csv: total drag = Cd_CFD x q(350 km/h) x 1 m^2 per direction).
// Table 5's rows (the paper's verification at its optimum, 4.75 deg) weigh twice in the fit: they
// are the point the campaign verifies (equal weights leave its contact force 1.4 N below Table
// 5's).
//
// Example:
//   #include "pantopt/pantograph/data_paths.hpp"
//   std::vector<CalibrationTarget> t = published_calibration_targets(paper_data_dir());
//   // t[0].quantity == "uplift_N", t[0].tolerance == 3.0
//   const double bound = calibration_tolerance("uplift_N", 49.0);  // 3 N
#pragma once

#include <string>
#include <vector>

#include "pantopt/core/design_point.hpp"
#include "pantopt/core/evaluation.hpp"

namespace pantopt::pantograph {

struct CalibrationTarget {
  DesignPoint point;
  std::string quantity;    // see above
  double value = 0.0;      // N
  double tolerance = 0.0;  // N: |model - value| must not exceed it
  std::string source;      // "table3", "table1", "store:42", ...
  double weight = 1.0;     // of its residual in the fit (published Table 5 rows: 2)
};

// The bound of a quantity at a value (3 N, 5 N or 5 %). Throws pantopt::Error for an unknown
// quantity, listing the known ones.
double calibration_tolerance(const std::string& quantity, double value);

// Reads the three tables from paper_dir. Throws pantopt::Error naming file and line for a missing
// file or column or an unparsable value.
std::vector<CalibrationTarget> published_calibration_targets(const std::string& paper_dir);

// Every ok evaluation's uplift_N, its baffle_lift_N (with a baffle only) and the outputs drag_N,
// strip_lift_N, panhead_lift_N, strip_drag_N, panhead_drag_N it carries; source "<prefix><i>".
std::vector<CalibrationTarget> calibration_targets_from_evaluations(
    const std::vector<Evaluation>& evaluations, const std::string& source_prefix = "eval:");

}  // namespace pantopt::pantograph
