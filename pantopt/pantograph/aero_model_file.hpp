// aero_model_file: the built-in model's parameter set (aero_model.hpp) as a TOML file, the form it
// is committed in (data/models/reduced-350.toml) and `pantopt calibrate --out` writes.
//
// Example:
//   #include "pantopt/pantograph/data_paths.hpp"
//   AeroModelParameters p = load_aero_model_parameters(default_model_parameters_path());
//   save_aero_model_parameters(p, "my-model.toml", "calibrated to my CFD table");
//
// File layout (every key required; values of the calibrated ones at full precision):
//   name = "component-aero"
//   geometry = "pantographs/generic-1600.toml"    # relative to the data folder
//   [frame]      subcritical_cd, supercritical_cd, steepness, critical_reynolds
//   [strips]     lift_area_m2, drag_area_m2
//   [panhead.downstream] / [panhead.upstream]    lift_area_m2, drag_area_m2
//   [base]       drag_area_m2
//   [baffle]     stall_positive_deg, stall_negative_deg
//   [baffle.downstream] / [baffle.upstream]      offset_deg, effective_area_m2
#pragma once

#include <string>

#include "pantopt/pantograph/aero_model.hpp"

namespace pantopt::pantograph {

// Throws pantopt::Error naming the file and key when it cannot be read, a key is missing or has the
// wrong type, or a value is invalid (see validate()).
AeroModelParameters load_aero_model_parameters(const std::string& path);

// TOML text of the parameters at full precision (round-trips exactly), each line of comment
// prefixed with "# " at the top.
std::string aero_model_parameters_toml(const AeroModelParameters& parameters,
                                       const std::string& comment);

// Writes aero_model_parameters_toml() to path; throws pantopt::Error if it cannot.
void save_aero_model_parameters(const AeroModelParameters& parameters, const std::string& path,
                                const std::string& comment);

}  // namespace pantopt::pantograph
