// Executor: where evaluations run, shaped for a batch scheduler: submit a job and get an id the
// store can keep, poll for finished jobs, cancel one, re-attach to jobs of a previous process.
// LocalExecutor (local_executor.hpp) runs them on worker threads of this process; SlurmExecutor
// (slurm_executor.hpp) submits them with sbatch and polls squeue/scontrol, without touching the
// campaign.
//
// Contract: every method is called from one thread, the coordinator's; results come back from
// poll() on that thread, so only the coordinator writes to the store. Each submitted or
// re-attached job is reported by poll() exactly once unless cancel() returned true for it. An
// exception from the evaluator (or a job the scheduler lost) is a failed Evaluation, not a throw.
// The evaluator given to submit() must outlive the job.
//
// Example:
//   #include "pantopt/core/command_evaluator.hpp"
//   #include "pantopt/core/local_executor.hpp"
//   #include "pantopt/core/results_store.hpp"
//   CommandSettings settings;
//   settings.argv = {"./pipeline.sh", "{angle_deg}", "{direction}"};
//   const CommandEvaluator evaluator(settings);
//   ResultsStore store("study.db");
//   const std::int64_t campaign_id = store.ensure_campaign("study", "", "");
//   LocalExecutor executor(2);
//   const DesignPoint point{4.75, Direction::upstream, 350.0};
//   const std::string id = executor.submit(evaluator, {point, {"runs/p1", "p1"}});
//   for (const FinishedJob& job : executor.poll(std::chrono::seconds(1)))
//     store.record_evaluation(campaign_id, evaluator.fingerprint(), job.evaluation);
//
// run_jobs() drives a whole batch through any executor (submit all, poll until all reported).
//
// Stopping (SIGINT/SIGTERM/SIGHUP in `pantopt run`): request_batch_stop(signal) is
// async-signal-safe and asks every executor of this process to stop: after it submit() and poll()
// throw BatchInterrupted. A LocalExecutor's running commands end their process groups (SIGTERM,
// kill_grace_s, SIGKILL: run_process) and cancel() drops them; a SlurmExecutor leaves its jobs
// running (or scancels them). Either way the points stay pending in the store.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "pantopt/core/error.hpp"
#include "pantopt/core/evaluator.hpp"

namespace pantopt {

// Thrown by an executor's submit() and poll() once request_batch_stop() was called.
class BatchInterrupted : public Error {
 public:
  using Error::Error;
};

// Async-signal-safe: asks every executor of this process to stop at its next submit or poll, and
// running commands to end (`signal` is kept for the exit status: 128 + signal).
void request_batch_stop(int signal = 0);
bool batch_stop_requested();
int batch_stop_signal();  // the signal given to request_batch_stop(), 0 if none
void clear_batch_stop();  // for tests

struct EvaluationJob {
  DesignPoint point;
  EvaluationContext context;
};

struct FinishedJob {
  std::string job_id;
  Evaluation evaluation;
};

class Executor {
 public:
  virtual ~Executor() = default;

  // Queues the job and returns at once with an id, unique within this executor, that a later
  // process may pass to reattach() (a Slurm job id; "local-3" for a LocalExecutor).
  virtual std::string submit(const Evaluator& evaluator, const EvaluationJob& job) = 0;
  // Jobs finished since the last poll, in the order they finished. Waits up to `wait` for the
  // first one; returns at once (empty) when no job is queued or running.
  virtual std::vector<FinishedJob> poll(std::chrono::milliseconds wait) = 0;
  // True: the job will not run (or was stopped) and poll() will not report it. False: it is
  // running and cannot be stopped, already finished, or unknown; poll() reports it if it can.
  virtual bool cancel(const std::string& job_id) = 0;
  // Follows a job submitted by a previous process (its id from the store): true when poll() will
  // report it under that id; false when it cannot (the caller evaluates the point again).
  virtual bool reattach(const std::string& job_id, const EvaluationJob& job) = 0;
  // How many jobs run at once (a hint for batch sizes; more may be submitted).
  virtual int capacity() const = 0;
};

// Submits every job and polls until each has reported. A job whose attached_ids[index] is not empty
// already runs under that id (re-attached by the caller): it is polled for, not submitted again
// (attached_ids is empty or one per job). on_submitted(index, job_id) right after each submission;
// on_finished(index, evaluation) on the calling thread the moment a job is polled, in the order
// they finish. If a callback throws, the jobs not yet started are cancelled, the running ones are
// waited for (their results dropped) and the exception is rethrown.
using OnJobSubmitted = std::function<void(std::size_t index, const std::string& job_id)>;
using OnJobFinished = std::function<void(std::size_t index, const Evaluation& evaluation)>;
void run_jobs(Executor& executor, const Evaluator& evaluator,
              const std::vector<EvaluationJob>& jobs, const OnJobSubmitted& on_submitted,
              const OnJobFinished& on_finished);
void run_jobs(Executor& executor, const Evaluator& evaluator,
              const std::vector<EvaluationJob>& jobs, const std::vector<std::string>& attached_ids,
              const OnJobSubmitted& on_submitted, const OnJobFinished& on_finished);

}  // namespace pantopt
