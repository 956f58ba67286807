// Limit report (private to pantopt::optimize): which constraints of the equalisation problem are
// active at an angle (as text), and which window limits it breaks (as numbers and text), as an
// Optimum carries them.
//
//   active_constraints(f, s)  -> {"downstream contact >= 110 N", "angle <= 17 deg"}
//   broken_limits(f, s)       -> {{upstream, max, 192.3, 180, 12.3,
//                                  "upstream contact 192.3 N > 180 N by 12.3 N"}}
// With problem.robust_k = 2 the window functions are contact -/+ 2 sd:
//   {"downstream contact - 2 sd >= 110 N (robust K=2)"},
//   {"upstream contact + 2 sd 192.3 N > 180 N by 12.3 N (robust K=2)"}
#pragma once

#include <string>
#include <vector>

#include "pantopt/optimize/detail/equalisation_functions.hpp"

namespace pantopt::optimize::detail {

// A window limit is active within this distance, an angle bound within kActiveToleranceDeg.
inline constexpr double kActiveToleranceN = 1e-5;
inline constexpr double kActiveToleranceDeg = 1e-6;

std::vector<std::string> active_constraints(const EqualisationFunctions& functions,
                                            const AngleState& state);

// Window limits exceeded by more than kFeasibilityToleranceN.
std::vector<BrokenLimit> broken_limits(const EqualisationFunctions& functions,
                                       const AngleState& state);

}  // namespace pantopt::optimize::detail
