#include "pantopt/doe/speed_range_runner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <utility>

#include "pantopt/core/error.hpp"
#include "pantopt/core/number_text.hpp"
#include "pantopt/core/speed.hpp"
#include "pantopt/doe/batch_proposal.hpp"
#include "pantopt/doe/detail/campaign_steps.hpp"
#include "pantopt/doe/detail/speed_batch.hpp"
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
  // Verified by a fit without a nugget: that fit took the evaluations for exact, so a later fit
  // that finds noise checks the verification again (see the round loop).
  bool verified_without_nugget = false;
  // Set when that check re-opened the speed: the sentence its stop reason then ends with, unless
  // it is verified again.
  std::string reopened_note;
  // Why the latest check did not verify (unverified_note()): an unverified stop says it.
  std::string unverified_note;
};

// A requested speed in one round: the latest fit's estimate and models there. Every speed is
// solved each round, the verified ones too, since a pair at any speed informs the others.
struct SpeedRound {
  SpeedState* state = nullptr;
  optimize::Optimum estimate;
  // Samples unused and no builder: a proposal of one angle never refits the models
  // (batch_proposal.hpp); the models are uplift-at-speed views of the speed model.
  DirectionModels models{{}, {surrogate::SampleSet(2), surrogate::SampleSet(2)}, nullptr};
  std::vector<Evaluation> evaluations;  // finished at its speed
  double slope_N_per_deg = 0.0;         // dD/d angle of its models at the estimate
  double noise_sd_N = 0.0;              // of D = down - up by its models (0 without a nugget)
  double noise_floor_deg = 0.0;         // of one pair at the estimate (0 without a nugget)
  optimize::EqualisationProblem equalisation;  // of its speed (window, static uplift there)
  Verification verification;     // this fit's check of the pairs at its speed (verify())
  std::vector<double> proposal;  // its next angle (empty: nothing left to learn there)

  bool has_nugget() const { return noise_sd_N > 0.0; }  // its models see noise
  MismatchModel mismatch() const {
    return MismatchModel(models.model(Direction::downstream), models.model(Direction::upstream),
                         equalisation.extra_inputs);
  }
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
  // The points this run has asked for (DesignPoint::key()): the fits see only those. A rerun on a
  // store that holds later rounds then replays the rounds as they were, each point it asks for
  // again being stored already, instead of verifying the speeds verified early on data they
  // never saw. A pending point of a killed run, evaluated above, joins when it is asked again.
  std::set<std::string> asked;
  for (const auto& point : detail::both_directions(shared.initial_angles_deg, lowest.speed_kmh))
    asked.insert(point.key());
  for (const auto& point : detail::both_directions(shared.initial_angles_deg, highest.speed_kmh))
    asked.insert(point.key());
  const auto asked_only = [&asked](std::vector<Evaluation> evaluations) {
    evaluations.erase(
        std::remove_if(evaluations.begin(), evaluations.end(),
                       [&](const Evaluation& e) { return !asked.count(e.point.key()); }),
        evaluations.end());
    return evaluations;
  };

  const SpeedModelSettings model_settings = speed_model_settings(shared);

  std::vector<std::string> fit_assumptions;  // of this round's fit: a speed finished now keeps them
  const auto finish = [&](SpeedState& state, StopReason stop, std::vector<Evaluation> evals,
                          const std::string& sentence = "") {
    auto& result = state.result;
    result.stop = stop;
    result.assumptions = fit_assumptions;
    result.stop_reason = sentence.empty()
                             ? stop_message(stop, result.optimum.angle_deg, refine.max_evaluations)
                             : sentence;
    if (!result.verified && sentence.empty()) result.stop_reason += state.unverified_note;
    result.stop_reason += state.reopened_note;
    detail::summarise(result, std::move(evals));
    state.finished = true;
    observer_->on_campaign_finished(result);
  };

