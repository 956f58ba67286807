// EvaluationLedger over the Executor interface: pending rows with their job ids, finished rows
// reused, jobs of a previous process re-attached when the executor can and evaluated again when
// it cannot (LocalExecutor).
#include "pantopt/doe/evaluation_ledger.hpp"

#include <gtest/gtest.h>

#include <deque>
#include <map>
#include <set>

#include "pantopt/core/error.hpp"
#include "pantopt/core/local_executor.hpp"
#include "support/temp_dir.hpp"

namespace pantopt::doe {
namespace {

// uplift = angle, counting calls.
class AngleEvaluator : public Evaluator {
 public:
  std::string fingerprint() const override { return "test:angle"; }
  Evaluation evaluate(const DesignPoint& point, const EvaluationContext&) const override {
    ++calls;
    Evaluation e;
    e.point = point;
    e.status = EvaluationStatus::ok;
    e.uplift_N = *point.angle_deg;
    return e;
  }
  mutable int calls = 0;
};

// Runs each job when polled, on the polling thread; re-attaches to the ids in `alive`, whose
// results it makes up as a scheduler would hand them back (uplift 100 + angle).
class FakeScheduler : public Executor {
 public:
  std::string submit(const Evaluator& evaluator, const EvaluationJob& job) override {
    const std::string id = "fake-" + std::to_string(next_++);
    submitted.push_back(id);
    queue_.push_back({id, &evaluator, job, false});
    return id;
  }
  std::vector<FinishedJob> poll(std::chrono::milliseconds) override {
    std::vector<FinishedJob> done;
    for (auto& q : queue_) {
      if (q.attached) {
        Evaluation e;
        e.point = q.job.point;
        e.status = EvaluationStatus::ok;
        e.uplift_N = 100.0 + *q.job.point.angle_deg;
        done.push_back({q.id, e});
      } else {
        done.push_back({q.id, q.evaluator->evaluate(q.job.point, q.job.context)});
      }
    }
    queue_.clear();
    return done;
  }
  bool cancel(const std::string&) override { return false; }
  bool reattach(const std::string& job_id, const EvaluationJob& job) override {
    asked_to_reattach.insert(job_id);
    if (!alive.count(job_id)) return false;
    queue_.push_back({job_id, nullptr, job, true});
    return true;
  }
  int capacity() const override { return 4; }

  std::set<std::string> alive;
  std::set<std::string> asked_to_reattach;
  std::vector<std::string> submitted;

 private:
  struct Queued {
    std::string id;
    const Evaluator* evaluator;
    EvaluationJob job;
    bool attached;
  };
  std::deque<Queued> queue_;
  int next_ = 1;
};

// Reads the store's row of each point as its job starts.
class RowAtStart : public CampaignObserver {
 public:
  RowAtStart(ResultsStore& store, std::int64_t campaign) : store_(store), campaign_(campaign) {}
  void on_evaluation_started(const DesignPoint& point, const std::string& job_id) override {
    const auto row = store_.find_evaluation(campaign_, "test:angle", point);
    ASSERT_TRUE(row.has_value());
    EXPECT_EQ(row->evaluation.status, EvaluationStatus::pending);
    EXPECT_EQ(row->evaluation.job_id, job_id);
    started.push_back(job_id);
  }
  std::vector<std::string> started;

 private:
  ResultsStore& store_;
  std::int64_t campaign_;
};

struct Fixture {
  test_support::TempDir dir;
  ResultsStore store{dir.file("ledger.db")};
  std::int64_t campaign = store.ensure_campaign("test", "", "");
  AngleEvaluator evaluator;

