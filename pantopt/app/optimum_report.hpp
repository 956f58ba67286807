// JSON and text forms of an equalisation Optimum, shared by `pantopt optimize` and `pantopt run`.
//
// JSON fields: angle_deg, uplift_N {downstream, upstream}, uplift_sd_N {...}, contact_N {...},
// window_N [min, max], window_extrapolated, feasible, status, model, speed_kmh, static_uplift_N,
// mismatch_N, mismatch_sd_N, root_sd_deg, active_constraints, broken_limits, violation_N.
//
// Example:
//   #include <iostream>
//   optimize::Optimum optimum;  // from optimize::EqualisationSolver::run()
//   std::cout << to_json(optimum, "kriging", 350.0, 80.0).dump(2) << "\n";
//   print_optimum(std::cout, optimum, 350.0);
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "pantopt/optimize/equalisation.hpp"

namespace pantopt::app {

nlohmann::json to_json(const optimize::Optimum& optimum, const std::string& model, double speed_kmh,
                       double static_uplift_N);
void print_optimum(std::ostream& out, const optimize::Optimum& optimum, double speed_kmh);

}  // namespace pantopt::app