  for (;;) {
    // Finished evaluations, per requested speed (states[i] is problems_[i]) and all together.
    std::vector<std::vector<Evaluation>> at_speed;
    std::vector<Evaluation> evals;
    for (const auto& problem : problems_) {
      at_speed.push_back(asked_only(ledger_.finished(problem.speed_kmh)));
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
    fit_assumptions = models.assumptions();

    std::vector<SpeedRound> rounds(states.size());
    for (std::size_t i = 0; i < states.size(); ++i) {
      auto& r = rounds[i];
      r.state = &states[i];
      r.evaluations = std::move(at_speed[i]);
      for (Direction d : kDirections)
        r.models.models[index(d)] = models.at_speed(d, states[i].problem->speed_kmh);
      r.equalisation = detail::equalisation_of(*states[i].problem);
      r.estimate =
          optimize::EqualisationSolver(r.equalisation, r.models.model(Direction::downstream),
                                       r.models.model(Direction::upstream))
              .run();
      const MismatchModel mismatch = r.mismatch();
      r.slope_N_per_deg = mismatch.predict(r.estimate.angle_deg).slope_N_per_deg;
      r.noise_floor_deg = noise_floor_deg(mismatch, r.estimate.angle_deg);
      r.noise_sd_N = mismatch.noise_sd_N();
    }
    // One model averages the pairs of every speed, so the root sd at any speed may go down to
    // half the smallest floor (that of the speed where a pair locates the zero best).
    std::vector<double> floors_deg;
    for (const auto& r : rounds) floors_deg.push_back(r.noise_floor_deg);
    const double campaign_floor_deg = smallest_noise_floor_deg(floors_deg);
    for (auto& r : rounds)
      r.verification = verify(r.estimate, evaluated_pairs(r.evaluations), r.mismatch(),
                              r.equalisation, refine.tolerance_deg, campaign_floor_deg);

    // A verified speed stays verified while each later fit verifies it too: a later fit knows
    // more (pairs at the other speeds inform this one), and its root may have moved from the
    // verified angle. A speed verified by a fit without a nugget took the evaluations for exact
    // (an interpolating fit follows their noise, and its root sd ignores it): a later fit that
    // finds noise checks it again in any case. A speed that fails the check is open again, and
    // this round's verification below checks it as any open speed.
    for (auto& r : rounds) {
      auto& state = *r.state;
      if (!state.finished || !state.result.verified) continue;
      const std::string verified_at =
          "verified at " + format_compact(state.result.optimum.angle_deg) + " deg" +
          (state.verified_without_nugget ? " by a fit without a nugget" : "");
      std::string reason;
      if (state.verified_without_nugget && r.has_nugget()) {
        reason = "this fit finds noise (noise sd of the mismatch " + format_compact(r.noise_sd_N) +
                 " N) and checks it again";
        state.reopened_note = " (re-opened: " + verified_at + ", before a later fit found noise)";
      } else {
        const Verification& check = r.verification;
        const std::string root = "this fit's root is " + format_compact(r.estimate.angle_deg) +
                                 " deg (sd " + format_compact(r.estimate.root_sd_deg) + " deg)";
        // Another pair nearer the root is taken only when the answer lies beyond the tolerance
        // from it: two acceptable pairs near the root do not take turns.
        const double answer_deg = state.result.optimum.angle_deg;
        if (!check.verified()) {
          reason = root + " and does not verify it";
        } else if (*check.angle_deg != answer_deg &&
                   std::abs(answer_deg - r.estimate.angle_deg) > refine.tolerance_deg) {
          reason = root + ", beyond the tolerance from it, and verifies the pair at " +
                   format_compact(*check.angle_deg) + " deg instead";
        } else {
          continue;
        }
        state.reopened_note =
            " (re-opened: " + verified_at + ", before a later fit no longer verified it)";
      }
      observer_->on_speed_reopened(state.result.speed_kmh, verified_at + "; " + reason);
      CampaignResult open_again;  // its iterations go on: this round adds the next one
      open_again.speed_kmh = state.result.speed_kmh;
      open_again.iterations = std::move(state.result.iterations);
      state.result = std::move(open_again);
      state.finished = false;
      state.verified_without_nugget = false;
    }

    std::vector<SpeedRound*> open;  // not verified by this fit
    for (auto& r : rounds) {
      auto& state = *r.state;
      if (state.finished) continue;
      auto& result = state.result;
      const auto& estimate = r.estimate;
      result.iterations.push_back({estimate.angle_deg, estimate.root_sd_deg, spent});
      observer_->on_iteration(static_cast<int>(result.iterations.size()), state.problem->speed_kmh,
                              estimate, spent);
      const Verification& verification = r.verification;
      result.noise_floor_deg = verification.noise_floor_deg;
      result.accepted_sd_deg = verification.accepted_sd_deg;
      state.unverified_note = unverified_note(verification, estimate, refine.tolerance_deg);
      if (verification.verified()) {
        const optimize::EqualisationSolver solver(r.equalisation,
                                                  r.models.model(Direction::downstream),
                                                  r.models.model(Direction::upstream));
        detail::report_verified(result, estimate, verification, solver);
        state.verified_without_nugget = !r.has_nugget();
        state.reopened_note.clear();
        finish(state, result.stop, r.evaluations);
        continue;
      }
      result.optimum = estimate;
      open.push_back(&r);
    }
    if (open.empty()) break;

    const int angles_left = (refine.max_evaluations - spent) / static_cast<int>(kDirections.size());
    if (angles_left <= 0) {
      for (auto* o : open) finish(*o->state, StopReason::budget_spent, std::move(o->evaluations));
      break;
    }
    for (auto& r : rounds) {
      const CampaignProblem& problem = *r.state->problem;
      // One angle per speed: the models at a speed are not refitted with believed values, so
      // the proposal never needs their samples.
      const ProposalSettings settings{problem.angle_min_deg, problem.angle_max_deg, {},
                                      refine.criterion,      refine.tolerance_deg,  1};
      r.proposal =
          propose_angles(r.models, r.verification.explore_deg.value_or(r.estimate.angle_deg),
                         detail::angles_of(r.evaluations), settings);
    }
    for (auto* o : open)
      if (o->proposal.empty())
        finish(*o->state, StopReason::nothing_left_to_evaluate, std::move(o->evaluations));
    open.erase(std::remove_if(open.begin(), open.end(),
                              [](const SpeedRound* o) { return o->state->finished; }),
               open.end());
    if (open.empty()) break;

    std::vector<detail::SpeedOption> options;
    for (const auto& r : rounds) {
      detail::SpeedOption o;
      o.speed_kmh = r.state->problem->speed_kmh;
      o.estimate_deg = r.estimate.angle_deg;
      o.root_sd_deg = r.estimate.root_sd_deg;
      o.feasible = r.estimate.feasible;
      o.accepted_sd_deg = r.verification.accepted_sd_deg;
      o.slope_N_per_deg = r.slope_N_per_deg;
      if (!r.proposal.empty()) o.proposal_deg = r.proposal.front();
      o.open = std::find(open.begin(), open.end(), &r) != open.end();
      options.push_back(o);
    }
    const auto chosen = detail::choose_speeds(
        options, models, static_cast<std::size_t>(std::min(refine.batch, angles_left)));
    std::vector<DesignPoint> next_points;
    for (std::size_t i : chosen) {
      const SpeedRound& r = rounds[i];
      observer_->on_proposal(r.state->problem->speed_kmh, r.proposal);
      for (const auto& point : detail::both_directions(r.proposal, r.state->problem->speed_kmh))
        next_points.push_back(point);
    }
    bool new_point = false;
    for (const auto& point : next_points) new_point = asked.insert(point.key()).second || new_point;
    ledger_.evaluate(next_points);
    if (!new_point) {
      // Nothing new was learnt, so the next round would propose the same points again.
      for (auto* o : open)
        finish(*o->state, StopReason::proposals_already_evaluated, std::move(o->evaluations));
      break;
    }
  }

  // A verified speed's answer is that of its (last) verification, but the pairs evaluated at its
  // speed afterwards (chosen for the other speeds) count among its evaluations too.
  std::vector<CampaignResult> results;
  for (auto& state : states) {
    auto& result = state.result;
    result.evaluations = 0;
    result.angles_evaluated.clear();
    result.failed.clear();
    detail::summarise(result, ledger_.finished(state.problem->speed_kmh));
    results.push_back(std::move(result));
  }
  return results;
}

}  // namespace pantopt::doe
