// data_paths: where pantopt's data folder is, and the files of the built-in model in it: the
// default calibrated parameter set and the paper's published tables it is calibrated to.
//
// The data folder is PANTOPT_DATA_DIR from the environment when set (an installed binary), else the
// source tree's data/ compiled in.
//
//   AeroModelParameters p = load_aero_model_parameters(default_model_parameters_path());
//   std::string tables = paper_data_dir();  // <data>/paper
#pragma once

#include <string>

namespace pantopt::pantograph {

// The data folder: $PANTOPT_DATA_DIR if set and not empty, else the compiled-in data/.
std::string pantopt_data_dir();

// <data>/models/reduced-350.toml: the calibrated set the `model` evaluator uses by default.
std::string default_model_parameters_path();

// <data>/paper: the paper's published tables (uplift_350kmh.csv, mesh_study.csv,
// drag_validation.csv).
std::string paper_data_dir();

}  // namespace pantopt::pantograph
