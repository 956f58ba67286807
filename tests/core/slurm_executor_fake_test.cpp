// The Slurm executor's own logic (retries, holds and releases, cancel and reattach) against fake
// Slurm clients: /bin/sh scripts named sbatch, squeue, scontrol and scancel first on PATH, which
// run each job at once (or keep it held) and keep its state in a folder. No cluster: these run
// with every test (the real cluster's tests are tests/slurm, label `slurm`).
#include <gtest/gtest.h>
#include <stdlib.h>

#include <chrono>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "pantopt/core/command_evaluator.hpp"
#include "pantopt/core/slurm_executor.hpp"
#include "support/scratch_dir.hpp"

namespace pantopt {
namespace {

using test_support::read_text;
using test_support::ScratchDir;

// A job runs when submitted (or released): exit 0 -> COMPLETED, 143 -> CANCELLED (as a job
// someone scancelled), else FAILED. $FAKE_SLURM/log gets one line per client call.
const char* const kRunJob =
    "run_job() {  # id\n"
    "  . \"$FAKE_SLURM/jobs/$1.cmd\"\n"
    "  /bin/sh \"$script\" >\"$out\" 2>\"$err\"\n"
    "  case $? in 0) s=COMPLETED ;; 143) s=CANCELLED ;; *) s=FAILED ;; esac\n"
    "  echo \"$s\" >\"$FAKE_SLURM/jobs/$1.state\"\n"
    "}\n";

class FakeSlurm : public ::testing::Test {
 protected:
  void SetUp() override {
    clear_batch_stop();
    const std::string fake = dir_ / "fake";
    std::filesystem::create_directories(fake + "/bin");
    std::filesystem::create_directories(fake + "/jobs");
    ::setenv("FAKE_SLURM", fake.c_str(), 1);
    ::setenv("PATH", (fake + "/bin:" + ::getenv("PATH")).c_str(), 1);
    dir_.script("fake/bin/sbatch", std::string(kRunJob) +
                                       "echo \"sbatch $*\" >>\"$FAKE_SLURM/log\"\n"
                                       "n=$(cat \"$FAKE_SLURM/next\" 2>/dev/null || echo 101)\n"
                                       "echo $((n + 1)) >\"$FAKE_SLURM/next\"\n"
                                       "hold=0\n"
                                       "for a; do case $a in\n"
                                       "  --output=*) out=${a#--output=} ;;\n"
                                       "  --error=*) err=${a#--error=} ;;\n"
                                       "  --hold) hold=1 ;;\n"
                                       "esac; script=$a; done\n"
                                       "printf 'script=%s\\nout=%s\\nerr=%s\\n' \"$script\" "
                                       "\"$out\" \"$err\" >\"$FAKE_SLURM/jobs/$n.cmd\"\n"
                                       "if [ $hold = 1 ]; then\n"
                                       "  echo PENDING >\"$FAKE_SLURM/jobs/$n.state\"\n"
                                       "else run_job $n; fi\n"
                                       "echo \"$n;cluster\"\n");
    dir_.script("fake/bin/squeue",
                "echo \"squeue $*\" >>\"$FAKE_SLURM/log\"\n"
                "ids=$3 format=$5  # squeue -h -j IDS -o FORMAT\n"
                "for id in $(echo \"$ids\" | tr , ' '); do\n"
                "  f=\"$FAKE_SLURM/jobs/$id.state\"; [ -e \"$f\" ] || continue\n"
                "  s=$(cat \"$f\")\n"
                "  case $format in *%r*) [ $s = PENDING ] && r=JobHeldUser || r=None\n"
                "    echo \"$id $s $r\" ;; *) echo \"$id $s\" ;; esac\n"
                "done\n");
    dir_.script(
        "fake/bin/scontrol",
        std::string(kRunJob) +
            "echo \"scontrol $*\" >>\"$FAKE_SLURM/log\"\n"
            "if [ \"$1\" = release ]; then run_job \"$2\"; exit 0; fi\n"
            "f=\"$FAKE_SLURM/jobs/$3.state\"\n"
            "if [ ! -e \"$f\" ]; then\n"
            "  echo 'slurm_load_jobs error: Invalid job id specified' >&2; exit 1; fi\n"
            "echo \"JobId=$3 JobName=x JobState=$(cat \"$f\") Reason=None ExitCode=1:0\"\n");
    dir_.script("fake/bin/scancel",
                "echo \"scancel $*\" >>\"$FAKE_SLURM/log\"\n"
                "echo CANCELLED >\"$FAKE_SLURM/jobs/$1.state\"\n");
  }
  void TearDown() override { clear_batch_stop(); }

