// CampaignProblem: what a campaign solves at one speed, in the doe layer's own types: the angle
// bounds, the static uplift and the window's limits there, the initial design, the refinement
// settings and the surrogate options. Defaults are the paper's case (core/paper_case.hpp).
//
// Example:
//   CampaignProblem problem;              // -17..17 deg, 350 km/h, 80 N, 110-180 N
//   problem.refine.tolerance_deg = 0.02;
//   problem.surrogate.kind = surrogate::ModelKind::kriging;
#pragma once

#include <iterator>
#include <vector>

#include "pantopt/core/contact_window.hpp"
#include "pantopt/core/paper_case.hpp"
#include "pantopt/doe/contour_criterion.hpp"
#include "pantopt/doe/speed_noise.hpp"
#include "pantopt/pantograph/baffle_aero.hpp"
#include "pantopt/surrogate/surrogate_options.hpp"

namespace pantopt::doe {

struct RefinementSettings {
  RefineCriterion criterion = RefineCriterion::expected_feasibility;
  double tolerance_deg = 0.05;
  int max_evaluations = 30;  // every finished evaluation of the campaign counts, failed ones too
  int batch = 1;             // angles proposed per iteration
  // Stop (StopReason::too_many_failures) when more than this fraction of the latest
  // kFailureWindow finished evaluations failed; 1 never stops.
  double max_failure_fraction = 0.5;
};

// How many of the latest finished evaluations the failure limit looks at: kFailureWindow, or all
// of them while there are fewer (a design of 2 or 3 angles that failed must stop on failures, not
// on the fit they leave impossible), from kMinFailureWindow on.
inline constexpr int kFailureWindow = 8;
inline constexpr int kMinFailureWindow = 4;

struct CampaignProblem {
  double angle_min_deg = paper_case::kAngleMinDeg;
  double angle_max_deg = paper_case::kAngleMaxDeg;
  double speed_kmh = paper_case::kSpeedKmh;
  double static_uplift_N = paper_case::kStaticUpliftN;
  WindowLimits window{paper_case::kWindowMinN, paper_case::kWindowMaxN, false};
  std::vector<double> initial_angles_deg{std::begin(paper_case::kDesignAnglesDeg),
                                         std::end(paper_case::kDesignAnglesDeg)};
  double air_density_kg_m3 = pantograph::kAirDensity_kg_m3;  // for models over speed
  SpeedNoise noise_over_speed = SpeedNoise::force;           // for models over speed
  RefinementSettings refine;
  surrogate::SurrogateOptions surrogate;
};

}  // namespace pantopt::doe
