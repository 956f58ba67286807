// grid_starts(): the grid angles worth an Ipopt start in EqualisationSolver::run() (private to
// pantopt::optimize).
//
//   const std::vector<AngleState> states = functions.at_all(grid_angles_deg);
//   for (double start_deg : grid_starts(functions, states, problem.starts)) solve_from(start_deg);
#pragma once

#include <vector>

#include "pantopt/optimize/detail/equalisation_functions.hpp"

namespace pantopt::optimize::detail {

// Of each pair of neighbours in `states` (ascending angles) where m_down - m_up changes sign the
// one nearer zero, and each local minimum of (m_down - m_up)^2 (strictly below its left
// neighbour, not above its right one: one angle per plateau). Ordered inside the window first,
// then by objective, then by angle; at most `limit`; never empty (the first angle when nothing
// else qualifies).
std::vector<double> grid_starts(const EqualisationFunctions& functions,
                                const std::vector<AngleState>& states, int limit);

}  // namespace pantopt::optimize::detail
