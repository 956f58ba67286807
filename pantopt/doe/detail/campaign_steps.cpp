#include "pantopt/doe/detail/campaign_steps.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "pantopt/core/error.hpp"
#include "pantopt/core/number_text.hpp"

namespace pantopt::doe::detail {

void check_problem(const CampaignProblem& problem) {
  if (!(problem.refine.tolerance_deg > 0.0)) throw Error("refine.tolerance_deg must be positive");
  if (problem.refine.batch < 1) throw Error("refine.batch must be at least 1");
  if (problem.initial_angles_deg.empty()) throw Error("the initial design has no angle");
  for (double a : problem.initial_angles_deg)
    if (a < problem.angle_min_deg || a > problem.angle_max_deg)
      throw Error("initial design angle " + std::to_string(a) +
                  " deg lies outside the angle bounds");
}

std::vector<DesignPoint> both_directions(const std::vector<double>& angles, double speed_kmh) {
  std::vector<DesignPoint> points;
  for (double angle : angles)
    for (Direction d : kDirections) points.push_back({angle, d, speed_kmh});
  return points;
}

optimize::EqualisationProblem equalisation_of(const CampaignProblem& problem) {
  optimize::EqualisationProblem equalisation;
  equalisation.angle_min_deg = problem.angle_min_deg;
  equalisation.angle_max_deg = problem.angle_max_deg;
  equalisation.static_uplift_N = problem.static_uplift_N;
  equalisation.window = problem.window;
  return equalisation;
}

std::vector<double> angles_of(const std::vector<Evaluation>& evaluations) {
  std::vector<double> angles;
  for (const auto& e : evaluations)
    if (e.point.angle_deg) angles.push_back(*e.point.angle_deg);
  return angles;
}

void report_verified(CampaignResult& result, const optimize::Optimum& estimate,
                     const Verification& verification, const optimize::EqualisationSolver& solver) {
  auto at_angle = solver.at(*verification.angle_deg);
  at_angle.root_sd_deg = std::hypot(estimate.root_sd_deg, at_angle.angle_deg - estimate.angle_deg);
  at_angle.active_constraints = estimate.active_constraints;
  at_angle.status = estimate.status;
  at_angle.solve_status = estimate.solve_status;
  result.optimum = at_angle;
  result.verified = true;
  result.verification_error_deg = verification.error_deg;
  result.evaluated_down_uplift_N = verification.uplifts_N[0];
  result.evaluated_up_uplift_N = verification.uplifts_N[1];
  result.stop = estimate.feasible ? StopReason::verified : StopReason::verified_least_violating;
}

std::string failure_stop(const std::vector<Evaluation>& evaluations,
                         const RefinementSettings& refine) {
  const int window = std::min(kFailureWindow, static_cast<int>(evaluations.size()));
  if (window < kMinFailureWindow) return "";
  std::vector<const Evaluation*> latest;
  for (const auto& e : evaluations) latest.push_back(&e);
  std::stable_sort(latest.begin(), latest.end(), [](const Evaluation* a, const Evaluation* b) {
    return a->finished_at < b->finished_at;  // ISO 8601 UTC text sorts by time
  });
  latest.erase(latest.begin(), latest.end() - window);
  int failed = 0;
  const Evaluation* last_failed = nullptr;
  for (const Evaluation* e : latest)
    if (e->status == EvaluationStatus::failed) {
      ++failed;
      last_failed = e;
    }
  if (failed <= refine.max_failure_fraction * window) return "";
  return stop_message(StopReason::too_many_failures, 0.0, refine.max_evaluations) + " (" +
         std::to_string(failed) + " of the latest " + std::to_string(window) +
         " failed, more than max_failure_fraction " + format_compact(refine.max_failure_fraction) +
         "; the last at " + last_failed->point.describe() + ": " + last_failed->message + ")";
}

void summarise(CampaignResult& result, std::vector<Evaluation> evaluations) {
  for (auto& e : evaluations) {
    ++result.evaluations;
    if (e.point.angle_deg &&
        std::find(result.angles_evaluated.begin(), result.angles_evaluated.end(),
                  *e.point.angle_deg) == result.angles_evaluated.end())
      result.angles_evaluated.push_back(*e.point.angle_deg);
    if (e.status == EvaluationStatus::failed) result.failed.push_back(std::move(e));
  }
}

}  // namespace pantopt::doe::detail
