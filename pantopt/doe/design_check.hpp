// Design check: whether the surrogates a campaign fits after its initial design can be fitted to
// that design at all, found before any point is evaluated (a CFD evaluation takes hours; a design
// of one angle, or a quadratic model over angle and speed from the design's two speeds, cannot
// be fitted whatever the evaluations return).
//
// The check fits the campaign's own surrogates (its [surrogate] settings, over angle at one speed
// or over angle and speed at several) to a smooth, noise-free stand-in for the uplift at the
// design points the runner evaluates first (the design's angles in both directions; with several
// speeds at the lowest and the highest one). A fit that fails there fails on any evaluations.
//
// Example:
//   std::vector<CampaignProblem> problems(1);
//   problems[0].initial_angles_deg = {0.0};                 // one angle
//   std::string problem = initial_design_problem(problems);  // "... needs at least 2 ..."
#pragma once

#include <string>
#include <vector>

#include "pantopt/doe/campaign_problem.hpp"

namespace pantopt::doe {

// Empty when the first fit can succeed; else why not: two design angles the store takes for one
// point (closer than 1e-6 deg), or the fit's error, which names what it needs. One
// problem per requested speed (as CampaignRunner or SpeedRangeRunner take them), sharing the
// design and the surrogate settings of the first.
std::string initial_design_problem(const std::vector<CampaignProblem>& problems);

}  // namespace pantopt::doe