  // The client calls so far whose line starts with `tool`.
  std::vector<std::string> calls(const std::string& tool) const {
    std::vector<std::string> lines;
    std::istringstream log(read_text(dir_ / "fake/log"));
    for (std::string line; std::getline(log, line);)
      if (line.rfind(tool + " ", 0) == 0) lines.push_back(line);
    return lines;
  }

  // A command running `body` (/bin/sh) in the run directory.
  CommandSettings command(const std::string& body, int retries) const {
    CommandSettings s;
    s.argv = {dir_.script("pipeline.sh", body)};
    s.retries = retries;
    return s;
  }

  EvaluationJob job(const std::string& point_id, double angle_deg) const {
    return {{angle_deg, Direction::upstream, 350.0}, {dir_ / ("runs/" + point_id), point_id}};
  }

  // Polls until `count` points are reported (at most 20 s).
  static std::vector<FinishedJob> poll_for(SlurmExecutor& executor, std::size_t count) {
    std::vector<FinishedJob> all;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (all.size() < count && std::chrono::steady_clock::now() < deadline)
      for (auto& f : executor.poll(std::chrono::milliseconds(500))) all.push_back(std::move(f));
    return all;
  }

  static SlurmSettings fast(int max_parallel) {
    SlurmSettings s;
    s.poll_interval_s = 0.05;
    s.max_parallel = max_parallel;
    return s;
  }

