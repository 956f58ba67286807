#include "pantopt/doe/campaign_setup.hpp"

#include "pantopt/core/error.hpp"
#include "pantopt/doe/design.hpp"

namespace pantopt::doe {

std::vector<double> initial_angles_deg(const DesignSpec& design, double angle_min_deg,
                                       double angle_max_deg) {
  if (design.kind == DesignKind::explicit_angles) return design.angles_deg;
  const InputBox box{{angle_min_deg}, {angle_max_deg}};
  DesignRows rows;
  switch (design.kind) {
    case DesignKind::grid:
      rows = grid_design(box, design.points);
      break;
    case DesignKind::lhs:
      rows = latin_hypercube_design(box, design.points, design.seed);
      break;
    case DesignKind::sobol:
      rows = sobol_design(box, design.points);
      break;
    case DesignKind::explicit_angles:
      break;
  }
  std::vector<double> angles;
  for (const auto& row : rows) angles.push_back(row[0]);
  return angles;
}

CampaignProblem campaign_problem(const CampaignSpec& spec, double speed_kmh) {
  // A spec built in code: the campaign-file reader refuses one direction at its line.
  if (spec.problem.directions.size() != 2)
    throw Error(spec.file +
                ": [problem] directions: equalising the uplift needs both running directions");
  CampaignProblem problem;
  problem.angle_min_deg = spec.problem.angle_min_deg;
  problem.angle_max_deg = spec.problem.angle_max_deg;
  problem.speed_kmh = speed_kmh;
  problem.static_uplift_N = spec.problem.static_uplift.at(speed_kmh);
  problem.window = spec.problem.window.limits_at(speed_kmh);
  problem.air_density_kg_m3 = spec.problem.air_density_kg_m3;
  problem.noise_over_speed = spec.problem.noise_over_speed;
  problem.initial_angles_deg =
      initial_angles_deg(spec.design, problem.angle_min_deg, problem.angle_max_deg);
  problem.refine = spec.refine;
  problem.refine.max_failure_fraction = spec.evaluator.max_failure_fraction;
  problem.surrogate = spec.surrogate;
  return problem;
}

}  // namespace pantopt::doe
