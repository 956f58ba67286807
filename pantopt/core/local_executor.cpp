#include "pantopt/core/local_executor.hpp"

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>
#include <utility>

#include "pantopt/core/error.hpp"

namespace pantopt {
namespace {

Evaluation failed_by_exception(const EvaluationJob& job, const std::string& started_at,
                               const std::string& what) {
  Evaluation e;
  e.point = job.point;
  e.status = EvaluationStatus::failed;
  e.message = "the evaluator threw: " + what;
  e.run_dir = job.context.run_dir;
  e.started_at = started_at;
  e.finished_at = utc_now_iso8601();
  return e;
}

Evaluation evaluate_safely(const Evaluator& evaluator, const EvaluationJob& job) {
  const std::string started_at = utc_now_iso8601();
  try {
    return evaluator.evaluate(job.point, job.context);
  } catch (const std::exception& e) {
    return failed_by_exception(job, started_at, e.what());
  } catch (...) {
    return failed_by_exception(job, started_at, "an unknown exception");
  }
}

}  // namespace

LocalExecutor::LocalExecutor(int max_parallel) : max_parallel_(max_parallel) {
  if (max_parallel < 1)
    throw Error("local executor: max_parallel must be 1 or more, got " +
                std::to_string(max_parallel));
}

void LocalExecutor::run(const Evaluator& evaluator, const std::vector<EvaluationJob>& jobs,
                        const OnFinished& on_finished) const {
  std::mutex mutex;
  std::condition_variable finished_cv;
  std::deque<std::pair<std::size_t, Evaluation>> finished;
  std::size_t next = 0;
  bool stop = false;

  auto worker = [&] {
    for (;;) {
      std::size_t index = 0;
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (stop || next == jobs.size()) return;
        index = next++;
      }
      Evaluation evaluation = evaluate_safely(evaluator, jobs[index]);
      {
        std::lock_guard<std::mutex> lock(mutex);
        finished.emplace_back(index, std::move(evaluation));
      }
      finished_cv.notify_one();
    }
  };

  const std::size_t workers = std::min<std::size_t>(jobs.size(), max_parallel_);
  std::vector<std::thread> threads;
  try {
    for (std::size_t i = 0; i < workers; ++i) threads.emplace_back(worker);
  } catch (...) {  // no thread to be had: let the started ones finish their job, then give up
    {
      std::lock_guard<std::mutex> lock(mutex);
      stop = true;
    }
    for (std::thread& thread : threads) thread.join();
    throw;
  }

  std::exception_ptr callback_error;
  for (std::size_t reported = 0; reported < jobs.size() && !callback_error; ++reported) {
    std::pair<std::size_t, Evaluation> item;
    {
      std::unique_lock<std::mutex> lock(mutex);
      finished_cv.wait(lock, [&] { return !finished.empty(); });
      item = std::move(finished.front());
      finished.pop_front();
    }
    try {
      on_finished(item.first, item.second);
    } catch (...) {
      callback_error = std::current_exception();
      std::lock_guard<std::mutex> lock(mutex);
      stop = true;
    }
  }
  for (std::thread& thread : threads) thread.join();
  if (callback_error) std::rethrow_exception(callback_error);
}

}  // namespace pantopt
