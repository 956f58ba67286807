#include "pantopt/doe/detail/speed_batch.hpp"

#include <algorithm>
#include <numeric>

#include "pantopt/doe/mismatch_model.hpp"
#include "pantopt/doe/speed_proposal.hpp"

namespace pantopt::doe::detail {
namespace {

bool pinned(const SpeedOption& o) { return !o.feasible || o.root_sd_deg <= o.accepted_sd_deg; }

// The mismatch's slope dD/d angle of the models at a speed (N/deg).
double slope_at(const SpeedModels& models, double angle_deg, double speed_kmh) {
  return MismatchModel(*models.at_speed(Direction::downstream, speed_kmh),
                       *models.at_speed(Direction::upstream, speed_kmh), {})
      .predict(angle_deg)
      .slope_N_per_deg;
}

}  // namespace

std::vector<std::size_t> choose_speeds(const std::vector<SpeedOption>& options,
                                       const SpeedModels& models, std::size_t slots) {
  const auto less_certain_first = [&](std::size_t a, std::size_t b) {
    return options[a].root_sd_deg > options[b].root_sd_deg;
  };
  std::vector<std::size_t> first;  // open and pinned (or infeasible), with a proposal
  std::vector<std::size_t> loose;  // open, not pinned, with a proposal
  for (std::size_t i = 0; i < options.size(); ++i)
    if (options[i].open && options[i].proposal_deg)
      (pinned(options[i]) ? first : loose).push_back(i);
  std::stable_sort(first.begin(), first.end(), less_certain_first);
  std::stable_sort(loose.begin(), loose.end(), less_certain_first);
  std::vector<std::size_t> chosen;
  for (std::size_t i : first)
    if (chosen.size() < slots) chosen.push_back(i);
  if (chosen.size() == slots || loose.empty()) return chosen;

  // The roots to locate: the loose speeds' and those midway between each loose speed and its
  // neighbours (at the mean of their estimates).
  const auto is_loose = [&](std::size_t i) { return options[i].open && !pinned(options[i]); };
  std::vector<RootTarget> targets;
  for (std::size_t i : loose)
    targets.push_back({options[i].estimate_deg, options[i].speed_kmh, options[i].slope_N_per_deg});
  std::vector<std::size_t> by_speed(options.size());
  std::iota(by_speed.begin(), by_speed.end(), std::size_t{0});
  std::sort(by_speed.begin(), by_speed.end(), [&](std::size_t a, std::size_t b) {
    return options[a].speed_kmh < options[b].speed_kmh;
  });
  for (std::size_t k = 0; k + 1 < by_speed.size(); ++k) {
    const SpeedOption& a = options[by_speed[k]];
    const SpeedOption& b = options[by_speed[k + 1]];
    if (!is_loose(by_speed[k]) && !is_loose(by_speed[k + 1])) continue;
    const double speed_kmh = 0.5 * (a.speed_kmh + b.speed_kmh);
    const double angle_deg = 0.5 * (a.estimate_deg + b.estimate_deg);
    targets.push_back({angle_deg, speed_kmh, slope_at(models, angle_deg, speed_kmh)});
  }

  std::vector<std::size_t> proposers;
  std::vector<AngleAtSpeed> candidates;
  for (std::size_t i = 0; i < options.size(); ++i)
    if (options[i].proposal_deg && std::find(chosen.begin(), chosen.end(), i) == chosen.end()) {
      proposers.push_back(i);
      candidates.push_back({*options[i].proposal_deg, options[i].speed_kmh});
    }
  const auto gains = root_variance_reductions(models, targets, candidates);
  std::vector<std::size_t> order(proposers.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (gains)
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return (*gains)[a] > (*gains)[b]; });
  if (!gains || order.empty() || !((*gains)[order.front()] > 0.0)) {
    for (std::size_t i : loose)
      if (chosen.size() < slots) chosen.push_back(i);
    return chosen;
  }
  for (std::size_t k : order)
    if (chosen.size() < slots && (*gains)[k] > 0.0) chosen.push_back(proposers[k]);
  return chosen;
}

}  // namespace pantopt::doe::detail
