#include "pantopt/doe/speed_range_runner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "pantopt/core/error.hpp"
#include "pantopt/core/speed.hpp"
#include "pantopt/doe/batch_proposal.hpp"
#include "pantopt/doe/detail/campaign_steps.hpp"
#include "pantopt/doe/mismatch_model.hpp"
#include "pantopt/doe/speed_model.hpp"
#include "pantopt/doe/verification.hpp"

namespace pantopt::doe {
namespace {

// One requested speed's progress.
struct SpeedState {
  const CampaignProblem* problem = nullptr;
  CampaignResult result;
  bool finished = false;
};

// A speed not verified by the latest fit: its estimate and its models there.
struct OpenSpeed {
  SpeedState* state = nullptr;
  optimize::Optimum estimate;
  // Samples unused: a proposal of one angle never refits the models (batch_proposal.hpp).
  DirectionModels models{{}, {surrogate::SampleSet(2), surrogate::SampleSet(2)}};
  std::vector<Evaluation> evaluations;  // finished at its speed
};

}  // namespace

SpeedRangeRunner::SpeedRangeRunner(std::vector<CampaignProblem> problems, EvaluationLedger& ledger,
                                   CampaignObserver* observer)
    : problems_(std::move(problems)),
      ledger_(ledger),
      observer_(observer ? observer : &no_observer()) {
  if (problems_.size() < 2)
    throw Error("a campaign over speeds needs two speeds or more (one speed: CampaignRunner)");
  for (std::size_t i = 0; i < problems_.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (same_speed(problems_[i].speed_kmh, problems_[j].speed_kmh))
        throw Error("a campaign over speeds was given the speed " +
                    std::to_string(problems_[i].speed_kmh) + " km/h twice");
  detail::check_problem(problems_.front());
}

std::vector<CampaignResult> SpeedRangeRunner::run() {
  const CampaignProblem& shared = problems_.front();
  const auto& refine = shared.refine;
  std::vector<SpeedState> states(problems_.size());
  for (std::size_t i = 0; i < problems_.size(); ++i) {
    states[i].problem = &problems_[i];
    states[i].result.speed_kmh = problems_[i].speed_kmh;
  }
  const auto by_speed = [](const CampaignProblem& a, const CampaignProblem& b) {
    return a.speed_kmh < b.speed_kmh;
  };
  const CampaignProblem& lowest = *std::min_element(problems_.begin(), problems_.end(), by_speed);
  const CampaignProblem& highest = *std::max_element(problems_.begin(), problems_.end(), by_speed);

  // The design's angles at the extreme speeds; the speeds between get theirs from the model.
  observer_->on_design(lowest);
  observer_->on_design(highest);
  auto first_points = detail::both_directions(shared.initial_angles_deg, lowest.speed_kmh);
  for (const auto& point : detail::both_directions(shared.initial_angles_deg, highest.speed_kmh))
    first_points.push_back(point);
  for (const auto& problem : problems_)
    for (const auto& point : ledger_.pending(problem.speed_kmh)) first_points.push_back(point);
  ledger_.evaluate(first_points);

  SpeedModelSettings model_settings;
  model_settings.surrogate = shared.surrogate;
  model_settings.air_density_kg_m3 = shared.air_density_kg_m3;

  const auto finish = [&](SpeedState& state, StopReason stop, std::vector<Evaluation> evals,
                          const std::string& sentence = "") {
    auto& result = state.result;
    result.stop = stop;
    result.stop_reason = sentence.empty()
                             ? stop_message(stop, result.optimum.angle_deg, refine.max_evaluations)
                             : sentence;
    detail::summarise(result, std::move(evals));
    state.finished = true;
    observer_->on_campaign_finished(result);
  };

  for (;;) {
    // Finished evaluations, per requested speed (states[i] is problems_[i]) and all together.
    std::vector<std::vector<Evaluation>> at_speed;
    std::vector<Evaluation> evals;
    for (const auto& problem : problems_) {
      at_speed.push_back(ledger_.finished(problem.speed_kmh));
      evals.insert(evals.end(), at_speed.back().begin(), at_speed.back().end());
    }
    const std::string failing = detail::failure_stop(evals, refine);
    if (!failing.empty()) {
      for (std::size_t i = 0; i < states.size(); ++i)
        if (!states[i].finished)
          finish(states[i], StopReason::too_many_failures, std::move(at_speed[i]), failing);
      break;
    }
    const int spent = static_cast<int>(evals.size());
    const SpeedModels models = fit_speed_models(evals, model_settings);

    std::vector<OpenSpeed> open;
    for (std::size_t i = 0; i < states.size(); ++i) {
      auto& state = states[i];
      if (state.finished) continue;
      const double speed_kmh = state.problem->speed_kmh;
      auto& result = state.result;
      OpenSpeed candidate;
      candidate.state = &state;
      candidate.evaluations = std::move(at_speed[i]);
      for (Direction d : kDirections)
        candidate.models.models[index(d)] = models.at_speed(d, speed_kmh);
      const auto& down = candidate.models.model(Direction::downstream);
      const auto& up = candidate.models.model(Direction::upstream);
      const auto equalisation = detail::equalisation_of(*state.problem);
      const optimize::EqualisationSolver solver(equalisation, down, up);
      candidate.estimate = solver.run();
      const auto& estimate = candidate.estimate;
      result.iterations.push_back({estimate.angle_deg, estimate.root_sd_deg, spent});
      observer_->on_iteration(static_cast<int>(result.iterations.size()), speed_kmh, estimate,
                              spent);

      const MismatchModel mismatch(down, up, equalisation.extra_inputs);
      const auto verification = verify(estimate, evaluated_pairs(candidate.evaluations), mismatch,
                                       equalisation, refine.tolerance_deg);
      result.noise_floor_deg = verification.noise_floor_deg;
      if (verification.verified()) {
        detail::report_verified(result, estimate, verification, solver);
        finish(state, result.stop, std::move(candidate.evaluations));
        continue;
      }
      result.optimum = estimate;
      open.push_back(std::move(candidate));
    }
    if (open.empty()) break;

    const int angles_left = (refine.max_evaluations - spent) / static_cast<int>(kDirections.size());
    if (angles_left <= 0) {
      for (auto& o : open) finish(*o.state, StopReason::budget_spent, std::move(o.evaluations));
      break;
    }
    // The least certain speeds first (an undefined root sd is the least certain of all).
    std::stable_sort(open.begin(), open.end(), [](const OpenSpeed& a, const OpenSpeed& b) {
      return a.estimate.root_sd_deg > b.estimate.root_sd_deg;
    });
    const std::size_t take = std::min<std::size_t>(
        open.size(), static_cast<std::size_t>(std::min(refine.batch, angles_left)));
    std::vector<DesignPoint> next_points;
    for (std::size_t k = 0; k < take; ++k) {
      auto& o = open[k];
      const CampaignProblem& problem = *o.state->problem;
      // One angle per speed: the models at a speed are not refitted with believed values, so
      // the proposal never needs their samples.
      const ProposalSettings settings{problem.angle_min_deg, problem.angle_max_deg, {},
                                      refine.criterion,      refine.tolerance_deg,  1};
      const auto next = propose_angles(o.models, o.estimate.angle_deg,
                                       detail::angles_of(o.evaluations), settings);
      if (next.empty()) {
        finish(*o.state, StopReason::nothing_left_to_evaluate, std::move(o.evaluations));
        continue;
      }
      observer_->on_proposal(problem.speed_kmh, next);
      for (const auto& point : detail::both_directions(next, problem.speed_kmh))
        next_points.push_back(point);
    }
    if (next_points.empty()) continue;  // the speeds left are refitted and asked again
    const int before = ledger_.evaluations_run();
    ledger_.evaluate(next_points);
    if (ledger_.evaluations_run() == before) {
      // Only the speeds that proposed learnt nothing; the others are asked in the next round.
      for (std::size_t k = 0; k < take; ++k)
        if (!open[k].state->finished)
          finish(*open[k].state, StopReason::proposals_already_evaluated,
                 std::move(open[k].evaluations));
    }
  }

  std::vector<CampaignResult> results;
  for (auto& state : states) results.push_back(std::move(state.result));
  return results;
}

}  // namespace pantopt::doe
