#include "pantopt/optimize/detail/grid_starts.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace pantopt::optimize::detail {

std::vector<double> grid_starts(const EqualisationFunctions& f, const std::vector<AngleState>& s,
                                int limit) {
  struct Start {
    bool feasible;
    double objective_N2;
    std::size_t index;
  };
  std::vector<Start> starts;
  std::vector<bool> taken(s.size(), false);
  const auto add = [&](std::size_t i) {
    if (taken[i]) return;
    taken[i] = true;
    starts.push_back({f.violation_N(s[i]) <= kFeasibilityToleranceN, s[i].objective_N2(), i});
  };
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double here = s[i].objective_N2();
    const bool below_left = i == 0 || here < s[i - 1].objective_N2();
    const bool not_above_right = i + 1 == s.size() || here <= s[i + 1].objective_N2();
    if (below_left && not_above_right) add(i);
    if (i + 1 < s.size() && (s[i].mismatch_N() < 0.0) != (s[i + 1].mismatch_N() < 0.0))
      add(std::abs(s[i].mismatch_N()) <= std::abs(s[i + 1].mismatch_N()) ? i : i + 1);
  }
  if (starts.empty()) add(0);
  std::sort(starts.begin(), starts.end(), [](const Start& a, const Start& b) {
    if (a.feasible != b.feasible) return a.feasible;
    if (a.objective_N2 != b.objective_N2) return a.objective_N2 < b.objective_N2;
    return a.index < b.index;
  });
  std::vector<double> angles;
  for (std::size_t k = 0; k < starts.size() && angles.size() < static_cast<std::size_t>(limit); ++k)
    angles.push_back(s[starts[k].index].angle_deg);
  return angles;
}

}  // namespace pantopt::optimize::detail
