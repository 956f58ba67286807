#include "pantopt/doe/campaign/run_campaign.hpp"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <utility>
#include <vector>

#include "pantopt/core/command_evaluator.hpp"
#include "pantopt/core/error.hpp"
#include "pantopt/core/local_executor.hpp"
#include "pantopt/core/number_text.hpp"
#include "pantopt/core/results_store.hpp"
#include "pantopt/core/run_lock.hpp"
#include "pantopt/doe/campaign_runner.hpp"
#include "pantopt/doe/campaign_setup.hpp"
#include "pantopt/doe/design_check.hpp"
#include "pantopt/doe/evaluation_ledger.hpp"
#include "pantopt/doe/speed_range_runner.hpp"
#include "pantopt/doe/stored_results_check.hpp"

namespace pantopt::doe {

std::unique_ptr<Executor> make_executor(const ExecutorSpec& spec, const Evaluator& evaluator) {
  if (spec.kind == ExecutorKind::local) return std::make_unique<LocalExecutor>(spec.max_parallel);
  const BatchCommand* command = evaluator.batch_command();
  if (!command)
    throw Error(
        "[executor] kind = \"slurm\" runs a command per point as a batch job, but the "
        "evaluator (" +
        evaluator.fingerprint().substr(0, 40) +
        ") computes in this process: use [evaluator] kind = \"command\", or [executor] "
        "kind = \"local\"");
  SlurmSettings settings = spec.slurm;
  settings.max_parallel = spec.max_parallel;
  return std::make_unique<SlurmExecutor>(settings, *command);
}

namespace {

// Whether the store already holds the campaign (a run to resume). A store that cannot be read
// here is not one: the run's own opening of it says what is wrong.
bool resumes_a_stored_campaign(const CampaignSpec& spec) {
  std::error_code ignored;
  if (!std::filesystem::is_regular_file(spec.store_path, ignored)) return false;
  try {
    return ResultsStore::open_read_only(spec.store_path).campaign(spec.name).has_value();
  } catch (const Error&) {
    return false;
  }
}

// Before the design is spent (and before the store is touched).
void preflight_checks(const CampaignSpec& spec) {
  // 1. The program can be started (else every point of the design fails the same way).
  // 2. It is told the point (here, not when the file is read: a store's stored campaign text of
  //    an earlier pantopt must still read).
  if (spec.evaluator.kind == EvaluatorKind::command) {
    const CommandEvaluator command(spec.evaluator.command);
    for (const std::string& problem :
         {command.program_problem(),
          command.point_input_problem(spec.problem.speeds_kmh.size() > 1)})
      if (!problem.empty())
        throw Error(spec.file + ": [evaluator] " + problem +
                    " (pre-flight check: nothing was evaluated)");
  }
  // 3. The window admits a contact force at every speed: min < max and max > 0 (contact =
  //    static uplift + aerodynamic uplift, and the aerodynamic uplift may have either sign, so
  //    any such window can be met by some uplift; an empty one by none).
  for (double speed_kmh : spec.problem.speeds_kmh) {
    const WindowLimits limits = spec.problem.window.limits_at(speed_kmh);
    if (!(limits.min_N < limits.max_N) || !(limits.max_N > 0.0))
      throw Error(spec.file + ": [problem] the contact-force window (" +
                  spec.problem.window.describe() + ") is " + format_compact(limits.min_N) + " to " +
                  format_compact(limits.max_N) + " N at " + format_compact(speed_kmh) +
                  " km/h, which no contact force meets (it needs min < max and max > 0 N); "
                  "change the window or the speeds (pre-flight check: nothing was evaluated)");
  }
  // 4. The surrogates can be fitted to the initial design, whatever its evaluations return (not
  //    checked on a resumed campaign's store: a one-speed campaign fits its stored rows too).
  if (resumes_a_stored_campaign(spec)) return;
  std::vector<CampaignProblem> problems;
  for (double speed_kmh : spec.problem.speeds_kmh)
    problems.push_back(campaign_problem(spec, speed_kmh));
  const std::string design_problem = initial_design_problem(problems);
  if (!design_problem.empty())
    throw Error(spec.file + ": [design] the initial design (" +
                std::to_string(problems.front().initial_angles_deg.size()) + " angle(s)" +
                (problems.size() > 1 ? ", evaluated at the lowest and the highest speed" : "") +
                "): " + design_problem + " (pre-flight check: nothing was evaluated)");
}

void smoke_test(const CampaignSpec& spec, EvaluationLedger& ledger) {
  const auto& speeds = spec.problem.speeds_kmh;
  const double speed_kmh = *std::min_element(speeds.begin(), speeds.end());
  const CampaignProblem problem = campaign_problem(spec, speed_kmh);
  const DesignPoint point{problem.initial_angles_deg.empty()
                              ? 0.5 * (problem.angle_min_deg + problem.angle_max_deg)
                              : problem.initial_angles_deg.front(),
                          spec.problem.directions.front(), speed_kmh};
  const Evaluation result = ledger.evaluate({point}).front();
  if (result.status == EvaluationStatus::ok && result.uplift_N) return;
  throw Error(spec.file + ": [evaluator] smoke_test: the first design point (" + point.describe() +
              ") failed: " + (result.message.empty() ? "no uplift" : result.message) +
              (result.run_dir.empty() ? "" : " (run directory " + result.run_dir + ")") +
              "; nothing else was evaluated. Fix the evaluator, then `pantopt run --retry-failed " +
              spec.file + "`");
}

}  // namespace

CampaignRun run_campaign(const CampaignSpec& spec, CampaignObserver* observer,
                         const OptimumDocument& document, const OnSpeedResult& on_result,
                         const CampaignRunOptions& options) {
  const auto evaluator = make_evaluator(spec.evaluator);
  preflight_checks(spec);
  std::filesystem::create_directories(std::filesystem::path(spec.store_path).parent_path());
  // Before the store is touched (a file that is no store is refused before the lock file is made
  // beside it).
  ResultsStore::refuse_foreign_file(spec.store_path);
  RunLock lock = RunLock::acquire(spec.store_path, LockHolder::run);
  // The built-in model writes no run directories: only commands need their work_dir to themselves.
  std::optional<RunLock> work_dir_lock;
  if (spec.evaluator.kind == EvaluatorKind::command)
    work_dir_lock = RunLock::acquire_work_dir(spec.work_dir, spec.store_path);
  ResultsStore store(spec.store_path);
  CampaignRun run;
  run.resumed = store.campaign(spec.name).has_value();
  run.campaign_id = store.ensure_campaign(spec.name, spec.text, spec.text_hash);
  check_stored_results_apply(store, run.campaign_id, spec, evaluator->fingerprint());
  store.update_campaign_spec(run.campaign_id, spec.text, spec.text_hash);
  if (observer) observer->on_campaign_started(spec.name, spec.store_path, run.resumed);
  if (observer && !lock.taken_over_from().empty())
    observer->on_run_lock_taken_over(lock.taken_over_from());
  lock.takeover_reported();

  const auto executor = make_executor(spec.executor, *evaluator);
  EvaluationLedger ledger(store, run.campaign_id, *evaluator, *executor, spec.work_dir, observer,
                          {spec.evaluator.max_abs_uplift_N, options.retry_failed});
  if (spec.evaluator.smoke_test) smoke_test(spec, ledger);
  const std::string model_name = surrogate::to_string(spec.surrogate.kind);
  const auto& speeds_kmh = spec.problem.speeds_kmh;
  std::vector<CampaignResult> results;
  if (speeds_kmh.size() == 1) {
    results.push_back(
        CampaignRunner(campaign_problem(spec, speeds_kmh.front()), ledger, observer).run());
  } else {
    std::vector<CampaignProblem> problems;
    for (double speed_kmh : speeds_kmh) problems.push_back(campaign_problem(spec, speed_kmh));
    results = SpeedRangeRunner(std::move(problems), ledger, observer).run();
  }
  for (std::size_t i = 0; i < results.size(); ++i) {
    run.speeds.push_back({speeds_kmh[i], std::move(results[i])});
    store.record_optimum(run.campaign_id, model_name, speeds_kmh[i],
                         document(run.speeds.back().result, speeds_kmh[i]));
    if (on_result) on_result(run.speeds.back());
  }
  return run;
}

}  // namespace pantopt::doe
