#include "pantopt/optimize/solve_status.hpp"

namespace pantopt::optimize {

std::string to_string(SolveStatus status) {
  switch (status) {
    case SolveStatus::solved:
      return "solved";
    case SolveStatus::no_start_converged:
      return "no-start-converged";
    case SolveStatus::least_violation_reached_window:
      return "least-violation-reached-window";
    case SolveStatus::infeasible:
      return "infeasible";
    case SolveStatus::evaluated_at_angle:
      return "evaluated-at-angle";
  }
  return "unknown";
}

}  // namespace pantopt::optimize