  void pending_row(double angle, const std::string& job_id, int attempt = 1) {
    Evaluation e;
    e.point = {angle, Direction::upstream, 350.0};
    e.status = EvaluationStatus::pending;
    e.job_id = job_id;
    e.attempt = attempt;
    store.record_evaluation(campaign, "test:angle", e);
  }
  Evaluation row(double angle) const {
    return store.find_evaluation(campaign, "test:angle", {angle, Direction::upstream, 350.0})
        ->evaluation;
  }
};

TEST(EvaluationLedger, ThePendingRowHoldsTheJobIdAndTheResultKeepsIt) {
  Fixture f;
  FakeScheduler scheduler;
  RowAtStart observer(f.store, f.campaign);
  EvaluationLedger ledger(f.store, f.campaign, f.evaluator, scheduler, f.dir.file("work"),
                          &observer);
  const auto results =
      ledger.evaluate({{1.0, Direction::upstream, 350.0}, {2.0, Direction::upstream, 350.0}});
  EXPECT_EQ(observer.started, (std::vector<std::string>{"fake-1", "fake-2"}));
  ASSERT_EQ(results.size(), 2u);
  EXPECT_DOUBLE_EQ(*results[1].uplift_N, 2.0);
  EXPECT_EQ(f.row(1.0).status, EvaluationStatus::ok);
  EXPECT_EQ(f.row(1.0).job_id, "fake-1");
  EXPECT_EQ(f.row(2.0).job_id, "fake-2");
  EXPECT_EQ(ledger.evaluations_run(), 2);
}

TEST(EvaluationLedger, FinishedRowsAreReusedWithoutAJob) {
  Fixture f;
  FakeScheduler scheduler;
  EvaluationLedger ledger(f.store, f.campaign, f.evaluator, scheduler, f.dir.file("work"), nullptr);
  ledger.evaluate({{1.0, Direction::upstream, 350.0}});
  const auto again =
      ledger.evaluate({{1.0, Direction::upstream, 350.0}, {1.0, Direction::upstream, 350.0}});
  EXPECT_EQ(scheduler.submitted.size(), 1u);
  EXPECT_EQ(f.evaluator.calls, 1);
  ASSERT_EQ(again.size(), 2u);
  EXPECT_DOUBLE_EQ(*again[0].uplift_N, 1.0);
  EXPECT_DOUBLE_EQ(*again[1].uplift_N, 1.0);
}

TEST(EvaluationLedger, AJobOfAPreviousProcessIsReattachedNotSubmittedAgain) {
  Fixture f;
  f.pending_row(3.0, "slurm-77", 2);
  f.pending_row(4.0, "slurm-78");  // the scheduler has lost this one
  FakeScheduler scheduler;
  scheduler.alive = {"slurm-77"};
  EvaluationLedger ledger(f.store, f.campaign, f.evaluator, scheduler, f.dir.file("work"), nullptr);
  const auto results =
      ledger.evaluate({{3.0, Direction::upstream, 350.0}, {4.0, Direction::upstream, 350.0}});
  EXPECT_EQ(scheduler.asked_to_reattach, (std::set<std::string>{"slurm-77", "slurm-78"}));
  EXPECT_EQ(scheduler.submitted, (std::vector<std::string>{"fake-1"}));  // 4 deg only
  EXPECT_EQ(f.evaluator.calls, 1);
  EXPECT_DOUBLE_EQ(*results[0].uplift_N, 103.0);  // the re-attached job's own result
  EXPECT_DOUBLE_EQ(*results[1].uplift_N, 4.0);
  EXPECT_EQ(f.row(3.0).status, EvaluationStatus::ok);
  EXPECT_EQ(f.row(3.0).job_id, "slurm-77");
  EXPECT_EQ(f.row(4.0).job_id, "fake-1");
}

TEST(EvaluationLedger, ALocalExecutorCannotReattachSoThePointIsEvaluatedAgain) {
  Fixture f;
  f.pending_row(5.0, "local-1");
  LocalExecutor executor(1);
  EvaluationLedger ledger(f.store, f.campaign, f.evaluator, executor, f.dir.file("work"), nullptr);
  const auto results = ledger.evaluate({{5.0, Direction::upstream, 350.0}});
  EXPECT_EQ(f.evaluator.calls, 1);
  EXPECT_DOUBLE_EQ(*results[0].uplift_N, 5.0);
  EXPECT_EQ(f.row(5.0).status, EvaluationStatus::ok);
  EXPECT_EQ(f.row(5.0).job_id.rfind("local-", 0), 0u) << f.row(5.0).job_id;
}

TEST(EvaluationLedger, AnImplausibleUpliftIsStoredAsFailedWithTheReason) {
  Fixture f;
  FakeScheduler scheduler;
  EvaluationLedger ledger(f.store, f.campaign, f.evaluator, scheduler, f.dir.file("work"), nullptr);
  // AngleEvaluator: uplift = angle; the default limit is 1e6 N.
  const auto results =
      ledger.evaluate({{1e6, Direction::upstream, 350.0}, {2e6, Direction::upstream, 350.0}});
  EXPECT_EQ(results[0].status, EvaluationStatus::ok);
  EXPECT_EQ(results[1].status, EvaluationStatus::failed);
  EXPECT_EQ(f.row(2e6).status, EvaluationStatus::failed);
  EXPECT_EQ(f.row(2e6).message,
            "uplift_N = 2e+06 is beyond the plausible magnitude |uplift_N| <= 1e+06 N "
            "([evaluator] max_abs_uplift_N)");

  EvaluationLedger strict(f.store, f.campaign, f.evaluator, scheduler, f.dir.file("work"), nullptr,
                          {4.0, false});
  EXPECT_EQ(strict.evaluate({{-5.0, Direction::upstream, 350.0}})[0].status,
            EvaluationStatus::failed);
  EXPECT_EQ(strict.evaluate({{4.0, Direction::upstream, 350.0}})[0].status, EvaluationStatus::ok);
  // A row stored before the rule (or by another writer) is held to it when read back.
  Evaluation old;
  old.point = {3e6, Direction::upstream, 350.0};
  old.status = EvaluationStatus::ok;
  old.uplift_N = 3e6;
  f.store.record_evaluation(f.campaign, "test:angle", old);
  for (const auto& e : ledger.finished(350.0)) {
    if (*e.point.angle_deg == 3e6) {
      EXPECT_EQ(e.status, EvaluationStatus::failed);
    }
  }
  EXPECT_EQ(ledger.evaluate({old.point})[0].status, EvaluationStatus::failed);
  EXPECT_THROW(EvaluationLedger(f.store, f.campaign, f.evaluator, scheduler, f.dir.file("work"),
                                nullptr, {0.0, false}),
               Error);
}

}  // namespace
}  // namespace pantopt::doe
