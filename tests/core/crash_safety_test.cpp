// A writer killed with SIGKILL in the middle of its work leaves a store that is intact and holds
// only whole evaluations: every one it had finished, none half-written.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>

#include "pantopt/core/results_store.hpp"
#include "support/temp_dir.hpp"

namespace pantopt {
namespace {

// The i-th evaluation of a round: every field derived from i, so a torn row would show.
Evaluation numbered(int i) {
  Evaluation e;
  e.point = {0.01 * i, i % 2 ? Direction::upstream : Direction::downstream, 350.0};
  e.status = EvaluationStatus::ok;
  e.uplift_N = i;
  e.baffle_lift_N = 2.0 * i;
  e.outputs = {{"check", 3.0 * i}};
  e.components_json = "{\"padding\":\"" + std::string(20000 + i, 'x') + "\"}";
  e.message = "complete " + std::to_string(i);
  return e;
}

// Child: records evaluations until killed, telling the parent after each commit.
[[noreturn]] void write_forever(const std::string& path, const std::string& fingerprint,
                                int pipe_out) {
  try {
    ResultsStore store(path);
    const std::int64_t campaign = store.ensure_campaign("crash", "", "");
    for (int i = 0;; ++i) {
      store.record_evaluation(campaign, fingerprint, numbered(i));
      if (write(pipe_out, &i, sizeof i) != sizeof i) _exit(3);
    }
  } catch (...) {
    _exit(2);
  }
}

TEST(ResultsStoreCrash, AKilledWriterLeavesAnIntactStoreWithWholeRowsOnly) {
  test_support::TempDir dir;
  const std::string path = dir.file("crash.db");
  const int rounds = 4;
  std::vector<int> acknowledged(rounds, -1);
  for (int round = 0; round < rounds; ++round) {
    int fds[2];
    ASSERT_EQ(pipe(fds), 0);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      close(fds[0]);
      write_forever(path, "round" + std::to_string(round), fds[1]);
    }
    close(fds[1]);
    // Let it commit a few rows, then kill it at a different moment of its next write each round.
    const int wanted = 5 + 3 * round;
    int last = -1;
    while (last + 1 < wanted && read(fds[0], &last, sizeof last) == sizeof last) {
    }
    usleep(static_cast<useconds_t>(300 * round));
    kill(child, SIGKILL);
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the writer stopped by itself, status " << status;
    // Commits acknowledged after our last read still count.
    while (read(fds[0], &last, sizeof last) == sizeof last) {
    }
    close(fds[0]);
    acknowledged[round] = last;
    ASSERT_GE(last + 1, wanted);
  }

  ResultsStore store(path);
  EXPECT_EQ(store.integrity_check(), "ok");
  for (int round = 0; round < rounds; ++round) {
    EvaluationFilter filter;
    filter.fingerprint = "round" + std::to_string(round);
    const std::vector<StoredEvaluation> rows = store.evaluations(filter);
    // Every acknowledged commit is there; at most the one in flight got in besides.
    ASSERT_GE(static_cast<int>(rows.size()), acknowledged[round] + 1) << round;
    ASSERT_LE(static_cast<int>(rows.size()), acknowledged[round] + 2) << round;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const Evaluation expected = numbered(static_cast<int>(i));
      const Evaluation& got = rows[i].evaluation;
      EXPECT_EQ(got.point.key(), expected.point.key());
      EXPECT_EQ(got.uplift_N, expected.uplift_N);
      EXPECT_EQ(got.baffle_lift_N, expected.baffle_lift_N);
      EXPECT_EQ(got.outputs, expected.outputs);
      EXPECT_EQ(got.components_json, expected.components_json);
      EXPECT_EQ(got.message, expected.message);
    }
  }
}

}  // namespace
}  // namespace pantopt
