#include "pantopt/doe/verification.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "pantopt/core/number_text.hpp"
#include "pantopt/doe/stop_reason.hpp"

namespace pantopt::doe {
namespace {

bool window_limit_active(const optimize::Optimum& optimum) {
  constexpr double kActiveN = 1e-3;
  for (const auto* r : {&optimum.down, &optimum.up})
    if (std::abs(r->contact_N - optimum.window.min_N) < kActiveN ||
        std::abs(r->contact_N - optimum.window.max_N) < kActiveN)
      return true;
  return false;
}

// Largest amount by which the contact forces static + uplift leave the window.
double window_violation_N(const std::array<double, 2>& uplifts_N, double static_N,
                          const WindowLimits& window) {
  double worst = 0.0;
  for (double u : uplifts_N)
    worst = std::max({worst, static_N + u - window.max_N, window.min_N - static_N - u});
  return worst;
}

// |secant slope| of the evaluated mismatch from c to the nearest other evaluated angle c2 that
// can say something about the slope at c: the surrogates' slope at c may be borrowed from
// elsewhere (from other speeds in a model over angle and speed, from a trend), and the mismatch
// over a too steep slope understates the distance to the root. A pair counts when
//  - it lies at least the tolerance away (closer pairs, e.g. near-duplicates from an import,
//    give a secant of round-off or noise),
//  - the secant has the sign of the surrogates' slope at c, and their slope keeps that sign on
//    [c, c2] (the stretch is monotone: no hump or extremum between whose far side flattens it),
//  - the noise of D leaves it uncertain by at most a quarter of itself
//    (sd = sqrt(2) noise_sd / |c - c2|).
// Infinity (no check) when no pair counts.
double evaluated_slope_N_per_deg(const EvaluatedPairs& pairs, double c,
                                 const MismatchModel& mismatch, double surrogate_slope_N_per_deg,
                                 double tol_deg) {
  constexpr double kInfinite = std::numeric_limits<double>::infinity();
  constexpr double kMaxRelativeSd = 0.25;
  constexpr int kMonotonyChecks = 16;  // points on (c, c2] where the surrogates' slope is asked
  const auto& at_c = pairs.at(c);
  std::vector<std::pair<double, double>> by_distance;  // (|c2 - c|, c2)
  for (const auto& pair : pairs)
    if (std::abs(pair.first - c) >= tol_deg)
      by_distance.emplace_back(std::abs(pair.first - c), pair.first);
  std::sort(by_distance.begin(), by_distance.end());
  for (const auto& [distance_deg, c2] : by_distance) {
    const auto& at_c2 = pairs.at(c2);
    const double secant_N_per_deg = ((at_c[0] - at_c[1]) - (at_c2[0] - at_c2[1])) / (c - c2);
    const double secant_sd_N_per_deg = std::sqrt(2.0) * mismatch.noise_sd_N() / distance_deg;
    if (!(secant_N_per_deg * surrogate_slope_N_per_deg > 0.0)) continue;
    if (secant_sd_N_per_deg > kMaxRelativeSd * std::abs(secant_N_per_deg)) continue;
    std::vector<double> between_deg;
    for (int k = 1; k <= kMonotonyChecks; ++k)
      between_deg.push_back(c + (c2 - c) * k / kMonotonyChecks);
    bool monotone = true;
    for (const auto& p : mismatch.predict_all(between_deg))
      monotone = monotone && p.slope_N_per_deg * surrogate_slope_N_per_deg > 0.0;
    if (monotone) return std::abs(secant_N_per_deg);
  }
  return kInfinite;
}

// An angle farther than max(tol, 5 % of the range) from every evaluated pair whose window
// violation could, within kPlausibleSd of the surrogates' means (the sds with the noise left
// out), lie below below_N (the evaluated least violation less what its verification accepts);
// none when no angle could. Of those, the one of least such optimistic violation, then of least
// mean violation over sd. Near an evaluated pair its evaluated violation says what the window
// does (with noisy evaluations the sd there shrinks only as noise / sqrt(pairs)); the unexplored
// stretches are the question. A marginal violation within the accepted slack is no question.
std::optional<double> plausibly_better_angle(const EvaluatedPairs& pairs,
                                             const MismatchModel& mismatch,
                                             const optimize::EqualisationProblem& equalisation,
                                             double tol, double below_N) {
  constexpr double kPlausibleSd = 2.0;
  constexpr int kGridAngles = 401;
  // An evaluated pair answers for the stretch of this half-width around it: the window is a
  // question of the range's coarse shape, and noisy evaluations keep the surrogates unsure at
  // every scale below it (an unexplored stretch then always remains otherwise).
  constexpr double kExploredFraction = 0.05;
  if (!(below_N > 0.0)) return std::nullopt;  // no violation lies below 0
  const double range_deg = equalisation.angle_max_deg - equalisation.angle_min_deg;
  const double explored_deg = std::max(tol, kExploredFraction * range_deg);
  std::vector<double> angles_deg;
  std::vector<double> points;
  for (int i = 0; i < kGridAngles; ++i) {
    const double angle = equalisation.angle_min_deg + range_deg * i / (kGridAngles - 1);
    const auto nearest = pairs.lower_bound(angle - explored_deg);
    if (nearest != pairs.end() && nearest->first <= angle + explored_deg) continue;
    angles_deg.push_back(angle);
    const auto x = mismatch.input(angle);
    points.insert(points.end(), x.begin(), x.end());
  }
  if (angles_deg.empty()) return std::nullopt;
  const std::size_t dim = mismatch.input(0.0).size();
  const auto outputs = surrogate::PredictOutputs::mean_variance;
  const std::array<surrogate::BatchPrediction, 2> predicted = {
      mismatch.down().predict_batch(points, dim, outputs),
      mismatch.up().predict_batch(points, dim, outputs)};
  constexpr double kNever = std::numeric_limits<double>::infinity();
  std::optional<double> best_angle;
  std::pair<double, double> best{kNever, kNever};  // (optimistic violation, violation / sd)
  for (std::size_t i = 0; i < angles_deg.size(); ++i) {
    std::pair<double, double> rank{0.0, 0.0};
    for (const auto& p : predicted) {
      const double contact_N = equalisation.static_uplift_N + p.mean[i];
      const double sd_N = std::sqrt(std::max(0.0, p.variance[i]));
      if (!std::isfinite(contact_N) || !std::isfinite(sd_N)) {
        rank = {kNever, kNever};
        break;
      }
      const double violation_N = std::max(
          {0.0, contact_N - equalisation.window.max_N, equalisation.window.min_N - contact_N});
      rank.first = std::max(rank.first, std::max(0.0, violation_N - kPlausibleSd * sd_N));
      rank.second = std::max(rank.second, violation_N == 0.0 ? 0.0
                                          : sd_N > 0.0       ? violation_N / sd_N
                                                             : kNever);
    }
    if (rank.first < below_N && rank < best) {
      best = rank;
      best_angle = angles_deg[i];
    }
  }
  return best_angle;
}

// No angle satisfies the window: the evaluated angle of least evaluated violation.
Verification verify_least_violation(Verification v, const optimize::Optimum& estimate,
                                    const EvaluatedPairs& pairs, const MismatchModel& mismatch,
                                    const optimize::EqualisationProblem& equalisation, double tol) {
  double best_violation = std::numeric_limits<double>::infinity();
  for (const auto& [angle, uplifts] : pairs) {
    const double violation =
        window_violation_N(uplifts, equalisation.static_uplift_N, equalisation.window);
    if (violation < best_violation) {
      best_violation = violation;
      v.angle_deg = angle;
      v.uplifts_N = uplifts;
    }
  }
  const auto x = mismatch.input(*v.angle_deg);
  const double steepest_N_per_deg = std::max(std::abs(mismatch.down().predict(x).mean_gradient[0]),
                                             std::abs(mismatch.up().predict(x).mean_gradient[0]));
  const double accepted_N = tol * steepest_N_per_deg + 2.0 * mismatch.noise_sd_N();
  v.error_deg = std::abs(*v.angle_deg - estimate.angle_deg);
  // A design that does not reach the feasible band leaves the surrogates unsure beyond it: the
  // estimate's infeasibility is the models' guess there, not yet shown.
  v.explore_deg =
      plausibly_better_angle(pairs, mismatch, equalisation, tol, best_violation - accepted_N);
  if (v.explore_deg) {
    v.verdict = VerificationVerdict::feasibility_uncertain;
    v.angle_deg.reset();
  } else if (best_violation <= estimate.violation_N + accepted_N) {
    v.verdict = VerificationVerdict::verified;
  } else {
    v.verdict = VerificationVerdict::violation_above_least;
    v.angle_deg.reset();
  }
  return v;
}

}  // namespace

EvaluatedPairs evaluated_pairs(const std::vector<Evaluation>& evaluations) {
  std::map<double, std::array<std::optional<double>, 2>> seen;
  for (const auto& e : evaluations)
    if (e.ok() && e.point.angle_deg)
      seen[*e.point.angle_deg][index(e.point.direction)] = e.uplift_N;
  EvaluatedPairs pairs;
  for (const auto& [angle, uplifts] : seen)
    if (uplifts[0] && uplifts[1]) pairs[angle] = {*uplifts[0], *uplifts[1]};
  return pairs;
}

double smallest_noise_floor_deg(const std::vector<double>& floors_deg) {
  double smallest = 0.0;
  for (double floor : floors_deg)
    if (floor > 0.0 && (smallest == 0.0 || floor < smallest)) smallest = floor;
  return smallest;
}

double noise_floor_deg(const MismatchModel& mismatch, double angle_deg) {
  const double slope = std::abs(mismatch.predict(angle_deg).slope_N_per_deg);
  return slope > 0.0 ? mismatch.noise_sd_N() / slope : 0.0;
}

double accepted_root_sd_deg(double tolerance_deg, double noise_floor_deg) {
  // Two sds within the tolerance: the answer lies within it with about 95 % probability (one sd
  // let noisy answers verify two tolerances off). Half the noise floor is about four evaluation
  // pairs' worth of averaging.
  return 0.5 * std::max(tolerance_deg, noise_floor_deg);
}

std::string unverified_note(const Verification& v, const optimize::Optimum& estimate,
                            double tolerance_deg) {
  const std::string last = "; the last check: ";
  const std::string estimate_deg = format_compact(estimate.angle_deg) + " deg";
  const std::string tolerance = "the tolerance " + format_compact(tolerance_deg) + " deg";
  switch (v.verdict) {
    case VerificationVerdict::verified:
      return "";
    case VerificationVerdict::nothing_evaluated:
      return last + "no angle was evaluated in both directions at this speed";
    case VerificationVerdict::candidate_too_far:
      return last + "no angle within " + tolerance + " of the estimate " + estimate_deg +
             " was evaluated in both directions";
    case VerificationVerdict::candidate_outside_window:
      return last + "each angle evaluated within " + tolerance + " of the estimate " +
             estimate_deg + " breaks the window or the angle bounds";
    case VerificationVerdict::mismatch_too_large:
      return last + "the evaluated angle " + format_compact(v.checked_deg.value_or(0.0)) +
             " deg nearest the estimate " + estimate_deg + " is " + format_compact(v.error_deg) +
             " deg off by its mismatch over the slope, beyond " + tolerance;
    case VerificationVerdict::root_sd_too_large: {
      if (!std::isfinite(estimate.root_sd_deg))
        return last + "the root sd is unbounded (the mismatch is flat at the estimate " +
               estimate_deg + ")";
      // Three decimals as the progress lines print sds, more when those would read equal.
      const bool close = std::abs(estimate.root_sd_deg - v.accepted_sd_deg) < 5e-4;
      const auto sd = [close](double sd_deg) { return format_fixed(sd_deg, close ? 6 : 3); };
      std::string why = "half the tolerance";
      if (v.floor_deg > tolerance_deg)
        why = std::string("half the ") +
              (v.floor_given ? "smallest noise floor of the campaign's speeds, " : "noise floor ") +
              sd(v.floor_deg) + " deg, larger than the tolerance";
      return last + "the root sd " + sd(estimate.root_sd_deg) + " deg is above the " +
             sd(v.accepted_sd_deg) + " deg accepted (" + why + ")";
    }
    case VerificationVerdict::violation_above_least:
      return last +
             "the least contact-window violation evaluated exceeds the surrogates' least "
             "by more than the tolerance allows";
    case VerificationVerdict::feasibility_uncertain:
      return v.explore_deg ? feasibility_uncertain_note(*v.explore_deg) : "";
  }
  return "";
}

Verification verify(const optimize::Optimum& estimate, const EvaluatedPairs& pairs,
                    const MismatchModel& mismatch,
                    const optimize::EqualisationProblem& equalisation, double tol,
                    std::optional<double> floor_deg) {
  Verification v;
  v.noise_floor_deg = noise_floor_deg(mismatch, estimate.angle_deg);
  v.floor_given = floor_deg.has_value();
  v.floor_deg = floor_deg.value_or(v.noise_floor_deg);
  v.accepted_sd_deg = accepted_root_sd_deg(tol, v.floor_deg);
  if (pairs.empty()) return v;
  if (!estimate.feasible)
    return verify_least_violation(v, estimate, pairs, mismatch, equalisation, tol);

  // The evaluated angle nearest the estimate among those within tolerance that keep inside the
  // window as the answer would be reported there (EqualisationSolver::at: the surrogates' contact
  // forces, denoised with a nugget, robust_k included): an angle outside it does not verify an
  // estimate inside the window, however near it lies, since the answer would be that infeasible
  // angle. On an active limit the estimate sits on the window's edge, and an evaluated angle next
  // to it lies on either side by round-off or noise: the nearest one within tolerance counts.
  std::vector<std::pair<double, double>> within_tol;  // (|c - estimate|, c)
  for (const auto& pair : pairs) {
    const double distance = std::abs(pair.first - estimate.angle_deg);
    if (distance <= tol) within_tol.emplace_back(distance, pair.first);
  }
  if (within_tol.empty()) {
    v.verdict = VerificationVerdict::candidate_too_far;
    return v;
  }
  std::sort(within_tol.begin(), within_tol.end());
  const bool on_limit = window_limit_active(estimate);
  const optimize::EqualisationSolver report(equalisation, mismatch.down(), mismatch.up());
  const auto inside_window = [&](double angle) {
    return angle >= equalisation.angle_min_deg && angle <= equalisation.angle_max_deg &&
           report.at(angle).feasible;  // at() refuses an angle beyond the bounds (imported rows)
  };
  std::optional<double> chosen;
  for (const auto& [distance, angle] : within_tol)
    if (on_limit || inside_window(angle)) {
      chosen = angle;
      break;
    }
  if (!chosen) {
    v.verdict = VerificationVerdict::candidate_outside_window;
    return v;
  }
  const double candidate = *chosen;
  const auto& uplifts = pairs.at(candidate);
  const auto at_candidate = mismatch.predict(candidate);
  // With a nugget the surrogates' mean at c is the denoised mismatch there; without one it equals
  // the evaluated mismatch.
  const double mismatch_N = v.noise_floor_deg > 0.0 ? at_candidate.mean_N : uplifts[0] - uplifts[1];
  double error_deg = std::abs(candidate - estimate.angle_deg);
  if (!on_limit) {
    double slope_N_per_deg = std::abs(at_candidate.slope_N_per_deg);
    slope_N_per_deg = std::min(
        slope_N_per_deg,
        evaluated_slope_N_per_deg(pairs, candidate, mismatch, at_candidate.slope_N_per_deg, tol));
    if (slope_N_per_deg > 0.0)
      error_deg = std::max(error_deg, std::abs(mismatch_N) / slope_N_per_deg);
  }
  v.checked_deg = candidate;
  v.error_deg = error_deg;
  if (!(error_deg <= tol)) {
    v.verdict = VerificationVerdict::mismatch_too_large;
  } else if (!(estimate.root_sd_deg <= v.accepted_sd_deg)) {
    v.verdict = VerificationVerdict::root_sd_too_large;
  } else {
    v.verdict = VerificationVerdict::verified;
    v.angle_deg = candidate;
    v.uplifts_N = uplifts;
  }
  return v;
}

}  // namespace pantopt::doe
