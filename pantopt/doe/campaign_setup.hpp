// Campaign setup: from a campaign file's CampaignSpec to what the doe layer runs: the
// CampaignProblem at one speed (bounds, window limits at that speed, initial design angles,
// refinement and surrogate options, as the file gives them).
//
// Example:
//   CampaignSpec spec = load_campaign_spec("paper-350.toml");
//   CampaignProblem problem = campaign_problem(spec, spec.problem.speeds_kmh.front());
#pragma once

#include <vector>

#include "pantopt/doe/campaign/campaign_spec.hpp"
#include "pantopt/doe/campaign_problem.hpp"

namespace pantopt::doe {

// Angles of the initial design: explicit, or a grid / Latin hypercube / Sobol over the bounds.
std::vector<double> initial_angles_deg(const DesignSpec& design, double angle_min_deg,
                                       double angle_max_deg);

CampaignProblem campaign_problem(const CampaignSpec& spec, double speed_kmh);

}  // namespace pantopt::doe
