// LocalExecutor: evaluates a batch of design points on this machine, up to max_parallel at once.
//
// Each job runs evaluator.evaluate() on a worker thread (so the Evaluator must allow concurrent
// calls, as CommandEvaluator does). on_finished(index, evaluation) is called on the thread that
// called run(), once per job, in the order the jobs finish: that thread is the only one that sees
// results, so it can write them to the store without locks. An exception from evaluate() becomes a
// failed Evaluation whose message says so. If on_finished throws, no further job starts; the
// running ones are waited for and the exception is rethrown from run().
//
//   LocalExecutor executor(2);
//   executor.run(evaluator, jobs, [&](std::size_t i, const Evaluation& e) {
//     store.record_evaluation(campaign_id, evaluator.fingerprint(), e);
//   });
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "pantopt/core/evaluator.hpp"

namespace pantopt {

struct EvaluationJob {
  DesignPoint point;
  EvaluationContext context;
};

class LocalExecutor {
 public:
  using OnFinished = std::function<void(std::size_t index, const Evaluation& evaluation)>;

  // Throws pantopt::Error when max_parallel < 1.
  explicit LocalExecutor(int max_parallel);

  void run(const Evaluator& evaluator, const std::vector<EvaluationJob>& jobs,
           const OnFinished& on_finished) const;

  int max_parallel() const { return max_parallel_; }

 private:
  int max_parallel_;
};

}  // namespace pantopt
