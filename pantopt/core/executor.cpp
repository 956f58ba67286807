#include "pantopt/core/executor.hpp"

#include "pantopt/core/error.hpp"

#include <csignal>
#include <exception>
#include <iterator>
#include <map>
#include <utility>

namespace pantopt {
namespace {

volatile std::sig_atomic_t stop_requested = 0;
volatile std::sig_atomic_t stop_signal = 0;

constexpr std::chrono::milliseconds kPollWait{1000};

// After a failure: cancels what can be cancelled, waits for the rest and drops their results.
void abandon(Executor& executor, std::map<std::string, std::size_t>& outstanding) {
  for (auto it = outstanding.begin(); it != outstanding.end();)
    it = executor.cancel(it->first) ? outstanding.erase(it) : std::next(it);
  while (!outstanding.empty())
    for (const auto& job : executor.poll(kPollWait)) outstanding.erase(job.job_id);
}

}  // namespace

void request_batch_stop(int signal) {
  stop_signal = signal;
  stop_requested = 1;
}
bool batch_stop_requested() { return stop_requested != 0; }
int batch_stop_signal() { return stop_signal; }
void clear_batch_stop() {
  stop_requested = 0;
  stop_signal = 0;
}

void run_jobs(Executor& executor, const Evaluator& evaluator,
              const std::vector<EvaluationJob>& jobs, const OnJobSubmitted& on_submitted,
              const OnJobFinished& on_finished) {
  run_jobs(executor, evaluator, jobs, {}, on_submitted, on_finished);
}

void run_jobs(Executor& executor, const Evaluator& evaluator,
              const std::vector<EvaluationJob>& jobs, const std::vector<std::string>& attached_ids,
              const OnJobSubmitted& on_submitted, const OnJobFinished& on_finished) {
  if (!attached_ids.empty() && attached_ids.size() != jobs.size())
    throw Error("run_jobs: " + std::to_string(attached_ids.size()) + " attached ids for " +
                std::to_string(jobs.size()) + " jobs; give one per job or none");
  std::map<std::string, std::size_t> outstanding;  // job id -> index in jobs
  try {
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      if (!attached_ids.empty() && !attached_ids[i].empty()) {
        outstanding[attached_ids[i]] = i;
        continue;
      }
      const std::string id = executor.submit(evaluator, jobs[i]);
      outstanding[id] = i;
      if (on_submitted) on_submitted(i, id);
    }
    while (!outstanding.empty()) {
      // Taken off `outstanding` before any callback runs: if one throws, the rest of this poll
      // has finished too and must not be waited for.
      std::vector<std::pair<std::size_t, Evaluation>> ready;
      for (auto& job : executor.poll(kPollWait)) {
        const auto it = outstanding.find(job.job_id);
        if (it == outstanding.end()) continue;  // not of this batch
        ready.emplace_back(it->second, std::move(job.evaluation));
        outstanding.erase(it);
      }
      for (const auto& [index, evaluation] : ready) on_finished(index, evaluation);
    }
  } catch (...) {
    abandon(executor, outstanding);
    throw;
  }
}

}  // namespace pantopt
