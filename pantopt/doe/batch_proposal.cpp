#include "pantopt/doe/batch_proposal.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

#include "pantopt/doe/mismatch_model.hpp"

namespace pantopt::doe {
namespace {

constexpr int kCriterionGridPoints = 2001;

double distance_to_nearest(double angle, const std::vector<double>& angles) {
  double best = std::numeric_limits<double>::infinity();
  for (double a : angles) best = std::min(best, std::abs(a - angle));
  return best;
}

// The angle of the grid, at least spacing_deg away from `excluded`, where the criterion on D is
// largest; none when it vanishes everywhere.
std::optional<double> best_contour_angle(const MismatchModel& mismatch,
                                         const ProposalSettings& settings,
                                         const std::vector<double>& excluded, double spacing_deg) {
  std::optional<double> best_angle;
  double best_score = 0.0;
  std::vector<double> angles(kCriterionGridPoints);
  for (int i = 0; i < kCriterionGridPoints; ++i)
    angles[static_cast<std::size_t>(i)] =
        settings.angle_min_deg +
        (settings.angle_max_deg - settings.angle_min_deg) * i / (kCriterionGridPoints - 1);
  const std::vector<MismatchPrediction> predictions = mismatch.predict_all(angles);
  for (std::size_t i = 0; i < angles.size(); ++i) {
    const double angle = angles[i];
    if (distance_to_nearest(angle, excluded) < spacing_deg) continue;
    const MismatchPrediction& m = predictions[i];
    const double score = contour_score(settings.criterion, m.mean_N, m.sd_N);
    if (score > best_score) {
      best_score = score;
      best_angle = angle;
    }
  }
  return best_angle;
}

}  // namespace

std::vector<double> propose_angles(const DirectionModels& models, double estimate_deg,
                                   const std::vector<double>& evaluated_deg,
                                   const ProposalSettings& settings) {
  const double tol = settings.tolerance_deg;
  // Closer than this to an evaluated angle, a new evaluation adds little and makes the Kriging
  // correlation matrix nearly singular.
  const double min_spacing_deg = 0.2 * tol;
  const MismatchModel fitted(models.model(Direction::downstream), models.model(Direction::upstream),
                             settings.extra_inputs);
  std::vector<double> next;
  if (distance_to_nearest(estimate_deg, evaluated_deg) >= min_spacing_deg)
    next.push_back(estimate_deg);

  auto believer = models.samples;
  std::array<std::unique_ptr<surrogate::Surrogate>, 2> believed;
  while (static_cast<int>(next.size()) < settings.batch) {
    std::optional<MismatchModel> believed_mismatch;
    if (!next.empty()) {
      for (Direction d : kDirections) {
        const auto& model = models.model(d);
        const auto x = fitted.input(next.back());
        believer[index(d)].add(x, model.predict(x).mean);
        believed[index(d)] = model.clone();
        believed[index(d)]->fit(believer[index(d)]);
      }
      believed_mismatch.emplace(*believed[0], *believed[1], settings.extra_inputs);
    }
    std::vector<double> excluded = evaluated_deg;
    excluded.insert(excluded.end(), next.begin(), next.end());
    auto best = best_contour_angle(believed_mismatch ? *believed_mismatch : fitted, settings,
                                   excluded, min_spacing_deg);
    // A believer refit can be so sure of itself (a Gaussian kernel) that the criterion vanishes
    // everywhere; the batch is then filled from the fitted models, a tolerance away from what is
    // proposed.
    if (!best && believed_mismatch) best = best_contour_angle(fitted, settings, excluded, tol);
    if (!best) break;  // nothing left to learn about the zero on this grid
    next.push_back(*best);
  }
  return next;
}

}  // namespace pantopt::doe
