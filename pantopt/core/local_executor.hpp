// LocalExecutor: an Executor (executor.hpp) that evaluates jobs on this machine, up to
// max_parallel at once, on worker threads of its own.
//
// Each job runs evaluator.evaluate() on a worker thread (so the Evaluator must allow concurrent
// calls, as CommandEvaluator does); jobs start in the order they were submitted. Results wait
// for poll(), which hands them to the coordinator's thread in the order the jobs finished. An
// exception from evaluate() becomes a failed Evaluation whose message says so. cancel() removes a
// job that has not started; a running one cannot be stopped, except after request_batch_stop()
// (executor.hpp; SIGINT/SIGTERM/SIGHUP in `pantopt run`): then submit() and poll() throw
// BatchInterrupted, a CommandEvaluator's running programs end their process groups (SIGTERM,
// kill_grace_s, SIGKILL) and cancel() drops a running job's result, so its row stays pending.
// reattach() always returns false: the point is evaluated again (a program an earlier, killed
// pantopt left running is ended first: run_process.hpp). The destructor drops the jobs not
// started and waits for the running ones.
//
// Example:
//   #include "pantopt/core/command_evaluator.hpp"
//   #include "pantopt/core/results_store.hpp"
//   CommandSettings settings;
//   settings.argv = {"./pipeline.sh", "{angle_deg}", "{direction}"};
//   const CommandEvaluator evaluator(settings);
//   ResultsStore store("study.db");
//   const std::int64_t campaign_id = store.ensure_campaign("study", "", "");
//   const std::vector<EvaluationJob> jobs = {
//       {{0.0, Direction::downstream, 350.0}, {"runs/a", "a"}},
//       {{0.0, Direction::upstream, 350.0}, {"runs/b", "b"}}};
//   LocalExecutor executor(2);
//   run_jobs(executor, evaluator, jobs, nullptr, [&](std::size_t, const Evaluation& e) {
//     store.record_evaluation(campaign_id, evaluator.fingerprint(), e);
//   });
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "pantopt/core/executor.hpp"

namespace pantopt {

class LocalExecutor final : public Executor {
 public:
  // Throws pantopt::Error when max_parallel < 1.
  explicit LocalExecutor(int max_parallel);
  ~LocalExecutor() override;
  LocalExecutor(const LocalExecutor&) = delete;
  LocalExecutor& operator=(const LocalExecutor&) = delete;

  // Throws pantopt::Error when no worker thread can be started and none is running.
  std::string submit(const Evaluator& evaluator, const EvaluationJob& job) override;
  std::vector<FinishedJob> poll(std::chrono::milliseconds wait) override;
  bool cancel(const std::string& job_id) override;
  bool reattach(const std::string& job_id, const EvaluationJob& job) override;
  int capacity() const override { return max_parallel_; }

  int max_parallel() const { return max_parallel_; }

 private:
  struct Pool;
  int max_parallel_;
  std::unique_ptr<Pool> pool_;
};

}  // namespace pantopt
