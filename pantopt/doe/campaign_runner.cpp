#include "pantopt/doe/campaign_runner.hpp"

#include <algorithm>
#include <utility>

#include "pantopt/core/error.hpp"
#include "pantopt/doe/batch_proposal.hpp"
#include "pantopt/doe/direction_models.hpp"
#include "pantopt/doe/mismatch_model.hpp"
#include "pantopt/doe/verification.hpp"

namespace pantopt::doe {
namespace {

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

// Every evaluated angle, failed ones included: none is proposed again.
std::vector<double> angles_of(const std::vector<Evaluation>& evals) {
  std::vector<double> angles;
  for (const auto& e : evals)
    if (e.point.angle_deg) angles.push_back(*e.point.angle_deg);
  return angles;
}

// The verified angle as the result: the surrogates' values there, the estimate's solve status.
void report_verified(CampaignResult& result, const optimize::Optimum& estimate,
                     const Verification& verification, const optimize::EqualisationSolver& solver) {
  auto at_angle = solver.at(*verification.angle_deg);
  at_angle.root_sd_deg = estimate.root_sd_deg;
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

// Totals over the finished evaluations: count, distinct angles in order, failures.
void summarise(CampaignResult& result, std::vector<Evaluation> evals) {
  for (auto& e : evals) {
    ++result.evaluations;
    if (e.point.angle_deg &&
        std::find(result.angles_evaluated.begin(), result.angles_evaluated.end(),
                  *e.point.angle_deg) == result.angles_evaluated.end())
      result.angles_evaluated.push_back(*e.point.angle_deg);
    if (e.status == EvaluationStatus::failed) result.failed.push_back(std::move(e));
  }
}

}  // namespace

CampaignRunner::CampaignRunner(CampaignProblem problem, EvaluationLedger& ledger,
                               CampaignObserver* observer)
    : problem_(std::move(problem)),
      ledger_(ledger),
      observer_(observer ? observer : &no_observer()) {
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
  const auto equalisation = equalisation_of(problem_);
  const ProposalSettings proposal{problem_.angle_min_deg,    problem_.angle_max_deg,
                                  equalisation.extra_inputs, refine.criterion,
                                  refine.tolerance_deg,      refine.batch};

  observer_->on_design(problem_);
  // A killed run may have left points of any step pending (a refinement angle finished in one
  // direction only): they are finished with the design, or they could never be proposed again.
  auto first_points = both_directions(problem_.initial_angles_deg, problem_.speed_kmh);
  for (const auto& point : ledger_.pending(problem_.speed_kmh)) first_points.push_back(point);
  ledger_.evaluate(first_points);

  CampaignResult result;
  result.speed_kmh = problem_.speed_kmh;
  std::vector<Evaluation> evals;  // finished at this speed; every stop happens after a fresh read
  for (;;) {
    evals = ledger_.finished(problem_.speed_kmh);
    const int spent = static_cast<int>(evals.size());
    const auto models = fit_direction_models(evals, problem_.speed_kmh, problem_.surrogate);
    const auto& down = models.model(Direction::downstream);
    const auto& up = models.model(Direction::upstream);
    const optimize::EqualisationSolver solver(equalisation, down, up);
    const auto estimate = solver.run();
    result.iterations.push_back({estimate.angle_deg, estimate.root_sd_deg, spent});
    observer_->on_iteration(static_cast<int>(result.iterations.size()), estimate, spent);

    const MismatchModel mismatch(down, up, equalisation.extra_inputs);
    const auto verification =
        verify(estimate, evaluated_pairs(evals), mismatch, equalisation, refine.tolerance_deg);
    result.noise_floor_deg = verification.noise_floor_deg;
    if (verification.verified()) {
      report_verified(result, estimate, verification, solver);
      break;
    }
    result.optimum = estimate;
    const int angles_left = (refine.max_evaluations - spent) / static_cast<int>(kDirections.size());
    if (angles_left <= 0) {
      result.stop = StopReason::budget_spent;
      break;
    }
    auto settings = proposal;
    settings.batch = std::min(refine.batch, angles_left);
    const auto next = propose_angles(models, estimate.angle_deg, angles_of(evals), settings);
    if (next.empty()) {
      result.stop = StopReason::nothing_left_to_evaluate;
      break;
    }
    observer_->on_proposal(next);
    const int before = ledger_.evaluations_run();
    ledger_.evaluate(both_directions(next, problem_.speed_kmh));
    if (ledger_.evaluations_run() == before) {
      result.stop = StopReason::proposals_already_evaluated;
      break;
    }
  }
  result.stop_reason = stop_message(result.stop, result.optimum.angle_deg, refine.max_evaluations);
  summarise(result, std::move(evals));
  observer_->on_campaign_finished(result);
  return result;
}

}  // namespace pantopt::doe
