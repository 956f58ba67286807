// SlurmExecutor: an Executor (executor.hpp) that runs each evaluation as one Slurm batch job, for
// an evaluator with a BatchCommand (evaluator.hpp; CommandEvaluator and its decorators).
//
// submit() writes <run_dir>/job.sh, a /bin/sh script that execs the command's argv with every
// argument single-quoted (no shell expansion: the same argv a CommandEvaluator runs), and submits
// it with `sbatch --parsable --chdir=<run_dir> --output=<run_dir>/stdout.txt --error=<run_dir>/
// stderr.txt --job-name=<prefix>-<point id>` plus partition, time, CPUs, memory, extra options;
// the id is Slurm's job id. At most max_parallel jobs are in flight: the ones beyond are submitted
// with --hold (so they have their id, and the store keeps it, at once) and released with `scontrol
// release` as others finish. poll() asks `squeue -h -j IDS -o "%i %T"` at most every
// poll_interval_s, and `scontrol show job ID -o` for jobs that ended or left squeue: COMPLETED ->
// the BatchCommand's finish() reads the run directory (the result exactly as a CommandEvaluator
// reads it); FAILED, CANCELLED, TIMEOUT, OUT_OF_MEMORY, NODE_FAIL, PREEMPTED, BOOT_FAIL, DEADLINE
// -> a failed Evaluation "Slurm job 42 ended TIMEOUT (reason TimeLimit, exit code 0:15)" with the
// last line of stderr; a job neither knows (purged) -> failed "job lost", or its outputs read when
// it wrote any. A failed run (a failed job, or a result that does not read; not a job someone
// cancelled, which stays failed) is submitted again as
// a new job while the command's attempts() last (its `retries`), keeping the earlier attempt's
// outputs as stdout.attemptN.txt; poll() reports the point under the id submit() returned, once,
// with the last attempt's result. <run_dir>/slurm-jobs.txt lists "attempt job-id" per submission,
// so that reattach() follows the latest attempt of a point. reattach() is true when squeue or
// scontrol still knows the job, or its stdout.txt exists, and false for a job pantopt scancelled
// itself (cancel(), --cancel-on-exit: the point is submitted again); cancel() runs scancel. The
// daemons are reached through the sbatch/squeue/scontrol/scancel found on PATH, with pantopt's
// environment (SLURM_CONF, ...), which the jobs inherit too.
//
// Stopping (SIGINT/SIGTERM/SIGHUP in `pantopt run`): request_batch_stop() (executor.hpp); after it
// submit() and poll() throw BatchInterrupted, and cancel() leaves the job running (true: no longer
// followed; a later process re-attaches from the store) or, with cancel_on_stop, scancels it.
//
// Example:
//   #include "pantopt/core/command_evaluator.hpp"
//   CommandSettings command;
//   command.argv = {"./pipeline.sh", "{angle_deg}", "{direction}"};
//   const CommandEvaluator evaluator(command);
//   SlurmSettings settings;
//   settings.partition = "cfd";
//   settings.time_limit = "00:30:00";
//   settings.max_parallel = 8;
//   SlurmExecutor executor(settings, *evaluator.batch_command());
//   const std::string job_id =
//       executor.submit(evaluator, {{4.75, Direction::upstream, 350.0}, {"/scratch/p1", "p1"}});
//   for (const FinishedJob& job : executor.poll(std::chrono::seconds(5))) (void)job.evaluation;
#pragma once

#include <chrono>
#include <deque>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "pantopt/core/error.hpp"
#include "pantopt/core/executor.hpp"

namespace pantopt {

struct SlurmSettings {
  std::string partition;                    // --partition; empty: the cluster's default
  std::string time_limit;                   // --time ("00:30:00", "30" minutes); empty: default
  int cpus_per_job = 1;                     // --cpus-per-task
  std::string memory;                       // --mem ("2G"); empty: the cluster's default
  std::vector<std::string> sbatch_options;  // further sbatch arguments, as they are
  int max_parallel = 1;                     // jobs in flight (queued or running)
  double poll_interval_s = 2.0;             // seconds between two squeue calls
  std::string job_name_prefix = "pantopt";  // -J <prefix>-<point id>
  bool cancel_on_stop = false;              // after request_batch_stop(): scancel, not leave
};

// A Slurm client's run (sbatch, squeue, ...): found on PATH, no shell, outputs captured through
// files in `scratch_dir`, at most 120 s.
struct SlurmTool {
  bool ran = false;  // started and exited
  int exit_code = -1;
  std::string out;
  std::string err;
};
SlurmTool run_slurm_tool(const std::vector<std::string>& argv, const std::string& scratch_dir);

// squeue's state (PENDING, RUNNING, ...) of each of the jobs it knows (for `pantopt status`).
std::map<std::string, std::string> slurm_queue_states(const std::vector<std::string>& job_ids);

// The /bin/sh job script that runs `command` (its argv and env, each word single-quoted) in its
// working directory; `title` goes into a comment line (newlines replaced).
std::string slurm_job_script(const PreparedCommand& command, const std::string& title);

class ScratchFolder;

class SlurmExecutor final : public Executor {
 public:
  // `command` (e.g. *evaluator.batch_command()) prepares and reads every job, also re-attached
  // ones; it must outlive the executor. Throws pantopt::Error for max_parallel or cpus_per_job
  // below 1, a poll interval not positive, or no temporary folder.
  SlurmExecutor(SlurmSettings settings, const BatchCommand& command);
  ~SlurmExecutor() override;
  SlurmExecutor(const SlurmExecutor&) = delete;
  SlurmExecutor& operator=(const SlurmExecutor&) = delete;

  // Throws pantopt::Error when sbatch fails (its message), BatchInterrupted after a stop request.
  std::string submit(const Evaluator& evaluator, const EvaluationJob& job) override;
  std::vector<FinishedJob> poll(std::chrono::milliseconds wait) override;
  bool cancel(const std::string& job_id) override;
  bool reattach(const std::string& job_id, const EvaluationJob& job) override;
  int capacity() const override { return settings_.max_parallel; }

  const SlurmSettings& settings() const { return settings_; }

 private:
  struct Tracked {
    EvaluationJob job;
    std::string started_at;
    int attempt = 1;
    std::string point_job_id;  // the id submit() returned for the point (its first attempt's)
  };
  SlurmTool run_tool(const std::vector<std::string>& argv) const;
  // Prepares attempt `attempt` of the job, submits it (held beyond max_parallel), tracks it and
  // records it in <run_dir>/slurm-jobs.txt; returns Slurm's job id.
  std::string submit_attempt(const EvaluationJob& job, int attempt, std::string point_job_id,
                             std::string started_at);
  // The tracked Slurm job id of a point, by the id submit() returned; end() when not tracked.
  std::map<std::string, Tracked>::iterator find_point(const std::string& point_job_id);
  std::vector<FinishedJob> query();
  void release_held();
  void check_stop() const;
  int in_flight() const { return static_cast<int>(jobs_.size() - held_.size()); }

  SlurmSettings settings_;
  const BatchCommand& command_;
  std::unique_ptr<ScratchFolder> scratch_;  // for the Slurm clients' outputs
  std::map<std::string, Tracked> jobs_;  // by Slurm job id (latest attempt): in flight, unreported
  std::deque<std::string> held_;         // submitted with --hold, in order, not yet released
  std::chrono::steady_clock::time_point next_query_{};
};

}  // namespace pantopt
