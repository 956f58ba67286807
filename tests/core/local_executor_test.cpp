#include "pantopt/core/local_executor.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "pantopt/core/command_evaluator.hpp"
#include "pantopt/core/error.hpp"
#include "support/scratch_dir.hpp"

namespace pantopt {
namespace {

using Clock = std::chrono::steady_clock;

std::vector<EvaluationJob> jobs_in(const test_support::ScratchDir& dir, int count) {
  std::vector<EvaluationJob> jobs;
  for (int i = 0; i < count; ++i) {
    const std::string id = "p" + std::to_string(i);
    jobs.push_back({{-17.0 + 10.0 * i, Direction::downstream, 350.0}, {dir / id, id}});
  }
  return jobs;
}

// Runs the jobs, returning the wall time in seconds; checks the callbacks on the way.
double timed_run(int max_parallel, const Evaluator& evaluator,
                 const std::vector<EvaluationJob>& jobs) {
  const auto caller = std::this_thread::get_id();
  std::set<std::size_t> seen;
  const auto start = Clock::now();
  LocalExecutor executor(max_parallel);
  run_jobs(executor, evaluator, jobs, nullptr, [&](std::size_t i, const Evaluation& e) {
    EXPECT_EQ(std::this_thread::get_id(), caller);
    EXPECT_TRUE(e.ok()) << e.message;
    EXPECT_EQ(e.point.key(), jobs[i].point.key());
    EXPECT_EQ(*e.uplift_N, *jobs[i].point.angle_deg);
    EXPECT_TRUE(seen.insert(i).second) << "job " << i << " reported twice";
  });
  const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  EXPECT_EQ(seen.size(), jobs.size());
  return elapsed;
}

TEST(LocalExecutor, RunsJobsInParallelAndReportsOnTheCallingThread) {
  test_support::ScratchDir dir;
  CommandSettings s;
  s.argv = {dir.script("slow.sh", "sleep 0.5\necho \"{\\\"uplift_N\\\": $1}\"\n"), "{angle_deg}"};
  const CommandEvaluator evaluator(s);
  const auto jobs = jobs_in(dir, 4);
  const double serial = timed_run(1, evaluator, jobs);
  const double parallel = timed_run(2, evaluator, jobs);
  EXPECT_GE(serial, 4 * 0.5);
  EXPECT_LT(parallel, 0.8 * serial) << "serial " << serial << " s, parallel " << parallel << " s";
  RecordProperty("serial_s", std::to_string(serial));
  RecordProperty("parallel_s", std::to_string(parallel));
}

// Throws for the second job, succeeds for the others.
class ThrowingEvaluator : public Evaluator {
 public:
  std::string fingerprint() const override { return "test:throwing"; }
  Evaluation evaluate(const DesignPoint& point, const EvaluationContext& context) const override {
    if (context.point_id == "p1") throw Error("cannot create run directory");
    Evaluation e;
    e.point = point;
    e.status = EvaluationStatus::ok;
    e.uplift_N = *point.angle_deg;
    return e;
  }
};

TEST(LocalExecutor, AnExceptionInAWorkerBecomesAFailedEvaluation) {
  test_support::ScratchDir dir;
  const auto jobs = jobs_in(dir, 3);
  std::vector<Evaluation> results(jobs.size());
  LocalExecutor executor(2);
  run_jobs(executor, ThrowingEvaluator(), jobs, nullptr,
           [&](std::size_t i, const Evaluation& e) { results[i] = e; });
  EXPECT_TRUE(results[0].ok());
  EXPECT_TRUE(results[2].ok());
  EXPECT_EQ(results[1].status, EvaluationStatus::failed);
  EXPECT_EQ(results[1].message, "the evaluator threw: cannot create run directory");
  EXPECT_EQ(results[1].point.key(), jobs[1].point.key());
  EXPECT_EQ(results[1].run_dir, jobs[1].context.run_dir);
}

TEST(LocalExecutor, ACallbackExceptionStopsTheBatchAndIsRethrown) {
  test_support::ScratchDir dir;
  const auto jobs = jobs_in(dir, 6);
  int calls = 0;
  LocalExecutor executor(1);
  const ThrowingEvaluator evaluator;
  EXPECT_THROW(run_jobs(executor, evaluator, jobs, nullptr,
                        [&](std::size_t, const Evaluation&) {
                          ++calls;
                          throw Error("store is locked");
                        }),
               Error);
  EXPECT_EQ(calls, 1);
  // Nothing of the abandoned batch is left to report.
  EXPECT_TRUE(executor.poll(std::chrono::milliseconds(0)).empty());
}

TEST(LocalExecutor, ACallbackExceptionAmidSeveralFinishedJobsDoesNotWaitForThem) {
  test_support::ScratchDir dir;
  const auto jobs = jobs_in(dir, 6);
  LocalExecutor executor(3);
  const ThrowingEvaluator evaluator;
  int calls = 0;
  // All but the first job are queued behind a slow first poll: several finish in one poll.
  EXPECT_THROW(run_jobs(
                   executor, evaluator, jobs,
                   [&](std::size_t i, const std::string&) {
                     if (i + 1 == jobs.size())
                       std::this_thread::sleep_for(std::chrono::milliseconds(100));
                   },
                   [&](std::size_t, const Evaluation&) {
                     ++calls;
                     throw Error("store is locked");
                   }),
               Error);
  EXPECT_EQ(calls, 1);
  EXPECT_TRUE(executor.poll(std::chrono::milliseconds(0)).empty());
}

TEST(LocalExecutor, RefusesZeroParallelismAndAcceptsAnEmptyBatch) {
  EXPECT_THROW(LocalExecutor(0), Error);
  int calls = 0;
  LocalExecutor executor(3);
  run_jobs(executor, ThrowingEvaluator(), {}, nullptr,
           [&](std::size_t, const Evaluation&) { ++calls; });
  EXPECT_EQ(calls, 0);
  EXPECT_EQ(executor.capacity(), 3);
}

// Blocks every evaluation until released, counting the ones that started.
class GatedEvaluator : public Evaluator {
 public:
  std::string fingerprint() const override { return "test:gated"; }
  Evaluation evaluate(const DesignPoint& point, const EvaluationContext&) const override {
    std::unique_lock<std::mutex> lock(mutex_);
    ++started_;
    started_cv_.notify_all();
    open_cv_.wait(lock, [&] { return open_; });
    Evaluation e;
    e.point = point;
    e.status = EvaluationStatus::ok;
    e.uplift_N = *point.angle_deg;
    return e;
  }
  void wait_started(int count) const {
    std::unique_lock<std::mutex> lock(mutex_);
    started_cv_.wait(lock, [&] { return started_ >= count; });
  }
  int started() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return started_;
  }
  void open() {
    std::lock_guard<std::mutex> lock(mutex_);
    open_ = true;
    open_cv_.notify_all();
  }

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable started_cv_, open_cv_;
  mutable int started_ = 0;
  bool open_ = false;
};

TEST(LocalExecutor, SubmitReturnsDistinctIdsAndPollHandsBackEachJobOnce) {
  test_support::ScratchDir dir;
  const auto jobs = jobs_in(dir, 3);
  LocalExecutor executor(2);
  const ThrowingEvaluator evaluator;  // p1 throws: a failed evaluation, reported like the others
  std::map<std::string, std::size_t> ids;
  for (std::size_t i = 0; i < jobs.size(); ++i) ids[executor.submit(evaluator, jobs[i])] = i;
  ASSERT_EQ(ids.size(), 3u);
  std::map<std::string, Evaluation> reported;
  const auto caller = std::this_thread::get_id();
  while (reported.size() < ids.size()) {
    for (auto& job : executor.poll(std::chrono::seconds(5))) {
      EXPECT_EQ(std::this_thread::get_id(), caller);
      ASSERT_EQ(ids.count(job.job_id), 1u) << job.job_id;
      EXPECT_TRUE(reported.emplace(job.job_id, job.evaluation).second) << job.job_id;
    }
  }
  for (const auto& [id, index] : ids)
    EXPECT_EQ(reported.at(id).point.key(), jobs[index].point.key());
  // Nothing queued or running: poll returns at once, empty.
  const auto start = Clock::now();
  EXPECT_TRUE(executor.poll(std::chrono::seconds(5)).empty());
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - start).count(), 1.0);
}

