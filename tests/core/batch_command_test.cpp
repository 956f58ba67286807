// CommandEvaluator as a BatchCommand (prepare() / finish(), what the Slurm executor runs and
// reads) and the Slurm job script: every argument reaches the program as it is.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "pantopt/core/command_evaluator.hpp"
#include "pantopt/core/process/run_process.hpp"
#include "pantopt/core/slurm_executor.hpp"
#include "support/scratch_dir.hpp"

namespace pantopt {
namespace {

using test_support::read_text;
using test_support::ScratchDir;

const DesignPoint kPoint{4.75, Direction::upstream, 350.0};

TEST(BatchCommand, PrepareExpandsTheCommandAndClearsStaleOutputs) {
  ScratchDir dir;
  CommandSettings s;
  s.argv = {"./eval", "--angle={angle_deg}", "{direction}", "{run_dir}"};
  s.env = {{"CASE", "{point_id}"}};
  s.result_file = "result.json";
  const CommandEvaluator evaluator(s);
  ASSERT_EQ(evaluator.batch_command(), &evaluator);
  const std::string run_dir = dir / "runs/p1";
  std::filesystem::create_directories(run_dir);
  std::ofstream(run_dir + "/stdout.txt") << "old\n";
  std::ofstream(run_dir + "/result.json") << "{\"uplift_N\": 1}\n";

  const PreparedCommand command = evaluator.prepare(kPoint, {run_dir, "p1"});
  EXPECT_EQ(command.argv,
            (std::vector<std::string>{"./eval", "--angle=4.75", "upstream", run_dir}));
  EXPECT_EQ(command.env, (std::map<std::string, std::string>{{"CASE", "p1"}}));
  EXPECT_EQ(command.working_dir, run_dir);
  EXPECT_EQ(command.stdout_path, run_dir + "/stdout.txt");
  EXPECT_EQ(command.stderr_path, run_dir + "/stderr.txt");
  EXPECT_FALSE(std::filesystem::exists(run_dir + "/stdout.txt"));
  EXPECT_FALSE(std::filesystem::exists(run_dir + "/result.json"));
  EXPECT_EQ(read_text(run_dir + "/command.txt"), "./eval --angle=4.75 upstream " + run_dir + "\n");

  // A later attempt keeps the earlier one's output.
  std::ofstream(run_dir + "/stdout.txt") << "attempt 1\n";
  evaluator.prepare(kPoint, {run_dir, "p1"}, 2);
  EXPECT_EQ(read_text(run_dir + "/stdout.attempt1.txt"), "attempt 1\n");
}

TEST(BatchCommand, FinishReadsTheRunDirectoryLikeEvaluate) {
  ScratchDir dir;
  CommandSettings s;
  s.argv = {"/bin/true"};
  const CommandEvaluator evaluator(s);
  const std::string run_dir = dir / "runs/p1";
  evaluator.prepare(kPoint, {run_dir, "p1"});
  std::ofstream(run_dir + "/stdout.txt") << "log\n{\"uplift_N\": 21.5, \"drag_N\": 3}\n";

  FinishedRun ok;
  ok.started_at = "2026-01-01T00:00:00Z";
  const Evaluation e = evaluator.finish(kPoint, {run_dir, "p1"}, ok);
  ASSERT_TRUE(e.ok()) << e.message;
  EXPECT_EQ(*e.uplift_N, 21.5);
  EXPECT_EQ(e.outputs.at("drag_N"), 3.0);
  EXPECT_EQ(e.started_at, "2026-01-01T00:00:00Z");
  EXPECT_EQ(e.run_dir, run_dir);

  FinishedRun failed;
  failed.failure = "Slurm job 7 ended TIMEOUT";
  const Evaluation f = evaluator.finish(kPoint, {run_dir, "p1"}, failed);
  EXPECT_EQ(f.status, EvaluationStatus::failed);
  EXPECT_FALSE(f.uplift_N.has_value());
  EXPECT_EQ(f.message, "Slurm job 7 ended TIMEOUT");

  std::ofstream(run_dir + "/stdout.txt") << "no json here\n";
  const Evaluation g = evaluator.finish(kPoint, {run_dir, "p1"}, ok);
  EXPECT_EQ(g.status, EvaluationStatus::failed);
  EXPECT_FALSE(g.message.empty());
}

// The job script run by /bin/sh hands the program exactly the arguments and environment given.
TEST(SlurmJobScript, QuotesEveryArgumentSoThatItArrivesAsItIs) {
  ScratchDir dir;
  const std::string run_dir = dir / "run dir 'x'";
  std::filesystem::create_directories(run_dir);
  PreparedCommand command;
  const std::vector<std::string> args = {"it's", "$HOME", "`id`",  "a b", "", "line\nbreak",
                                         "\\",   "*",     "\"q\"", "{x}", "-"};
  command.argv = {"/usr/bin/python3", "-c",
                  "import os, sys\n"
                  "sys.stdout.write('\\0'.join([os.getcwd(), os.environ['ODD']] + sys.argv[1:]))"};
  command.argv.insert(command.argv.end(), args.begin(), args.end());
  command.env = {{"ODD", "v'$x y"}};
  command.working_dir = run_dir;
  const std::string script = slurm_job_script(command, "point\nwith newline");
  EXPECT_EQ(script.rfind("#!/bin/sh\n", 0), 0u);
  EXPECT_EQ(script.find("point\nwith"), std::string::npos);
  std::ofstream(dir / "job.sh") << script;

  ProcessRequest request;
  request.argv = {"/bin/sh", dir / "job.sh"};
  request.working_dir = dir.path().string();
  request.stdout_path = dir / "out.txt";
  request.stderr_path = dir / "err.txt";
  request.timeout_s = 20.0;
  const ProcessOutcome outcome = run_process(request);
  ASSERT_EQ(outcome.end, ProcessEnd::exited) << outcome.error;
  ASSERT_EQ(outcome.exit_code, 0) << read_text(request.stderr_path);
  const std::string out = read_text(request.stdout_path);
  std::vector<std::string> printed;
  for (std::size_t begin = 0;;) {
    const std::size_t end = out.find('\0', begin);
    printed.push_back(out.substr(begin, end == std::string::npos ? end : end - begin));
    if (end == std::string::npos) break;
    begin = end + 1;
  }
  std::vector<std::string> expected = {run_dir, "v'$x y"};
  expected.insert(expected.end(), args.begin(), args.end());
  EXPECT_EQ(printed, expected) << script;
}

}  // namespace
}  // namespace pantopt
