// reduced_model_file: the reduced model's parameter set as a TOML file
// (data/models/reduced-350.toml), and where the default set and the paper's published uplifts live.
//
// The data folder is PANTOPT_DATA_DIR from the environment when set (an installed binary), else the
// source tree's data/ compiled in.
//
//   ReducedModelParameters p = load_reduced_model_parameters(default_model_parameters_path());
//   save_reduced_model_parameters(p, "my-model.toml", "calibrated to my CFD table");
//
// File layout:
//   name = "reduced-thin-wing"
//   reference_speed_kmh = 350.0
//   stall_positive_deg = ...
//   stall_negative_deg = ...
//   [downstream]            # and [upstream]
//   no_baffle_uplift_N = ...
//   offset_deg = ...
//   effective_area_m2 = ...
#pragma once

#include <string>

#include "pantopt/core/pantograph/reduced_model.hpp"

namespace pantopt {

// The data folder: $PANTOPT_DATA_DIR if set and not empty, else the compiled-in data/.
std::string pantopt_data_dir();

// <data>/models/reduced-350.toml
std::string default_model_parameters_path();

// <data>/paper/uplift_350kmh.csv
std::string default_published_uplifts_path();

// Throws pantopt::Error naming the file and key when it cannot be read, a key is missing or has the
// wrong type, or a value is invalid (see validate()).
ReducedModelParameters load_reduced_model_parameters(const std::string& path);

// TOML text of the parameters at full precision (round-trips exactly), each line of comment
// prefixed with "# " at the top.
std::string reduced_model_parameters_toml(const ReducedModelParameters& parameters,
                                          const std::string& comment);

// Writes reduced_model_parameters_toml() to path; throws pantopt::Error if it cannot.
void save_reduced_model_parameters(const ReducedModelParameters& parameters,
                                   const std::string& path, const std::string& comment);

}  // namespace pantopt
