#include "pantopt/core/local_executor.hpp"

#include <gtest/gtest.h>

#include <chrono>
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
  LocalExecutor(max_parallel).run(evaluator, jobs, [&](std::size_t i, const Evaluation& e) {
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
  LocalExecutor(2).run(ThrowingEvaluator(), jobs,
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
  EXPECT_THROW(LocalExecutor(1).run(ThrowingEvaluator(), jobs,
                                    [&](std::size_t, const Evaluation&) {
                                      ++calls;
                                      throw Error("store is locked");
                                    }),
               Error);
  EXPECT_EQ(calls, 1);
}

TEST(LocalExecutor, RefusesZeroParallelismAndAcceptsAnEmptyBatch) {
  EXPECT_THROW(LocalExecutor(0), Error);
  int calls = 0;
  LocalExecutor(3).run(ThrowingEvaluator(), {}, [&](std::size_t, const Evaluation&) { ++calls; });
  EXPECT_EQ(calls, 0);
}

}  // namespace
}  // namespace pantopt
