// data_paths: where pantopt's data folder is, and the files of the built-in model in it: the
// default calibrated parameter set and the paper's published tables it is calibrated to.
//
// The data folder is, first found:
//   1. $PANTOPT_DATA_DIR, when set and not empty (used as given, not checked);
//   2. <folder of the running executable>/../share/pantopt, when that folder exists: an installed
//      pantopt (`cmake --install`: <prefix>/bin/pantopt, data in <prefix>/share/pantopt); the
//      executable is read from /proc/self/exe;
//   3. the source tree's data/, compiled in: the build tree.
//
// Example:
//   #include "pantopt/pantograph/aero_model_file.hpp"
//   AeroModelParameters p = load_aero_model_parameters(default_model_parameters_path());
//   std::string tables = paper_data_dir();  // <data>/paper
#pragma once

#include <string>

namespace pantopt::pantograph {

// The data folder, in the order above; never empty. Looked up again on every call (the
// environment may change in between).
std::string pantopt_data_dir();

// <data>/models/reduced-350.toml: the calibrated set the `model` evaluator uses by default.
std::string default_model_parameters_path();

// <data>/paper: the paper's published tables (uplift_350kmh.csv, mesh_study.csv,
// drag_validation.csv).
std::string paper_data_dir();

}  // namespace pantopt::pantograph