  ScratchDir dir_;
};

TEST_F(FakeSlurm, AFailedJobIsSubmittedAgainAndThePointReportedOnceUnderItsFirstId) {
  const CommandEvaluator evaluator(command(
      "if [ -e tried ]; then echo '{\"uplift_N\": 21.5}'; else touch tried; exit 3; fi\n", 2));
  SlurmExecutor executor(fast(4), *evaluator.batch_command());
  const EvaluationJob p1 = job("p1", 4.75);
  EXPECT_EQ(executor.submit(evaluator, p1), "101");
  const auto finished = poll_for(executor, 1);
  ASSERT_EQ(finished.size(), 1u);
  EXPECT_EQ(finished[0].job_id, "101");
  ASSERT_TRUE(finished[0].evaluation.ok()) << finished[0].evaluation.message;
  EXPECT_EQ(*finished[0].evaluation.uplift_N, 21.5);
  EXPECT_EQ(finished[0].evaluation.attempt, 2);
  EXPECT_EQ(calls("sbatch").size(), 2u);
  EXPECT_EQ(read_text(p1.context.run_dir + "/slurm-jobs.txt"), "1 101\n2 102\n");
  EXPECT_TRUE(executor.poll(std::chrono::milliseconds(100)).empty());  // reported once
}

TEST_F(FakeSlurm, AJobThatKeepsFailingIsSubmittedOnceAndAgainPerRetryThenFails) {
  const CommandEvaluator evaluator(command("echo broken >&2; exit 3\n", 1));
  SlurmExecutor executor(fast(4), *evaluator.batch_command());
  executor.submit(evaluator, job("p1", 4.75));
  const auto finished = poll_for(executor, 1);
  ASSERT_EQ(finished.size(), 1u);
  EXPECT_EQ(finished[0].job_id, "101");
  EXPECT_EQ(finished[0].evaluation.status, EvaluationStatus::failed);
  EXPECT_EQ(finished[0].evaluation.message,
            "Slurm job 102 ended FAILED (reason None, exit code 1:0): broken (attempt 2 of 2)");
  EXPECT_EQ(calls("sbatch").size(), 2u);  // retries = 1: two attempts, not three
}

TEST_F(FakeSlurm, AJobSomeoneCancelledIsNotSubmittedAgain) {
  const CommandEvaluator evaluator(command("exit 143\n", 3));
  SlurmExecutor executor(fast(4), *evaluator.batch_command());
  executor.submit(evaluator, job("p1", 4.75));
  const auto finished = poll_for(executor, 1);
  ASSERT_EQ(finished.size(), 1u);
  EXPECT_EQ(finished[0].evaluation.status, EvaluationStatus::failed);
  EXPECT_EQ(finished[0].evaluation.message.rfind("Slurm job 101 ended CANCELLED", 0), 0u)
      << finished[0].evaluation.message;
  EXPECT_EQ(calls("sbatch").size(), 1u);
}

TEST_F(FakeSlurm, JobsBeyondMaxParallelAreHeldAndReleasedAsOthersFinish) {
  const CommandEvaluator evaluator(command("echo '{\"uplift_N\": 3}'\n", 0));
  SlurmExecutor executor(fast(1), *evaluator.batch_command());
  executor.submit(evaluator, job("p1", 1.0));
  executor.submit(evaluator, job("p2", 2.0));
  const auto sbatch = calls("sbatch");
  ASSERT_EQ(sbatch.size(), 2u);
  EXPECT_EQ(sbatch[0].find("--hold"), std::string::npos) << sbatch[0];
  EXPECT_NE(sbatch[1].find("--hold"), std::string::npos) << sbatch[1];
  EXPECT_TRUE(calls("scontrol release").empty());
  const auto finished = poll_for(executor, 2);
  ASSERT_EQ(finished.size(), 2u);
  EXPECT_EQ(calls("scontrol release"), (std::vector<std::string>{"scontrol release 102"}));
  for (const auto& f : finished) EXPECT_TRUE(f.evaluation.ok()) << f.evaluation.message;
}

TEST_F(FakeSlurm, AJobPantoptCancelledIsNotReattachedButARunningOneIs) {
  const CommandEvaluator evaluator(command("echo '{\"uplift_N\": 3}'\n", 0));
  const EvaluationJob p1 = job("p1", 1.0);
  const EvaluationJob p2 = job("p2", 2.0);
  {
    SlurmExecutor executor(fast(1), *evaluator.batch_command());
    executor.submit(evaluator, p1);              // runs
    executor.submit(evaluator, p2);              // held
    EXPECT_TRUE(executor.cancel("102"));         // scancelled by pantopt
    EXPECT_TRUE(executor.cancel("no-such-id"));  // not followed: nothing to do
    EXPECT_EQ(calls("scancel"), (std::vector<std::string>{"scancel 102"}));
    EXPECT_EQ(read_text(p2.context.run_dir + "/slurm-jobs.txt"), "1 102\n0 102\n");
  }
  SlurmExecutor later(fast(1), *evaluator.batch_command());
  EXPECT_FALSE(later.reattach("102", p2));  // the point is submitted again
  EXPECT_FALSE(later.reattach("local-3", p2));
  ASSERT_TRUE(later.reattach("101", p1));
  const auto finished = poll_for(later, 1);
  ASSERT_EQ(finished.size(), 1u);
  EXPECT_EQ(finished[0].job_id, "101");
  EXPECT_EQ(*finished[0].evaluation.uplift_N, 3.0);
}

TEST_F(FakeSlurm, AHeldJobOfAnEarlierRunIsReattachedHeldAndReleasedOnce) {
  const CommandEvaluator evaluator(command("echo '{\"uplift_N\": 3}'\n", 0));
  const EvaluationJob p1 = job("p1", 1.0);
  const EvaluationJob p2 = job("p2", 2.0);
  {
    SlurmExecutor executor(fast(1), *evaluator.batch_command());
    executor.submit(evaluator, p1);  // runs
    executor.submit(evaluator, p2);  // held; the run ends before releasing it
  }
  SlurmExecutor later(fast(1), *evaluator.batch_command());
  ASSERT_TRUE(later.reattach("101", p1));
  ASSERT_TRUE(later.reattach("102", p2));  // squeue: PENDING, reason JobHeldUser
  const auto finished = poll_for(later, 2);
  ASSERT_EQ(finished.size(), 2u);
  EXPECT_EQ(calls("scontrol release"), (std::vector<std::string>{"scontrol release 102"}));
  for (const auto& f : finished) EXPECT_EQ(*f.evaluation.uplift_N, 3.0) << f.job_id;
}

}  // namespace
}  // namespace pantopt
