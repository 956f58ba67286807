#include "pantopt/doe/campaign_runner.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>

#include "pantopt/core/error.hpp"
#include "pantopt/doe/direction_models.hpp"

namespace pantopt::doe {
namespace {

constexpr int kCriterionGridPoints = 2001;

std::vector<DesignPoint> both_directions(const std::vector<double>& angles, double speed_kmh) {
  std::vector<DesignPoint> points;
  for (double angle : angles)
    for (Direction d : kDirections) points.push_back({angle, d, speed_kmh});
  return points;
}

// Evaluated uplifts by angle, for the angles that succeeded in both directions.
std::map<double, std::array<double, 2>> evaluated_pairs(const std::vector<Evaluation>& evals) {
  std::map<double, std::array<std::optional<double>, 2>> seen;
  for (const auto& e : evals)
    if (e.ok() && e.point.angle_deg)
      seen[*e.point.angle_deg][index(e.point.direction)] = e.uplift_N;
  std::map<double, std::array<double, 2>> pairs;
  for (const auto& [angle, uplifts] : seen)
    if (uplifts[0] && uplifts[1]) pairs[angle] = {*uplifts[0], *uplifts[1]};
  return pairs;
}

struct MismatchPrediction {
  double mean_N = 0.0;
  double sd_N = 0.0;
  double slope_N_per_deg = 0.0;
};

// A surrogate's input vector: the angle, then the problem's extra inputs.
std::vector<double> model_input(double angle_deg, const std::vector<double>& extra_inputs) {
  std::vector<double> x{angle_deg};
  x.insert(x.end(), extra_inputs.begin(), extra_inputs.end());
  return x;
}

MismatchPrediction predict_mismatch(const surrogate::Surrogate& down,
                                    const surrogate::Surrogate& up, double angle_deg,
                                    const std::vector<double>& extra_inputs) {
  const auto x = model_input(angle_deg, extra_inputs);
  const auto pd = down.predict(x);
  const auto pu = up.predict(x);
  return {pd.mean - pu.mean, std::sqrt(std::max(0.0, pd.variance + pu.variance)),
          pd.mean_gradient[0] - pu.mean_gradient[0]};
}

bool window_limit_active(const optimize::Optimum& optimum) {
  constexpr double kActiveN = 1e-3;
  for (const auto* r : {&optimum.down, &optimum.up})
    if (std::abs(r->contact_N - optimum.window.min_N) < kActiveN ||
        std::abs(r->contact_N - optimum.window.max_N) < kActiveN)
      return true;
  return false;
}

double distance_to_nearest(double angle, const std::vector<double>& angles) {
  double best = std::numeric_limits<double>::infinity();
  for (double a : angles) best = std::min(best, std::abs(a - angle));
  return best;
}

struct Verification {
  std::optional<double> angle_deg;  // the verified, evaluated angle; empty: not verified
  std::array<double, 2> uplifts_N{0.0, 0.0};
  double error_deg = 0.0;
  double noise_floor_deg = 0.0;
};

// Largest amount by which the contact forces static + uplift leave the window.
double window_violation_N(const std::array<double, 2>& uplifts_N, double static_N,
                          const WindowLimits& window) {
  double worst = 0.0;
  for (double u : uplifts_N)
    worst = std::max({worst, static_N + u - window.max_N, window.min_N - static_N - u});
  return worst;
}

// Is the estimate verified by an evaluated angle?
//  - feasible estimate: the evaluated angle c nearest to it must lie within tolerance, with the
//    mismatch over the slope at c within tolerance too (unless a window limit is active, where
//    the mismatch need not vanish): the evaluated mismatch, or with noisy evaluations (a Kriging
//    nugget) the surrogates' denoised one there; and the root's sd within tolerance, or within
//    half the noise floor sd(D noise) / |D'| when that is larger, since no evaluation pair pins
//    the zero more precisely than its own noise;
//  - no angle satisfies the window: the least violation may sit on a plateau (a saturated
//    direction) where its angle is ill-defined, so the evaluated angle of least evaluated
//    violation is verified when that violation is within tol x slope + 2 noise sd of the
//    surrogates' least violation.
Verification verify(const optimize::Optimum& estimate,
                    const std::map<double, std::array<double, 2>>& pairs,
                    const surrogate::Surrogate& down, const surrogate::Surrogate& up,
                    const optimize::EqualisationProblem& equalisation, double tol) {
  Verification v;
  const auto at_estimate =
      predict_mismatch(down, up, estimate.angle_deg, equalisation.extra_inputs);
  const double noise_sd_N = std::sqrt(down.noise_variance() + up.noise_variance());
  const double slope = std::abs(at_estimate.slope_N_per_deg);
  v.noise_floor_deg = slope > 0.0 ? noise_sd_N / slope : 0.0;
  // The root's sd may reach half the noise floor (about four evaluation pairs' worth of averaging)
  // when that exceeds the tolerance.
  const double accepted_sd_deg = std::max(tol, 0.5 * v.noise_floor_deg);
  if (pairs.empty()) return v;

  if (!estimate.feasible) {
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
    const auto x = model_input(*v.angle_deg, equalisation.extra_inputs);
    const double steepest_N_per_deg = std::max(std::abs(down.predict(x).mean_gradient[0]),
                                               std::abs(up.predict(x).mean_gradient[0]));
    const double accepted_N = tol * steepest_N_per_deg + 2.0 * noise_sd_N;
    v.error_deg = std::abs(*v.angle_deg - estimate.angle_deg);
    if (!(best_violation <= estimate.violation_N + accepted_N)) v.angle_deg.reset();
    return v;
  }

  double candidate = pairs.begin()->first;
  for (const auto& [angle, uplifts] : pairs)
    if (std::abs(angle - estimate.angle_deg) < std::abs(candidate - estimate.angle_deg))
      candidate = angle;
  if (std::abs(candidate - estimate.angle_deg) > tol) return v;
  const auto& uplifts = pairs.at(candidate);
  const auto mismatch = predict_mismatch(down, up, candidate, equalisation.extra_inputs);
  // With a nugget the surrogates' mean at c is the denoised mismatch there; without one it equals
  // the evaluated mismatch.
  const double mismatch_N = v.noise_floor_deg > 0.0 ? mismatch.mean_N : uplifts[0] - uplifts[1];
  double error_deg = std::abs(candidate - estimate.angle_deg);
  if (!window_limit_active(estimate) && std::abs(mismatch.slope_N_per_deg) > 0.0)
    error_deg = std::max(error_deg, std::abs(mismatch_N / mismatch.slope_N_per_deg));
  if (error_deg <= tol && estimate.root_sd_deg <= accepted_sd_deg) {
    v.angle_deg = candidate;
    v.uplifts_N = uplifts;
    v.error_deg = error_deg;
  }
  return v;
}

}  // namespace

CampaignRunner::CampaignRunner(CampaignProblem problem, EvaluationLedger& ledger,
                               std::ostream* progress)
    : problem_(std::move(problem)), ledger_(ledger), progress_(progress) {
  if (!(problem_.refine.tolerance_deg > 0.0)) throw Error("refine.tolerance_deg must be positive");
  if (problem_.refine.batch < 1) throw Error("refine.batch must be at least 1");
  if (problem_.initial_angles_deg.empty()) throw Error("the initial design has no angle");
  for (double a : problem_.initial_angles_deg)
    if (a < problem_.angle_min_deg || a > problem_.angle_max_deg)
      throw Error("initial design angle " + std::to_string(a) +
                  " deg lies outside the angle bounds");
}

CampaignResult CampaignRunner::run() {
  const auto& refine = problem_.refine;
  const double tol = refine.tolerance_deg;
  // Closer than this to an evaluated angle, a new evaluation adds little and makes the Kriging
  // correlation matrix nearly singular.
  const double min_spacing_deg = 0.2 * tol;
  optimize::EqualisationProblem equalisation;
  equalisation.angle_min_deg = problem_.angle_min_deg;
  equalisation.angle_max_deg = problem_.angle_max_deg;
  equalisation.static_uplift_N = problem_.static_uplift_N;
  equalisation.window = problem_.window;

  if (progress_)
    *progress_ << "initial design: " << problem_.initial_angles_deg.size()
               << " angles x 2 directions at " << problem_.speed_kmh << " km/h\n";
  // A killed run may have left points of any step pending (a refinement angle finished in one
  // direction only): they are finished with the design, or they could never be proposed again.
  auto first_points = both_directions(problem_.initial_angles_deg, problem_.speed_kmh);
  for (const auto& point : ledger_.pending(problem_.speed_kmh)) first_points.push_back(point);
  ledger_.evaluate(first_points);

  CampaignResult result;
  std::vector<Evaluation> evals;  // finished at this speed; every stop happens after a fresh read
  for (;;) {
    evals = ledger_.finished(problem_.speed_kmh);
    const int spent = static_cast<int>(evals.size());
    const auto models = fit_direction_models(evals, problem_.speed_kmh, problem_.surrogate);
    const auto& down = models.model(Direction::downstream);
    const auto& up = models.model(Direction::upstream);
    const auto estimate = optimize::EqualisationSolver(equalisation, down, up).run();
    result.iterations.push_back({estimate.angle_deg, estimate.root_sd_deg, spent});
    if (progress_)
      *progress_ << "iteration " << result.iterations.size() << ": estimate " << std::fixed
                 << std::setprecision(3) << estimate.angle_deg << " deg, sd "
                 << estimate.root_sd_deg << " deg, " << spent << " evaluations"
                 << (estimate.feasible ? "" : " (no angle satisfies the window)") << std::endl
                 << std::defaultfloat;

    const auto verification = verify(estimate, evaluated_pairs(evals), down, up, equalisation, tol);
    result.noise_floor_deg = verification.noise_floor_deg;
    if (verification.angle_deg) {
      auto at_angle =
          optimize::EqualisationSolver(equalisation, down, up).at(*verification.angle_deg);
      at_angle.root_sd_deg = estimate.root_sd_deg;
      at_angle.active_constraints = estimate.active_constraints;
      at_angle.status = estimate.status;
      result.optimum = at_angle;
      result.verified = true;
      result.verification_error_deg = verification.error_deg;
      result.evaluated_down_uplift_N = verification.uplifts_N[0];
      result.evaluated_up_uplift_N = verification.uplifts_N[1];
      result.stop_reason = "verified: evaluated at " + std::to_string(*verification.angle_deg) +
                           " deg" + (estimate.feasible ? "" : " (least-violating angle)");
      break;
    }
    result.optimum = estimate;
    const int directions = 2;
    int angles_left = (refine.max_evaluations - spent) / directions;
    if (angles_left <= 0) {
      result.stop_reason = "evaluation budget of " + std::to_string(refine.max_evaluations) +
                           " spent before the optimum was verified";
      break;
    }

    // Next angles: the estimate, then contour-criterion maxima with kriging-believer updates.
    std::vector<double> taken;
    for (const auto& e : evals)
      if (e.point.angle_deg) taken.push_back(*e.point.angle_deg);
    std::vector<double> next;
    if (distance_to_nearest(estimate.angle_deg, taken) >= min_spacing_deg)
      next.push_back(estimate.angle_deg);
    // The angle of the grid, away from `excluded`, where the criterion on D is largest; none when
    // it vanishes everywhere.
    const auto best_contour_angle = [&](const surrogate::Surrogate& md,
                                        const surrogate::Surrogate& mu,
                                        const std::vector<double>& excluded, double spacing_deg) {
      std::optional<double> best_angle;
      double best_score = 0.0;
      for (int i = 0; i < kCriterionGridPoints; ++i) {
        const double angle =
            problem_.angle_min_deg +
            (problem_.angle_max_deg - problem_.angle_min_deg) * i / (kCriterionGridPoints - 1);
        if (distance_to_nearest(angle, excluded) < spacing_deg) continue;
        const auto m = predict_mismatch(md, mu, angle, equalisation.extra_inputs);
        const double score = contour_score(refine.criterion, m.mean_N, m.sd_N);
        if (score > best_score) {
          best_score = score;
          best_angle = angle;
        }
      }
      return best_angle;
    };
    auto believer = models.samples;
    std::array<std::unique_ptr<surrogate::Surrogate>, 2> believed;
    const int batch = std::min(refine.batch, angles_left);
    while (static_cast<int>(next.size()) < batch) {
      const surrogate::Surrogate* md = &down;
      const surrogate::Surrogate* mu = &up;
      if (!next.empty()) {
        for (Direction d : kDirections) {
          const auto& model = models.model(d);
          const auto x = model_input(next.back(), equalisation.extra_inputs);
          believer[index(d)].add(x, model.predict(x).mean);
          believed[index(d)] = model.clone();
          believed[index(d)]->fit(believer[index(d)]);
        }
        md = believed[0].get();
        mu = believed[1].get();
      }
      std::vector<double> excluded = taken;
      excluded.insert(excluded.end(), next.begin(), next.end());
      auto best = best_contour_angle(*md, *mu, excluded, min_spacing_deg);
      // A believer refit can be so sure of itself (a Gaussian kernel) that the criterion vanishes
      // everywhere; the batch is then filled from the fitted models, a tolerance away from what is
      // proposed.
      if (!best && md != &down) best = best_contour_angle(down, up, excluded, tol);
      if (!best) break;  // nothing left to learn about the zero on this grid
      next.push_back(*best);
    }
    if (next.empty()) {
      result.stop_reason =
          "no angle left to evaluate: the surrogates are certain everywhere, "
          "but the estimate is not verified";
      break;
    }
    if (progress_) {
      *progress_ << "  next:";
      for (double a : next) *progress_ << " " << a << " deg";
      *progress_ << "\n";
    }
    const int before = ledger_.evaluations_run();
    ledger_.evaluate(both_directions(next, problem_.speed_kmh));
    if (ledger_.evaluations_run() == before) {
      result.stop_reason = "the proposed angles were all evaluated already";
      break;
    }
  }

  for (auto& e : evals) {
    ++result.evaluations;
    if (e.point.angle_deg &&
        std::find(result.angles_evaluated.begin(), result.angles_evaluated.end(),
                  *e.point.angle_deg) == result.angles_evaluated.end())
      result.angles_evaluated.push_back(*e.point.angle_deg);
    if (e.status == EvaluationStatus::failed) result.failed.push_back(std::move(e));
  }
  return result;
}

}  // namespace pantopt::doe
