// What `pantopt mbs --geometry FILE --loads FILE.json [--json]` needs: the statics of one load set
// read from files, and its report as text or JSON (each component's contribution, the total
// uplift, the direct-equilibrium check).
//
// Example:
//   #include <iostream>
//   StaticsResult r = uplift_from_files("data/pantographs/generic-1600.toml", "loads.json");
//   std::cout << statics_report_text(r);   // or statics_report_json(r)
#pragma once

#include <optional>
#include <string>

#include "pantopt/pantograph/statics.hpp"

namespace pantopt::pantograph {

// At height_m, or at the geometry's working height when absent. Errors name the file at fault.
StaticsResult uplift_from_files(const std::string& geometry_path, const std::string& loads_path,
                                std::optional<double> height_m = std::nullopt);

// One line per loaded component (name, body, Fx_N, Fz_N, My_Nm, uplift_N), then the total:
//   "uplift_N 10.000000 (direct equilibrium 10.000000)".
std::string statics_report_text(const StaticsResult& result);

// {"geometry", "height_m", "raising_angle_deg", "dz_contact_da_m_per_rad", "uplift_N",
//  "equilibrium_uplift_N", "components": {name: {"body", "Fx_N", "Fz_N", "My_Nm", "uplift_N"}}}
std::string statics_report_json(const StaticsResult& result);

}  // namespace pantopt::pantograph
