#include "pantopt/doe/campaign_runner.hpp"

#include <algorithm>
#include <utility>

#include "pantopt/doe/batch_proposal.hpp"
#include "pantopt/doe/detail/campaign_steps.hpp"
#include "pantopt/doe/direction_models.hpp"
#include "pantopt/doe/mismatch_model.hpp"
#include "pantopt/doe/verification.hpp"

namespace pantopt::doe {
using detail::angles_of;
using detail::both_directions;

CampaignRunner::CampaignRunner(CampaignProblem problem, EvaluationLedger& ledger,
                               CampaignObserver* observer)
    : problem_(std::move(problem)),
      ledger_(ledger),
      observer_(observer ? observer : &no_observer()) {
  detail::check_problem(problem_);
}

CampaignResult CampaignRunner::run() {
  const auto& refine = problem_.refine;
  const auto equalisation = detail::equalisation_of(problem_);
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
  std::string failing;            // the failure stop's sentence, when it stopped on failures
  std::string unverified;         // why the last check did not verify (unverified_note())
  for (;;) {
    evals = ledger_.finished(problem_.speed_kmh);
    failing = detail::failure_stop(evals, refine);
    if (!failing.empty()) {
      result.stop = StopReason::too_many_failures;
      break;
    }
    const int spent = static_cast<int>(evals.size());
    const auto models = fit_direction_models(evals, problem_.speed_kmh, problem_.surrogate);
    const auto& down = models.model(Direction::downstream);
    const auto& up = models.model(Direction::upstream);
    const optimize::EqualisationSolver solver(equalisation, down, up);
    const auto estimate = solver.run();
    result.iterations.push_back({estimate.angle_deg, estimate.root_sd_deg, spent});
    observer_->on_iteration(static_cast<int>(result.iterations.size()), problem_.speed_kmh,
                            estimate, spent);

    const MismatchModel mismatch(down, up, equalisation.extra_inputs);
    const auto verification =
        verify(estimate, evaluated_pairs(evals), mismatch, equalisation, refine.tolerance_deg);
    result.noise_floor_deg = verification.noise_floor_deg;
    result.accepted_sd_deg = verification.accepted_sd_deg;
    if (verification.verified()) {
      detail::report_verified(result, estimate, verification, solver);
      break;
    }
    result.optimum = estimate;
    unverified = unverified_note(verification, estimate, refine.tolerance_deg);
    const int angles_left = (refine.max_evaluations - spent) / static_cast<int>(kDirections.size());
    if (angles_left <= 0) {
      result.stop = StopReason::budget_spent;
      break;
    }
    auto settings = proposal;
    settings.batch = std::min(refine.batch, angles_left);
    // Where the window may yet be met, when that is what keeps an infeasible answer open.
    const double target_deg = verification.explore_deg.value_or(estimate.angle_deg);
    const auto next = propose_angles(models, target_deg, angles_of(evals), settings);
    if (next.empty()) {
      result.stop = StopReason::nothing_left_to_evaluate;
      break;
    }
    observer_->on_proposal(problem_.speed_kmh, next);
    const int before = ledger_.evaluations_run();
    ledger_.evaluate(both_directions(next, problem_.speed_kmh));
    if (ledger_.evaluations_run() == before) {
      result.stop = StopReason::proposals_already_evaluated;
      break;
    }
  }
  result.stop_reason =
      failing.empty() ? stop_message(result.stop, result.optimum.angle_deg, refine.max_evaluations)
                      : failing;
  if (failing.empty() && !result.verified) result.stop_reason += unverified;
  detail::summarise(result, std::move(evals));
  observer_->on_campaign_finished(result);
  return result;
}

}  // namespace pantopt::doe
