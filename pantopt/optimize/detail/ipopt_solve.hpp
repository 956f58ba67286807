// One Ipopt solve of the equalisation problem or of its least-violation fallback, from one start
// (private to pantopt::optimize; Ipopt itself stays inside ipopt_solve.cpp).
//
//   IpoptSettings settings{false, 1.0 / (typical_slope * typical_slope)};
//   SolveOutcome o = solve_equalisation(functions, -8.5, settings);
//   if (o.converged) use(o.angle_deg);   // o.status is Ipopt's return status, e.g.
//   "Solve_Succeeded"
#pragma once

#include <string>

#include "pantopt/optimize/detail/equalisation_functions.hpp"

namespace pantopt::optimize::detail {

struct IpoptSettings {
  bool print = false;            // Ipopt's iteration log and banner
  double objective_scale = 1.0;  // multiplies (m_down - m_up)^2 (Ipopt's obj_scaling_factor)
};

struct SolveOutcome {
  double start_deg = 0.0;
  double angle_deg = 0.0;  // the start itself when Ipopt returned no point
  std::string status;      // Ipopt's ApplicationReturnStatus as text
  bool converged = false;  // Solve_Succeeded or Solved_To_Acceptable_Level
};

// minimise (m_down - m_up)^2 over the angle bounds subject to the contact window in both
// directions (of contact -/+ K sd when robust_k = K > 0).
SolveOutcome solve_equalisation(const EqualisationFunctions& functions, double start_deg,
                                const IpoptSettings& settings);

// minimise t over (angle, t >= 0) subject to min - t <= contact_d - K s_d and
// contact_d + K s_d <= max + t in both directions (K = robust_k): the angle whose largest window
// violation is smallest.
SolveOutcome solve_least_violation(const EqualisationFunctions& functions, double start_deg,
                                   const IpoptSettings& settings);

}  // namespace pantopt::optimize::detail
