// IpoptSession: the Ipopt solves of one EqualisationSolver::run(), the equalisation problem from
// each start and its least-violation fallback, on one IpoptApplication (private to
// pantopt::optimize; Ipopt itself stays inside ipopt_solve.cpp).
//
//   IpoptSession ipopt(functions, {false, 1.0 / (typical_slope * typical_slope)});
//   SolveOutcome o = ipopt.solve_equalisation(-8.5);
//   if (o.converged) use(o.angle_deg);   // o.status is Ipopt's return status, e.g.
//   "Solve_Succeeded"; o.iterations Ipopt's iteration count
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "pantopt/optimize/detail/equalisation_functions.hpp"

namespace pantopt::optimize::detail {

struct IpoptSettings {
  bool print = false;            // Ipopt's iteration log and banner
  double objective_scale = 1.0;  // multiplies (m_down - m_up)^2 (Ipopt's obj_scaling_factor)
  // More Ipopt string options (name, value), set after pantopt's own: for tests that make Ipopt
  // fail (e.g. linear_solver "ma27" where HSL is absent). A name or value Ipopt refuses is a
  // pantopt::Error.
  std::vector<std::pair<std::string, std::string>> string_options;
};

struct SolveOutcome {
  double start_deg = 0.0;
  double angle_deg = 0.0;  // the start itself when Ipopt returned no point
  std::string status;      // Ipopt's ApplicationReturnStatus as text
  bool converged = false;  // Solve_Succeeded or Solved_To_Acceptable_Level
  int iterations = 0;      // Ipopt's iteration count
};

// One IpoptApplication, initialised once, for every solve of one EqualisationSolver::run(): the
// equalisation problem re-solved from each start (ReOptimizeTNLP on the same problem object), and
// the least-violation fallback. A solve that stops before Ipopt's algorithm (e.g. Invalid_Option)
// makes the next start a fresh OptimizeTNLP; an Ipopt exception escaping a solve is a
// pantopt::Error.
class IpoptSession {
 public:
  IpoptSession(const EqualisationFunctions& functions, const IpoptSettings& settings);
  ~IpoptSession();
  IpoptSession(const IpoptSession&) = delete;
  IpoptSession& operator=(const IpoptSession&) = delete;

  // minimise (m_down - m_up)^2 over the angle bounds subject to the contact window in both
  // directions (of contact -/+ K sd when robust_k = K > 0).
  SolveOutcome solve_equalisation(double start_deg);

  // minimise t over (angle, t >= 0) subject to min - t <= contact_d - K s_d and
  // contact_d + K s_d <= max + t in both directions (K = robust_k): the angle whose largest
  // window violation is smallest.
  SolveOutcome solve_least_violation(double start_deg);

  // How many equalisation solves all sessions of this process have run (for tests of the starts).
  static long equalisation_solves_in_process();

 private:
  struct State;  // Ipopt's types stay inside ipopt_solve.cpp
  std::unique_ptr<State> state_;
};

}  // namespace pantopt::optimize::detail