TEST(LocalExecutor, PollWaitsNoLongerThanItsTimeoutWhileAJobRuns) {
  test_support::ScratchDir dir;
  GatedEvaluator evaluator;
  LocalExecutor executor(1);
  const auto jobs = jobs_in(dir, 1);
  const std::string id = executor.submit(evaluator, jobs[0]);
  evaluator.wait_started(1);
  const auto start = Clock::now();
  EXPECT_TRUE(executor.poll(std::chrono::milliseconds(100)).empty());
  const double waited = std::chrono::duration<double>(Clock::now() - start).count();
  EXPECT_GE(waited, 0.09);
  EXPECT_LT(waited, 2.0);
  evaluator.open();
  const auto finished = executor.poll(std::chrono::seconds(5));
  ASSERT_EQ(finished.size(), 1u);
  EXPECT_EQ(finished[0].job_id, id);
  EXPECT_TRUE(finished[0].evaluation.ok());
}

TEST(LocalExecutor, CancelDropsAQueuedJobButNotARunningOne) {
  test_support::ScratchDir dir;
  GatedEvaluator evaluator;
  LocalExecutor executor(1);
  const auto jobs = jobs_in(dir, 3);
  const std::string running = executor.submit(evaluator, jobs[0]);
  const std::string queued = executor.submit(evaluator, jobs[1]);
  const std::string kept = executor.submit(evaluator, jobs[2]);
  evaluator.wait_started(1);
  EXPECT_TRUE(executor.cancel(queued));
  EXPECT_FALSE(executor.cancel(queued));  // already gone
  EXPECT_FALSE(executor.cancel(running));
  EXPECT_FALSE(executor.cancel("local-no-such-job"));
  evaluator.open();
  std::vector<std::string> reported;
  while (reported.size() < 2)
    for (const auto& job : executor.poll(std::chrono::seconds(5))) reported.push_back(job.job_id);
  EXPECT_EQ(reported, (std::vector<std::string>{running, kept}));
  EXPECT_TRUE(executor.poll(std::chrono::milliseconds(0)).empty());
  EXPECT_EQ(evaluator.started(), 2);
}

TEST(LocalExecutor, CannotReattachToAJobOfAnotherProcess) {
  test_support::ScratchDir dir;
  LocalExecutor executor(1);
  const auto jobs = jobs_in(dir, 1);
  EXPECT_FALSE(executor.reattach("local-1", jobs[0]));
  EXPECT_TRUE(executor.poll(std::chrono::milliseconds(0)).empty());
}

TEST(LocalExecutor, DestroyingItWaitsForRunningJobsAndDropsQueuedOnes) {
  test_support::ScratchDir dir;
  GatedEvaluator evaluator;
  const auto jobs = jobs_in(dir, 3);
  std::thread opener;
  {
    LocalExecutor executor(1);
    for (const auto& job : jobs) executor.submit(evaluator, job);
    evaluator.wait_started(1);
    opener = std::thread([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      evaluator.open();
    });
  }  // returns once the running job is released
  opener.join();
  EXPECT_EQ(evaluator.started(), 1);
}

}  // namespace
}  // namespace pantopt
