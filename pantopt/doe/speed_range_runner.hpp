// SpeedRangeRunner: one DOE campaign over several train speeds, with one pair of surrogates over
// (angle, speed), to a verified equalisation angle at each requested speed.
//
// Where CampaignRunner (campaign_runner.hpp) runs one speed, this runs the requested speeds
// together and spends fewer evaluations than one campaign per speed, since every evaluation
// informs the answer at every speed:
//  1. the initial design's angles at the lowest and at the highest requested speed, both
//     directions (with any point of a killed run still pending at a requested speed);
//  2. per direction, one model of the uplift coefficient C = U / q over (angle, speed)
//     (speed_model.hpp: fit_speed_models(), speed a Kriging input, linear trend in speed) fitted
//     to every finished evaluation at the requested speeds; at each requested speed (verified or
//     not), the equalisation problem with that speed's window and static uplift is solved on
//     the model's uplift at that speed (UpliftAtSpeed);
//  3. a speed is VERIFIED by an evaluation pair at that speed, by the rule of the one-speed
//     runner (verification.hpp: verify()), with the smallest noise floor of the requested speeds
//     as the floor (the one model averages the pairs of every speed, so the root sd at a low
//     speed can go below that speed's own floor); it stays verified while every later fit (which
//     knows the pairs evaluated since, at every speed) verifies it too: a later fit that does
//     not, or whose root lies beyond the tolerance from the answer while it verifies another
//     pair, re-opens the speed and checks it again in that round; so does any later fit with a
//     nugget when the verifying fit had none (an interpolating fit took the noise for signal);
//  4. otherwise the next batch, up to refine.batch angles, at most one per speed: every requested
//     speed, verified or not, has its proposal (batch_proposal.hpp: the estimate there, or the
//     contour criterion's best angle when the estimate was evaluated already). First the open
//     speeds whose root is pinned (root sd within what verify() accepts: they need only a pair
//     at their speed), the least certain first; then the proposals that most shrink the root
//     variance of the other open speeds and of the speeds midway between them and their
//     neighbours (speed_proposal.hpp; with noise, often a pair at the highest speed); with least
//     squares, those open speeds' own proposals, the least certain first. All evaluated in one
//     batch; then back to 2.
// The budget refine.max_evaluations counts every finished evaluation of the campaign at any of
// its speeds. A batch holds at most one angle per requested speed (so refine.batch beyond the
// number of speeds does not fill up). Each speed's CampaignResult counts every evaluation at its
// own speed when the run ends (a verified speed's answer is that of its verification).
//
// Example:
//   #include "pantopt/core/local_executor.hpp"
//   #include "pantopt/pantograph/model_evaluator.hpp"
//   ResultsStore store("speeds.db");
//   const std::int64_t campaign_id = store.ensure_campaign("speeds", "", "");
//   const auto evaluator = pantograph::make_model_evaluator("");  // the built-in model
//   LocalExecutor executor(2);
//   EvaluationLedger ledger(store, campaign_id, *evaluator, executor, "runs", nullptr);
//   std::vector<CampaignProblem> problems(3);     // the paper's case, at three speeds
//   problems[0].speed_kmh = 250.0;
//   problems[1].speed_kmh = 330.0;
//   problems[2].speed_kmh = 400.0;
//   SpeedRangeRunner runner(problems, ledger, nullptr);
//   std::vector<CampaignResult> results = runner.run();  // one per speed, in the given order
#pragma once

#include <vector>

#include "pantopt/doe/campaign_observer.hpp"
#include "pantopt/doe/campaign_problem.hpp"
#include "pantopt/doe/campaign_result.hpp"
#include "pantopt/doe/evaluation_ledger.hpp"

namespace pantopt::doe {

class SpeedRangeRunner {
 public:
  // problems: one per requested speed (two or more, distinct speeds), alike but for the speed,
  // the window and the static uplift; the angle bounds, the initial design, the refinement and
  // the surrogate settings and the air density are the first one's. observer may be null (silent);
  // it must outlive run(). Throws pantopt::Error for fewer than two speeds.
  SpeedRangeRunner(std::vector<CampaignProblem> problems, EvaluationLedger& ledger,
                   CampaignObserver* observer);
  std::vector<CampaignResult> run();

 private:
  std::vector<CampaignProblem> problems_;
  EvaluationLedger& ledger_;
  CampaignObserver* observer_;
};

}  // namespace pantopt::doe
