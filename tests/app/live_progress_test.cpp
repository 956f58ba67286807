// LiveProgress (app/campaign_progress.hpp), the terminal's progress: one status line redrawn in
// place while a batch runs (done / running / failed, estimate and sd, elapsed, ETA), permanent
// lines for the campaign's events and failed evaluations, nothing left of the status line when
// the batch is over; TextProgress's lines carry a UTC time stamp and the elapsed time.
#include "pantopt/app/campaign_progress.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <sstream>

namespace pantopt::app {
namespace {

const std::string kErase = "\r\033[K";

Evaluation finished(double angle, Direction d, bool ok) {
  Evaluation e;
  e.point = {angle, d, 350.0};
  e.status = ok ? EvaluationStatus::ok : EvaluationStatus::failed;
  if (ok) e.uplift_N = 12.5;
  if (!ok) e.message = "command exited with code 3";
  return e;
}

TEST(LiveProgress, RedrawsOneStatusLineForTheBatchAndErasesItWhenTheBatchEnds) {
  std::ostringstream out;
  LiveProgress progress(out, /*max_parallel=*/2, /*tick=*/false);
  optimize::Optimum estimate;
  estimate.angle_deg = 4.8126;
  estimate.root_sd_deg = 0.25;
  estimate.feasible = true;
  progress.on_iteration(1, 350.0, estimate, 6);
  const std::string iteration_line = out.str();
  EXPECT_NE(iteration_line.find("iteration 1 at 350 km/h: estimate 4.813 deg"), std::string::npos)
      << iteration_line;
  EXPECT_EQ(iteration_line.find('\r'), std::string::npos) << "no batch yet, no status line";

  const std::vector<double> angles = {1.0, 2.0};
  for (double a : angles)
    for (Direction d : kDirections) progress.on_evaluation_started({a, d, 350.0}, "");
  EXPECT_EQ(progress.status_line().rfind("batch 0/4 done, 2 running, 2 queued, 0 failed | estimate "
                                         "4.813 deg, sd 0.250 deg | 0:00 elapsed, ETA ?",
                                         0),
            0u)
      << progress.status_line();
  progress.on_evaluation_finished(1, 4, finished(1.0, Direction::downstream, true));
  EXPECT_EQ(progress.status_line().rfind("batch 1/4 done, 2 running, 1 queued, 0 failed", 0), 0u)
      << progress.status_line();
  EXPECT_NE(progress.status_line().find("ETA 0:00"), std::string::npos) << progress.status_line();
  progress.on_evaluation_finished(2, 4, finished(1.0, Direction::upstream, false));
  EXPECT_EQ(progress.status_line().rfind("batch 2/4 done, 2 running, 1 failed", 0), 0u)
      << progress.status_line();
  const std::string mid = out.str().substr(iteration_line.size());
  // Redrawn in place: each drawing starts with carriage return + erase, no newline between.
  EXPECT_NE(mid.find(kErase + "batch 0/4 done"), std::string::npos) << mid;
  EXPECT_NE(mid.find(kErase + "batch 1/4 done"), std::string::npos) << mid;
  // The failure is a line of its own, the successes are not.
  EXPECT_EQ(mid.find("uplift 12.5 N"), std::string::npos) << mid;
  EXPECT_NE(mid.find(kErase + "  [2/4] angle 1 deg, upstream, 350 km/h: FAILED: command exited "
                              "with code 3"),
            std::string::npos)
      << mid;

  progress.on_evaluation_finished(3, 4, finished(2.0, Direction::downstream, true));
  progress.on_evaluation_finished(4, 4, finished(2.0, Direction::upstream, true));
  EXPECT_EQ(out.str().substr(out.str().size() - kErase.size()), kErase)
      << "the status line is erased at the end of the batch";
  const std::string before_next = out.str();
  progress.on_proposal(350.0, {4.5});
  EXPECT_EQ(out.str().substr(before_next.size()), "  next at 350 km/h: 4.5 deg\n");

  // A new batch starts its counts afresh.
  progress.on_evaluation_started({4.5, Direction::downstream, 350.0}, "7");
  EXPECT_EQ(progress.status_line().rfind("batch 0/1 done, 1 running, 0 failed", 0), 0u)
      << progress.status_line();
}

TEST(TextProgress, EveryLineStartsWithAUtcTimeStampAndTheElapsedTime) {
  std::ostringstream out;
  TextProgress progress(out);
  progress.on_campaign_started("paper", "paper.db", false);
  progress.on_evaluation_started({5.0, Direction::downstream, 350.0}, "3");
  progress.on_evaluation_finished(1, 1, finished(5.0, Direction::downstream, true));
  progress.on_proposal(350.0, {4.8});
  progress.on_speed_reopened(300.0, "verified at 5.86 deg by a fit without a nugget; ...");
  const std::regex stamp(R"(^\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3}Z \+\d+\.\ds (.*)$)");
  std::istringstream lines(out.str());
  std::vector<std::string> texts;
  for (std::string line; std::getline(lines, line);) {
    std::smatch match;
    ASSERT_TRUE(std::regex_match(line, match, stamp)) << line;
    texts.push_back(match[1]);
  }
  ASSERT_EQ(texts.size(), 5u) << out.str();
  EXPECT_EQ(texts[0], "starting campaign 'paper' (paper.db)");
  EXPECT_EQ(texts[1], "  submitted: angle 5 deg, downstream, 350 km/h (job 3)");
  EXPECT_EQ(texts[2].rfind("  [1/1] angle 5 deg, downstream, 350 km/h: uplift 12.5 N (", 0), 0u)
      << texts[2];
  EXPECT_EQ(texts[3], "  next at 350 km/h: 4.8 deg");
  EXPECT_EQ(texts[4], "re-opened 300 km/h: verified at 5.86 deg by a fit without a nugget; ...");
}

}  // namespace
}  // namespace pantopt::app
