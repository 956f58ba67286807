#include "pantopt/doe/speed_proposal.hpp"

#include <array>
#include <cmath>

namespace pantopt::doe {

std::optional<std::vector<double>> root_variance_reductions(
    const SpeedModels& models, const std::vector<RootTarget>& targets,
    const std::vector<AngleAtSpeed>& candidates) {
  // One joint covariance per direction over the targets, then the candidates.
  std::vector<std::array<double, 2>> points;
  for (const auto& t : targets) points.push_back({t.angle_deg, t.speed_kmh});
  for (const auto& c : candidates) points.push_back({c.angle_deg, c.speed_kmh});
  const std::size_t n = points.size();
  const std::size_t first_candidate = targets.size();

  std::vector<double> reductions(candidates.size(), 0.0);
  for (Direction d : kDirections) {
    const auto covariance = models.uplift_covariance(d, points);
    if (!covariance) return std::nullopt;
    for (std::size_t k = 0; k < candidates.size(); ++k) {
      const std::size_t c = first_candidate + k;
      const double noise_N2 = models.at_speed(d, candidates[k].speed_kmh)->noise_variance();
      const double observed_N2 = (*covariance)[c * n + c] + noise_N2;
      if (!(observed_N2 > 0.0)) continue;  // a candidate the model knows exactly teaches nothing
      for (std::size_t t = 0; t < targets.size(); ++t) {
        const double slope = targets[t].slope_N_per_deg;
        if (!(std::abs(slope) > 0.0)) continue;
        const double cross_N2 = (*covariance)[t * n + c];
        reductions[k] += cross_N2 * cross_N2 / observed_N2 / (slope * slope);
      }
    }
  }
  return reductions;
}

}  // namespace pantopt::doe
