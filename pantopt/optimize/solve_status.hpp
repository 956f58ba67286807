// SolveStatus: how an equalisation Optimum was obtained, as a code beside its free-text status
// (Optimum::status keeps Ipopt's own words for people; code compares the enum).
//
// Example:
//   #include <iostream>
//   #include "pantopt/optimize/equalisation.hpp"
//   Optimum o;  // from EqualisationSolver::run()
//   if (o.solve_status == SolveStatus::infeasible) std::cerr << to_string(o.solve_status) << "\n";
//   if (o.is_usable()) std::cout << o.angle_deg << "\n";
#pragma once

#include <string>

namespace pantopt::optimize {

enum class SolveStatus {
  solved,              // Ipopt converged (Solve_Succeeded or Solved_To_Acceptable_Level) inside
                       // the window
  no_start_converged,  // no Ipopt start converged; the best feasible grid angle or point reported
  least_violation_reached_window,  // only the least-violation solve found a feasible angle
  infeasible,          // no angle keeps both contact forces in the window: the least-violating one
  evaluated_at_angle,  // EqualisationSolver::at(): no optimisation, the report at a given angle
};

// A short machine-readable name: "solved", "no-start-converged", "least-violation-reached-window",
// "infeasible", "evaluated-at-angle".
std::string to_string(SolveStatus status);

}  // namespace pantopt::optimize
