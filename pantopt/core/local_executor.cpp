#include "pantopt/core/local_executor.hpp"

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <set>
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

struct QueuedJob {
  std::string id;
  const Evaluator* evaluator = nullptr;
  EvaluationJob job;
};

}  // namespace

struct LocalExecutor::Pool {
  std::mutex mutex;
  std::condition_variable work_cv;      // a job was queued, or stopping
  std::condition_variable finished_cv;  // a job finished
  std::deque<QueuedJob> queued;
  std::deque<FinishedJob> finished;
  std::set<std::string> running_ids;
  std::set<std::string> dropped;  // running when cancelled after a stop: never reported
  int running = 0;
  int idle_workers = 0;
  bool stopping = false;
  long long next_id = 1;
  std::vector<std::thread> workers;

  void work() {
    std::unique_lock<std::mutex> lock(mutex);
    for (;;) {
      ++idle_workers;
      work_cv.wait(lock, [&] { return stopping || !queued.empty(); });
      --idle_workers;
      if (stopping) return;
      QueuedJob item = std::move(queued.front());
      queued.pop_front();
      ++running;
      running_ids.insert(item.id);
      lock.unlock();
      Evaluation evaluation = evaluate_safely(*item.evaluator, item.job);
      lock.lock();
      --running;
      running_ids.erase(item.id);
      if (dropped.erase(item.id) == 0)
        finished.push_back({std::move(item.id), std::move(evaluation)});
      finished_cv.notify_all();
    }
  }
};

LocalExecutor::LocalExecutor(int max_parallel)
    : max_parallel_(max_parallel), pool_(std::make_unique<Pool>()) {
  if (max_parallel < 1)
    throw Error("local executor: max_parallel must be 1 or more, got " +
                std::to_string(max_parallel));
}

LocalExecutor::~LocalExecutor() {
  {
    std::lock_guard<std::mutex> lock(pool_->mutex);
    pool_->stopping = true;
    pool_->queued.clear();
  }
  pool_->work_cv.notify_all();
  for (std::thread& worker : pool_->workers) worker.join();
}

namespace {
void check_stop() {
  if (batch_stop_requested())
    throw BatchInterrupted("interrupted: stopped the running evaluations");
}
}  // namespace

std::string LocalExecutor::submit(const Evaluator& evaluator, const EvaluationJob& job) {
  check_stop();
  std::unique_lock<std::mutex> lock(pool_->mutex);
  const std::string id = "local-" + std::to_string(pool_->next_id++);
  pool_->queued.push_back({id, &evaluator, job});
  // One more worker while every worker is busy, up to max_parallel.
  const int busy = static_cast<int>(pool_->workers.size()) - pool_->idle_workers;
  const bool want_worker = static_cast<int>(
      pool_->workers.size())<max_parallel_&& static_cast<int>(pool_->queued.size()) +
                             busy> static_cast<int>(pool_->workers.size());
  if (want_worker) {
    try {
      pool_->workers.emplace_back([pool = pool_.get()] { pool->work(); });
    } catch (...) {  // no thread to be had: the running workers take the job, if there are any
      if (pool_->workers.empty()) {
        pool_->queued.pop_back();
        throw Error("local executor: cannot start a worker thread for " + job.point.describe());
      }
    }
  }
  lock.unlock();
  pool_->work_cv.notify_one();
  return id;
}

std::vector<FinishedJob> LocalExecutor::poll(std::chrono::milliseconds wait) {
  check_stop();
  std::unique_lock<std::mutex> lock(pool_->mutex);
  // In short slices, so that a stop request (a signal handler's flag) is seen within 50 ms.
  const auto until = std::chrono::steady_clock::now() + wait;
  const auto ready = [&] {
    return !pool_->finished.empty() || (pool_->queued.empty() && pool_->running == 0);
  };
  while (!ready() && !batch_stop_requested() && std::chrono::steady_clock::now() < until)
    pool_->finished_cv.wait_for(
        lock, std::min<std::chrono::steady_clock::duration>(
                  std::chrono::milliseconds(50), until - std::chrono::steady_clock::now()));
  if (batch_stop_requested()) {
    lock.unlock();
    check_stop();
  }
  std::vector<FinishedJob> result(std::make_move_iterator(pool_->finished.begin()),
                                  std::make_move_iterator(pool_->finished.end()));
  pool_->finished.clear();
  return result;
}

bool LocalExecutor::cancel(const std::string& job_id) {
  std::lock_guard<std::mutex> lock(pool_->mutex);
  for (auto it = pool_->queued.begin(); it != pool_->queued.end(); ++it)
    if (it->id == job_id) {
      pool_->queued.erase(it);
      return true;
    }
  // After a stop request a running command is ending its process group (run_process): its result
  // is dropped, and the destructor waits for it.
  if (batch_stop_requested()) {
    if (pool_->running_ids.count(job_id)) {
      pool_->dropped.insert(job_id);
      return true;
    }
    for (auto it = pool_->finished.begin(); it != pool_->finished.end(); ++it)
      if (it->job_id == job_id) {
        pool_->finished.erase(it);
        return true;
      }
  }
  return false;
}

bool LocalExecutor::reattach(const std::string& /*job_id*/, const EvaluationJob& /*job*/) {
  return false;
}

}  // namespace pantopt
