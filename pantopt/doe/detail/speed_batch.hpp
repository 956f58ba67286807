// Speed batch: which requested speeds' proposals the next batch of a campaign over several speeds
// evaluates (speed_range_runner.cpp). Internal to doe.
//
//  1. an open speed (not verified) whose root is pinned (root sd within its accepted sd), or with
//     no angle inside the window (the least violation), needs only an evaluation pair at its own
//     speed near its estimate: those speeds' proposals first, the least certain first;
//  2. then the proposals, at any requested speed (verified ones too: a pair at any speed informs
//     the others), that most shrink the root variance of the open speeds not pinned and of the
//     speeds midway between each of them and its neighbours (speed_proposal.hpp), largest
//     shrinkage first, only those that shrink it at all;
//  3. without a joint covariance (least squares), or when no proposal shrinks it, the open
//     speeds' own proposals, the least certain first.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "pantopt/doe/speed_model.hpp"

namespace pantopt::doe::detail {

// A requested speed in one round, as the batch choice sees it.
struct SpeedOption {
  double speed_kmh = 0.0;
  double estimate_deg = 0.0;  // the equalisation estimate at that speed
  double root_sd_deg = 0.0;
  bool feasible = true;                // false: no angle keeps the window, the least violation
  double accepted_sd_deg = 0.0;        // the root sd its verification accepts
  double slope_N_per_deg = 0.0;        // dD/d angle of the models at the estimate
  std::optional<double> proposal_deg;  // its next angle; none: nothing left to learn there
  bool open = false;                   // not verified yet
};

// Indices into `options` of the speeds whose proposals the next batch evaluates, in that order:
// at most `slots`, each with a proposal. `models` is the round's fit, which gives the joint
// covariance and the slopes at the midway speeds.
std::vector<std::size_t> choose_speeds(const std::vector<SpeedOption>& options,
                                       const SpeedModels& models, std::size_t slots);

}  // namespace pantopt::doe::detail
