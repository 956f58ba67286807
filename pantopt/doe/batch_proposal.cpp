#include "pantopt/doe/batch_proposal.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

#include "pantopt/core/error.hpp"
#include "pantopt/doe/mismatch_model.hpp"
#include "pantopt/doe/verification.hpp"
#include "pantopt/surrogate/kriging.hpp"

namespace pantopt::doe {
namespace {

constexpr int kCriterionGridPoints = 2001;
constexpr double kFlatSlopeNPerDeg = 1e-9;  // as the solver's root sd: infinite below it

double distance_to_nearest(double angle, const std::vector<double>& angles) {
  double best = std::numeric_limits<double>::infinity();
  for (double a : angles) best = std::min(best, std::abs(a - angle));
  return best;
}

// Angles a pick must keep away from: `evaluated` by evaluated_spacing, `proposed` by
// proposed_spacing; and the part of the grid it may come from, [lo, hi].
struct Exclusion {
  const std::vector<double>& evaluated;
  const std::vector<double>& proposed;
  double evaluated_spacing_deg;
  double proposed_spacing_deg;
  double lo_deg = -std::numeric_limits<double>::infinity();
  double hi_deg = std::numeric_limits<double>::infinity();
};

// The angle of the grid, outside the exclusion, where the criterion on D is largest; none when it
// vanishes everywhere there.
std::optional<double> best_contour_angle(const MismatchModel& mismatch,
                                         const ProposalSettings& settings, const Exclusion& ex) {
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
    if (angle < ex.lo_deg || angle > ex.hi_deg) continue;
    if (distance_to_nearest(angle, ex.evaluated) < ex.evaluated_spacing_deg) continue;
    if (distance_to_nearest(angle, ex.proposed) < ex.proposed_spacing_deg) continue;
    const MismatchPrediction& m = predictions[i];
    const double score = contour_score(settings.criterion, m.mean_N, m.sd_N);
    if (score > best_score) {
      best_score = score;
      best_angle = angle;
    }
  }
  return best_angle;
}

// The model conditioned on one more sample at its own mean (kriging believer): a Kriging model
// with its hyperparameters held, any other surrogate trained again by the models' builder (a model
// without one cannot be conditioned: pantopt::Error).
std::shared_ptr<const surrogate::Surrogate> believed(const surrogate::Surrogate& model,
                                                     const surrogate::SurrogateBuilder* builder,
                                                     const surrogate::SampleSet& samples,
                                                     const std::vector<double>& x,
                                                     BelieverUpdate update) {
  surrogate::SampleSet extra(x.size());
  extra.add(x, model.predict(x).mean);
  const auto* kriging = dynamic_cast<const surrogate::Kriging*>(&model);
  if (kriging && update != BelieverUpdate::refit)
    return std::make_shared<const surrogate::Kriging>(
        kriging->conditioned_on(extra, update == BelieverUpdate::refactorise));
  if (!builder)
    throw Error("a believer step needs the builder that trained the models; these have none");
  surrogate::SampleSet all = samples;
  all.add(x, extra.outputs[0]);
  return builder->train(all);
}

}  // namespace

RootPosterior root_posterior(const MismatchModel& mismatch, double estimate_deg) {
  const auto p = mismatch.predict(estimate_deg);
  const double slope = std::abs(p.slope_N_per_deg);
  RootPosterior r;
  if (slope < kFlatSlopeNPerDeg) {
    r.sd_deg = r.noise_floor_deg = std::numeric_limits<double>::infinity();
    return r;
  }
  r.sd_deg = p.sd_N / slope;
  r.noise_floor_deg = mismatch.noise_sd_N() / slope;
  return r;
}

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
  const std::vector<double> none;
  const Exclusion anywhere{evaluated_deg, none, min_spacing_deg, 0.0};
  if (settings.batch <= 1) {  // one at a time: the estimate, else the criterion's best angle
    if (next.empty())
      if (const auto best = best_contour_angle(fitted, settings, anywhere)) next.push_back(*best);
    return next;
  }

  // A batch: near the root only, by its posterior sd s: within kRootWindowSd s (at least
  // kRootWindowSd tolerances) of the estimate.
  const RootPosterior root = root_posterior(fitted, estimate_deg);
  const double half_width = kRootWindowSd * std::max(root.sd_deg, tol);
  Exclusion near_root{evaluated_deg,
                      next,
                      min_spacing_deg,
                      tol,
                      estimate_deg - half_width,
                      estimate_deg + half_width};
  // Pinned (the verification rule would accept its sd): the estimate alone, or when it was
  // evaluated already, the one best angle near it (anywhere, when nothing near it is left).
  if (root.sd_deg <= accepted_root_sd_deg(tol, root.noise_floor_deg)) {
    if (next.empty()) {
      auto best = best_contour_angle(fitted, settings, near_root);
      if (!best) best = best_contour_angle(fitted, settings, anywhere);
      if (best) next.push_back(*best);
    }
    return next;
  }

  std::array<std::shared_ptr<const surrogate::Surrogate>, 2> believer;
  std::array<surrogate::SampleSet, 2> believer_samples = models.samples;
  while (static_cast<int>(next.size()) < settings.batch) {
    std::optional<MismatchModel> believed_mismatch;
    if (!next.empty()) {
      try {
        for (Direction d : kDirections) {
          const auto& model = believer[index(d)] ? *believer[index(d)] : models.model(d);
          const auto x = fitted.input(next.back());
          auto updated = believed(model, models.builder.get(), believer_samples[index(d)], x,
                                  settings.believer);
          believer_samples[index(d)].add(x, model.predict(x).mean);
          believer[index(d)] = std::move(updated);
        }
        believed_mismatch.emplace(*believer[0], *believer[1], settings.extra_inputs);
      } catch (const Error&) {
        break;  // a believed point the model cannot take: the batch is what it has
      }
    }
    auto best =
        best_contour_angle(believed_mismatch ? *believed_mismatch : fitted, settings, near_root);
    // A believer model can be so sure of itself that the criterion vanishes near the root; the
    // batch is then filled from the fitted models.
    if (!best && believed_mismatch) best = best_contour_angle(fitted, settings, near_root);
    if (!best) break;  // nothing left to learn about the zero near it
    next.push_back(*best);
  }
  return next;
}

}  // namespace pantopt::doe
