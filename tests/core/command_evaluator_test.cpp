#include "pantopt/core/command_evaluator.hpp"

#include <gtest/gtest.h>

#include <signal.h>
#include <map>

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <thread>

#include "pantopt/core/command_limits.hpp"
#include "pantopt/core/error.hpp"
#include "pantopt/core/executor.hpp"
#include "pantopt/core/process/run_process.hpp"
#include "support/scratch_dir.hpp"

namespace pantopt {
namespace {

using test_support::read_text;
using test_support::ScratchDir;

const DesignPoint kPoint{4.75, Direction::upstream, 350.0};

CommandSettings settings_for(const std::string& script, const ScratchDir& dir) {
  CommandSettings s;
  s.argv = {script, "{angle_deg}", "{direction}", "{speed_kmh}"};
  s.campaign_dir = dir.path().string();
  s.timeout_s = 20.0;
  return s;
}

Evaluation run(const CommandSettings& settings, const ScratchDir& dir,
               const DesignPoint& point = kPoint) {
  return CommandEvaluator(settings).evaluate(point, {dir / "runs/p1", "p1"});
}

// The message of run(settings, dir) (failed: "failed: <reason>", else "ok"), evaluated in a child
// process that is killed after `limit_s`: a regression that blocks fails the test ("hung")
// instead of hanging it.
std::string run_within(double limit_s, const CommandSettings& settings, const ScratchDir& dir) {
  int out[2];
  if (::pipe(out) != 0) return "pipe failed";
  const pid_t child = ::fork();
  if (child == 0) {
    ::close(out[0]);
    const Evaluation e = run(settings, dir);
    const std::string text = e.status == EvaluationStatus::failed ? "failed: " + e.message : "ok";
    const bool written =
        ::write(out[1], text.data(), text.size()) == static_cast<ssize_t>(text.size());
    ::_exit(written ? 0 : 1);
  }
  ::close(out[1]);
  std::string text;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(limit_s);
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    pollfd ready{out[0], POLLIN, 0};
    if (left.count() <= 0 || ::poll(&ready, 1, static_cast<int>(left.count())) == 0) {
      ::kill(child, SIGKILL);
      text = "hung";
      break;
    }
    char buffer[4096];
    const ssize_t n = ::read(out[0], buffer, sizeof buffer);
    if (n <= 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(out[0]);
  ::waitpid(child, nullptr, 0);
  return text;
}

TEST(CommandEvaluator, ReadsTheLastJsonLineWithOutputsAndComponents) {
  ScratchDir dir;
  const std::string script = dir.script("eval.sh",
                                        "printf '%s\\n' \"$@\" > args.txt\n"
                                        "echo 'solver log {not json}'\n"
                                        "echo '{\"uplift_N\": 1.0}'\n"
                                        "echo '{\"uplift_N\": 12.5, \"baffle_lift_N\": 3.25, "
                                        "\"drag_N\": 40, \"label\": \"x\", \"converged\": true, "
                                        "\"components\": {\"panhead\": {\"Fz_N\": 1.5}}}'\n"
                                        "echo 'done'\n");
  const Evaluation e = run(settings_for(script, dir), dir);
  ASSERT_TRUE(e.ok()) << e.message;
  EXPECT_EQ(*e.uplift_N, 12.5);
  EXPECT_EQ(*e.baffle_lift_N, 3.25);
  // Component loads are kept as they are (pantograph::ComponentStaticsEvaluator turns them into
  // an uplift).
  EXPECT_EQ(e.outputs, (std::map<std::string, double>{{"drag_N", 40.0}}));
  EXPECT_EQ(e.components_json, R"({"panhead":{"Fz_N":1.5}})");
  EXPECT_EQ(e.attempt, 1);
  EXPECT_EQ(e.run_dir, dir / "runs/p1");
  EXPECT_EQ(e.point.key(), kPoint.key());
  EXPECT_FALSE(e.started_at.empty());
  EXPECT_LE(e.started_at, e.finished_at);
  // Run in the run directory, whose stdout, stderr and command line are kept.
  EXPECT_EQ(read_text(dir.path() / "runs/p1/args.txt"), "4.75\nupstream\n350\n");
  EXPECT_NE(read_text(dir.path() / "runs/p1/stdout.txt").find("solver log"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "runs/p1/stderr.txt"));
  EXPECT_EQ(read_text(dir.path() / "runs/p1/command.txt"), script + " 4.75 upstream 350\n");
}

TEST(CommandEvaluator, MapsDirectionNamesAndPassesArgumentsIntactWithoutAShell) {
  ScratchDir dir;
  const std::string script = dir.script("eval.sh",
                                        "printf '[%s]\\n' \"$@\" > args.txt\n"
                                        "echo '{\"uplift_N\": 1}'\n");
  CommandSettings s = settings_for(script, dir);
  s.argv = {script,        "--direction={direction}", "two words; $(touch hacked) *",
            "{{literal}}", "{campaign_dir}/case",     "{run_dir}",
            "{point_id}"};
  s.direction_names = {"down", "up"};
  const Evaluation e = run(s, dir);
  ASSERT_TRUE(e.ok()) << e.message;
  EXPECT_EQ(read_text(dir.path() / "runs/p1/args.txt"),
            "[--direction=up]\n[two words; $(touch hacked) *]\n[{literal}]\n[" +
                dir.path().string() + "/case]\n[" + (dir / "runs/p1") + "]\n[p1]\n");
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "runs/p1/hacked"));
}

TEST(CommandEvaluator, NumbersAreWrittenToReadBackExactly) {
  ScratchDir dir;
  CommandSettings s = settings_for("/bin/true", dir);
  CommandEvaluator evaluator(s);
  const double third = 1.0 / 3.0;
  const auto argv = evaluator.expand_argv({third, Direction::downstream, 0.1}, {"r", "p"});
  EXPECT_EQ(std::strtod(argv[1].c_str(), nullptr), third);
  EXPECT_EQ(argv[1], "0.33333333333333331");  // the text earlier releases wrote
  EXPECT_EQ(argv[2], "downstream");
  EXPECT_EQ(argv[3], "0.1");
  EXPECT_EQ(evaluator.expand_argv({-17.0, Direction::downstream, 350.0}, {"r", "p"})[1], "-17");
  EXPECT_EQ(evaluator.expand_argv({0.0001, Direction::downstream, 350.0}, {"r", "p"})[1], "0.0001");
  EXPECT_EQ(evaluator.expand_argv({std::nullopt, Direction::downstream, 350.0}, {"r", "p"})[1],
            "none");
}

// A command that is not told the point would run one computation for every point.
std::string point_input_problem(std::vector<std::string> argv, bool several_speeds,
                                std::map<std::string, std::string> env = {}) {
  CommandSettings s;
  s.argv = std::move(argv);
  s.env = std::move(env);
  return CommandEvaluator(s).point_input_problem(several_speeds);
}

TEST(CommandEvaluator, ACommandMustBeToldTheAngleTheDirectionAndSeveralSpeeds) {
  EXPECT_EQ(point_input_problem({"run", "--angle={angle_deg}"}, false),
            "neither argv nor env passes {direction} to the program, so every point would run "
            "the same command and return the same uplift; add it to argv (e.g. "
            "\"--direction={direction}\") or to an env value ({point_id} or {run_dir} name the "
            "whole point, for a pipeline that reads it from there)");
  EXPECT_NE(point_input_problem({"run", "{direction}"}, false)
                .find("neither argv nor env passes {angle_deg} to the program"),
            std::string::npos);
  EXPECT_NE(point_input_problem({"run"}, true)
                .find("passes {angle_deg}, {direction} or {speed_kmh} to the program"),
            std::string::npos);
  // One speed: a pipeline set up for it need not be told the speed.
  EXPECT_EQ(point_input_problem({"run", "{angle_deg}", "{direction}"}, false), "");
  EXPECT_NE(point_input_problem({"run", "{angle_deg}", "{direction}"}, true)
                .find("passes {speed_kmh} to the program, so every point"),
            std::string::npos);
  EXPECT_NE(point_input_problem({"run", "{angle_deg}", "{direction}"}, true)
                .find("(e.g. \"--speed={speed_kmh}\")"),
            std::string::npos);
  // In env values, or through the names of the whole point.
  EXPECT_EQ(point_input_problem({"run", "{angle_deg}"}, true,
                                {{"DIR", "{direction}"}, {"V", "{speed_kmh}"}}),
            "");
  EXPECT_EQ(point_input_problem({"run", "--point={point_id}"}, true), "");
  EXPECT_EQ(point_input_problem({"run"}, false, {{"RUN", "{run_dir}"}}), "");
  // A literal brace is not a placeholder.
  EXPECT_NE(point_input_problem({"run", "{angle_deg}", "{{direction}}"}, false)
                .find("passes {direction}"),
            std::string::npos);
}

TEST(CommandEvaluator, NonZeroExitGivesTheCodeAndTheLastStderrLine) {
  ScratchDir dir;
  const std::string script = dir.script("eval.sh",
                                        "echo 'starting' >&2\necho 'mesh failed: 3 bad cells' >&2\n"
                                        "echo '{\"uplift_N\": 1}'\nexit 3\n");
  const Evaluation e = run(settings_for(script, dir), dir);
  EXPECT_EQ(e.status, EvaluationStatus::failed);
  EXPECT_FALSE(e.uplift_N.has_value());
  EXPECT_EQ(e.message, "exit code 3: mesh failed: 3 bad cells");
}

// A pretty-printed result (Python's json.dump(..., indent=2), pantopt eval --json) failed with
// "no JSON object on stdout (last line: '}')". A one-line object inside it (an array element)
// is not taken for the result.
TEST(CommandEvaluator, AResultOverSeveralLinesEndingStdoutIsRead) {
  ScratchDir dir;
  const std::string script = dir.script("eval.sh", R"(echo 'solver log {not json}'
echo '{"uplift_N": 1.0}'
cat <<'JSON'
{
  "uplift_N": 12.5,
  "residuals": [
    {"p": 1e-6}
  ],
  "drag_N": 40
}
JSON
)");
  const Evaluation e = run(settings_for(script, dir), dir);
  ASSERT_TRUE(e.ok()) << e.message;
  EXPECT_EQ(*e.uplift_N, 12.5);
  EXPECT_EQ(e.outputs, (std::map<std::string, double>{{"drag_N", 40.0}}));
  // Not an object's end: the last one-line object counts, as before.
  const Evaluation braces = run(
      settings_for(dir.script("b.sh", "echo '{\"uplift_N\": 2.5}'\necho 'x {'\necho '}'\n"), dir),
      dir);
  ASSERT_TRUE(braces.ok()) << braces.message;
  EXPECT_EQ(*braces.uplift_N, 2.5);
  // An array of 80 objects, each opening on a deeper line, and an OpenFOAM-like dictionary in the
  // log before it: the outer object is found.
  std::string many =
      "printf 'FoamFile\\n{\\n    version 2.0;\\n}\\n'\ncat <<'JSON'\n{\n  \"history\": [\n";
  for (int i = 0; i < 80; ++i) many += "    {\n      \"p\": 1\n    },\n";
  many += "    {}\n  ],\n  \"uplift_N\": 7.25\n}\nJSON\n";
  const Evaluation long_result = run(settings_for(dir.script("many.sh", many), dir), dir);
  ASSERT_TRUE(long_result.ok()) << long_result.message;
  EXPECT_EQ(*long_result.uplift_N, 7.25);
  // A trailing comma: its parse error, not an inner one-line object taken for the result.
  const Evaluation bad = run(settings_for(dir.script("bad.sh", R"(cat <<'JSON'
{
  "start": {"uplift_N": 1},
  "uplift_N": 3,
}
JSON
)"),
                                          dir),
                             dir);
  EXPECT_EQ(bad.status, EvaluationStatus::failed);
  const std::string parse_error =
      "no JSON object on stdout: the object over several lines that ends it does not parse: ";
  EXPECT_EQ(bad.message.substr(0, parse_error.size()), parse_error);
}

TEST(CommandEvaluator, GarbageOnStdoutIsAFailure) {
  ScratchDir dir;
  const Evaluation e = run(settings_for(dir.script("eval.sh", "echo 'Segmentation?'\n"), dir), dir);
  EXPECT_EQ(e.status, EvaluationStatus::failed);
  EXPECT_EQ(e.message, "no JSON object on stdout (last line: 'Segmentation?')");
  const Evaluation half =
      run(settings_for(dir.script("half.sh", "echo '{\"uplift_N\": 1,}'\n"), dir), dir);
  EXPECT_EQ(half.status, EvaluationStatus::failed);
  EXPECT_EQ(half.message.rfind("no JSON object on stdout: the last line that looks like one", 0),
            0u)
      << half.message;
}

TEST(CommandEvaluator, NonFiniteOrMissingUpliftIsAFailure) {
  ScratchDir dir;
  const auto message_for = [&](const std::string& json) {
    const std::string script = dir.script("eval.sh", "echo '" + json + "'\n");
    return run(settings_for(script, dir), dir).message;
  };
  EXPECT_EQ(message_for(R"({"uplift_N": NaN, "drag_N": 1})"), "\"uplift_N\" is not finite (NaN)");
  EXPECT_EQ(message_for(R"({"uplift_N": -Infinity})"), "\"uplift_N\" is not finite (-Infinity)");
  EXPECT_EQ(message_for(R"({"drag_N": 1})"),
            "the result has neither \"uplift_N\" nor a \"components\" object");
  EXPECT_EQ(message_for(R"({"uplift_N": "12"})"), "\"uplift_N\" is a string, not a number");
  EXPECT_EQ(message_for(R"({"uplift_N": null})"), "\"uplift_N\" is null, not a number");
  // Valid JSON that no double holds.
  EXPECT_EQ(message_for(R"({"uplift_N": 1e400})"), "\"uplift_N\" is not finite (1e400)");
  EXPECT_EQ(message_for(R"({"uplift_N": -2.5E+999})"), "\"uplift_N\" is not finite (-2.5E+999)");
}

TEST(CommandEvaluator, NonFiniteExtraOutputsAreSkippedWithANote) {
  ScratchDir dir;
  const std::string script =
      dir.script("eval.sh", "echo '{\"uplift_N\": 2, \"drag_N\": NaN, \"note\": \"NaN\"}'\n");
  const Evaluation e = run(settings_for(script, dir), dir);
  ASSERT_TRUE(e.ok()) << e.message;
  EXPECT_TRUE(e.outputs.empty());
  EXPECT_EQ(e.message, "\"drag_N\" is not finite (NaN): ignored");

  // A number beyond a double's range is the same; one below it is 0; the others are kept.
  const Evaluation huge =
      run(settings_for(dir.script("huge.sh",
                                  "echo '{\"uplift_N\": 2, \"drag_N\": 1e400, "
                                  "\"tiny\": 1e-400, \"lift\": [1e400], \"cl\": 0.5}'\n"),
                       dir),
          dir);
  ASSERT_TRUE(huge.ok()) << huge.message;
  EXPECT_EQ(huge.uplift_N, 2.0);
  EXPECT_EQ(huge.outputs, (std::map<std::string, double>{{"cl", 0.5}, {"tiny", 0.0}}));
  EXPECT_EQ(huge.message, "\"drag_N\" is not finite (1e400): ignored");
}

TEST(CommandEvaluator, MembersNamedLikeATableColumnAreNotOutputs) {
  ScratchDir dir;
  const std::string script =
      dir.script("eval.sh",
                 "echo '{\"uplift_N\": 2, \"angle_deg\": 5, \"speed_kmh\": 350, \"status\": 1, "
                 "\"baffle_lift_N\": 0.25, \"drag_N\": 3, \"\": 4}'\n");
  const Evaluation e = run(settings_for(script, dir), dir);
  ASSERT_TRUE(e.ok()) << e.message;
  EXPECT_EQ(e.outputs, (std::map<std::string, double>{{"drag_N", 3.0}}));
  EXPECT_EQ(e.baffle_lift_N, 0.25);
  EXPECT_EQ(e.message, "");
}

TEST(CommandEvaluator, TimeoutKillsTheWholeProcessGroup) {
  ScratchDir dir;
  // The grandchild ignores SIGTERM, so only the SIGKILL after the grace period ends it.
  const std::string script =
      dir.script("eval.sh", "sh -c 'trap \"\" TERM; sleep 30' &\necho $! > child.pid\nsleep 30\n");
  CommandSettings s = settings_for(script, dir);
  s.timeout_s = 0.5;
  s.kill_grace_s = 0.5;
  const auto start = std::chrono::steady_clock::now();
  const Evaluation e = run(s, dir);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(e.status, EvaluationStatus::failed);
  EXPECT_EQ(e.message, "timed out after 0.5 s (process group terminated)");
  EXPECT_LT(elapsed, 2.0);
  EXPECT_GE(elapsed, 0.5);
  const int child = std::atoi(read_text(dir.path() / "runs/p1/child.pid").c_str());
  ASSERT_GT(child, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  // Gone, or a zombie waiting for init to reap it.
  const std::string stat = read_text("/proc/" + std::to_string(child) + "/stat");
  EXPECT_TRUE(stat.empty() || stat.find(") Z ") != std::string::npos) << stat;
}

TEST(CommandEvaluator, APipelineIgnoringSigtermIsKilledAfterTheGracePeriod) {
  ScratchDir dir;
  // The program itself ignores SIGTERM: only the SIGKILL after kill_grace_s (0.5 s, not the
  // default 10 s) ends it.
  const std::string script = dir.script("eval.sh", "trap '' TERM\nsleep 30 &\nwait\nwait\n");
  CommandSettings s = settings_for(script, dir);
  s.timeout_s = 0.5;
  s.kill_grace_s = 0.5;
  const auto start = std::chrono::steady_clock::now();
  const Evaluation e = run(s, dir);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(e.status, EvaluationStatus::failed);
  EXPECT_EQ(e.message, "timed out after 0.5 s (process group terminated)");
  EXPECT_GE(elapsed, 1.0);  // the timeout and the whole grace period
  EXPECT_LT(elapsed, 3.0);  // not the default grace of 10 s
}

TEST(CommandEvaluator, TheTimeoutSendsSigtermToTheWholeGroup) {
  ScratchDir dir;
  // A child of the pipeline notes the SIGTERM it gets; the program itself ignores it (set once
  // the child has set its trap: the child would inherit the ignored signal), so only a SIGTERM
  // to the group writes the note, during the grace period before SIGKILL ends them all. The
  // timeout leaves a loaded machine time to start both shells.
  const std::string script =
      dir.script("eval.sh",
                 "sh -c 'trap \"echo term > term.txt; exit 0\" TERM; touch ready; sleep 30 & "
                 "wait' &\n"
                 "while [ ! -e ready ]; do sleep 0.05; done\n"
                 "trap '' TERM\n"
                 "sleep 30 &\nwait\nwait\n");
  CommandSettings s = settings_for(script, dir);
  s.timeout_s = 3.0;
  s.kill_grace_s = 1.0;
  const Evaluation e = run(s, dir);
  EXPECT_EQ(e.status, EvaluationStatus::failed);
  EXPECT_EQ(e.message, "timed out after 3 s (process group terminated)");
  EXPECT_EQ(read_text(dir.path() / "runs/p1/term.txt"), "term\n");
}

TEST(CommandEvaluator, RetriesKeepEarlierOutputAndCountAttempts) {
  ScratchDir dir;
  // Fails on the first call, succeeds on the second (a counter beside the script).
  const std::string script = dir.script(
      "eval.sh",
      "n=$(cat \"$0.count\" 2>/dev/null || echo 0); n=$((n + 1)); echo $n > \"$0.count\"\n"
      "echo \"attempt $n\"\n"
      "if [ $n -lt 2 ]; then echo 'licence server busy' >&2; exit 2; fi\n"
      "echo '{\"uplift_N\": 5}'\n");
  CommandSettings s = settings_for(script, dir);
  s.retries = 2;
  const Evaluation e = run(s, dir);
  ASSERT_TRUE(e.ok()) << e.message;
  EXPECT_EQ(e.attempt, 2);
  EXPECT_EQ(read_text(dir.path() / "runs/p1/stdout.attempt1.txt"), "attempt 1\n");
  EXPECT_EQ(read_text(dir.path() / "runs/p1/stderr.attempt1.txt"), "licence server busy\n");

  s.retries = 1;
  std::filesystem::remove(script + ".count");
  const std::string always = dir.script("fail.sh", "echo 'no' >&2\nexit 1\n");
  s.argv = {always};
  const Evaluation failed = run(s, dir);
  EXPECT_EQ(failed.attempt, 2);
  EXPECT_EQ(failed.message, "exit code 1: no (attempt 2 of 2)");
}

TEST(CommandEvaluator, ReadsAResultFileWhenConfigured) {
  ScratchDir dir;
  const std::string script =
      dir.script("eval.sh",
                 "mkdir -p out\nprintf '{\\n  \"uplift_N\": -7.5,\\n  \"lift_N\": 2\\n}\\n' > "
                 "out/result.json\necho '{\"uplift_N\": 99}'\n");
  CommandSettings s = settings_for(script, dir);
  s.result_file = "out/result.json";
  const Evaluation e = run(s, dir);
  ASSERT_TRUE(e.ok()) << e.message;
  EXPECT_EQ(*e.uplift_N, -7.5);
  EXPECT_EQ(e.outputs.at("lift_N"), 2.0);

  s.result_file = "missing.json";
  EXPECT_EQ(run(s, dir).message, "result file 'missing.json' was not written");

  // A rerun in the same run directory whose command writes nothing does not pass the earlier
  // run's file off as its own.
  s.result_file = "out/result.json";
  const std::string silent = dir.script("silent.sh", "exit 0\n");
  s.argv = {silent};
  EXPECT_EQ(run(s, dir).message, "result file 'out/result.json' was not written");
}

// A FIFO at result_file blocked pantopt for good (past timeout_s, SIGTERM and SIGINT); a
// directory there was "not valid JSON".
TEST(CommandEvaluator, AResultFileThatIsNotARegularFileFailsNamingWhatItIs) {
  ScratchDir dir;
  CommandSettings s = settings_for(dir.script("fifo.sh", "mkfifo result.json\n"), dir);
  s.result_file = "result.json";
  s.timeout_s = 5.0;
  EXPECT_EQ(run_within(10.0, s, dir),
            "failed: result file 'result.json' is a FIFO, not a regular file");
  s.argv = {dir.script("dir.sh", "mkdir -p result.json\n")};
  EXPECT_EQ(run_within(10.0, s, dir),
            "failed: result file 'result.json' is a directory, not a regular file");
}

// result.json -> /etc/passwd was read and parsed; a folder on the way symlinked out of the run
// directory was followed too.
TEST(CommandEvaluator, AResultFileReachedThroughASymlinkIsRefusedNamingIt) {
  ScratchDir dir;
  const std::string outside = dir.write("outside/result.json", "{\"uplift_N\": 666}\n");
  CommandSettings s =
      settings_for(dir.script("link.sh", "ln -s " + outside + " result.json\n"), dir);
  s.result_file = "result.json";
  Evaluation e = run(s, dir);
  EXPECT_EQ(e.status, EvaluationStatus::failed);
  EXPECT_EQ(e.message, "result file 'result.json' is a symbolic link (to '" + outside +
                           "'), not a regular file");
  // Inside the run directory too: pantopt follows no symlink there.
  s.argv = {dir.script("inside.sh",
                       "echo '{\"uplift_N\": 3}' > real.json\n"
                       "ln -s real.json result.json\n")};
  EXPECT_EQ(run(s, dir).message,
            "result file 'result.json' is a symbolic link (to 'real.json'), not a regular file");
  s.argv = {dir.script("folder.sh", "ln -sfn " + dir.file("outside") + " out\n")};
  s.result_file = "out/result.json";
  e = run(s, dir);
  EXPECT_EQ(e.status, EvaluationStatus::failed);
  EXPECT_EQ(e.message, "result file 'out/result.json' is below 'out', a symbolic link (to '" +
                           dir.file("outside") + "'), not a folder");
  run(s, dir);  // a rerun removes the earlier result file: not the one outside
  EXPECT_EQ(read_text(outside), "{\"uplift_N\": 666}\n");
}

// A 100 MB result file took 923 MB of memory; stdout is read to its last kMaxResultBytes alike.
TEST(CommandEvaluator, AResultFileLargerThanTheLimitFailsNamingItsSize) {
  ScratchDir dir;
  const auto padded = [&](std::size_t bytes) {  // `bytes` in all, the JSON line at the end
    return dir.script("pad" + std::to_string(bytes) + ".sh",
                      "head -c " + std::to_string(bytes - 16) +
                          " /dev/zero | tr '\\0' ' ' > result.json\n"
                          "echo '{\"uplift_N\": 1}' >> result.json\n");
  };
  CommandSettings s = settings_for(padded(kMaxResultBytes), dir);
  s.result_file = "result.json";
  const Evaluation at_limit = run(s, dir);
  ASSERT_TRUE(at_limit.ok()) << at_limit.message;
  EXPECT_EQ(*at_limit.uplift_N, 1.0);
  s.argv = {padded(kMaxResultBytes + 1)};
  const Evaluation e = run(s, dir);
  EXPECT_EQ(e.status, EvaluationStatus::failed);
  EXPECT_EQ(e.message,
            "result file 'result.json' is 4194305 bytes, more than the limit of "
            "4194304 bytes");
}

// A pipeline that replaces its captured stdout.txt: a symlink there was read (a JSON line in its
// target passed for the result), a FIFO blocked pantopt; a removed run directory was "stdout is
// empty" although the pipeline printed its result.
TEST(CommandEvaluator, AReplacedOrRemovedStdoutFileIsNamed) {
  ScratchDir dir;
  const std::string victim = dir.write("victim.txt", "{\"uplift_N\": 666}\n");
  CommandSettings s =
      settings_for(dir.script("link.sh", "echo '{\"uplift_N\": 1}'\nrm stdout.txt\nln -s " +
                                             victim + " stdout.txt\n"),
                   dir);
  EXPECT_EQ(run_within(10.0, s, dir), "failed: the captured stdout.txt is a symbolic link (to '" +
                                          victim + "'), not a regular file");
  s.argv = {dir.script("fifo.sh", "echo '{\"uplift_N\": 1}'\nrm stdout.txt\nmkfifo stdout.txt\n")};
  EXPECT_EQ(run_within(10.0, s, dir),
            "failed: the captured stdout.txt is a FIFO, not a regular file");
  s.argv = {dir.script("rmdir.sh", "echo '{\"uplift_N\": 1}'\ncd /\nrm -rf \"$1\"\n"), "{run_dir}"};
  EXPECT_EQ(run_within(10.0, s, dir),
            "failed: the captured stdout.txt is missing from the run directory (did the pipeline "
            "remove it, or its run directory?)");
}

TEST(CommandEvaluator, PassesTheExtraEnvironmentWithPlaceholders) {
  ScratchDir dir;
  const std::string script = dir.script(
      "eval.sh", "echo \"{\\\"uplift_N\\\": $PANTOPT_TEST_VALUE}\"\necho \"$CASE\" > case.txt\n");
  CommandSettings s = settings_for(script, dir);
  s.env = {{"PANTOPT_TEST_VALUE", "42.5"}, {"CASE", "{campaign_dir}/case-{point_id}"}};
  const Evaluation e = run(s, dir);
  ASSERT_TRUE(e.ok()) << e.message;
  EXPECT_EQ(*e.uplift_N, 42.5);
  EXPECT_EQ(read_text(dir.path() / "runs/p1/case.txt"), dir.path().string() + "/case-p1\n");
}

TEST(CommandEvaluator, SignalsAndMissingProgramsAreFailures) {
  ScratchDir dir;
  const Evaluation killed = run(settings_for(dir.script("eval.sh", "kill -9 $$\n"), dir), dir);
  EXPECT_EQ(killed.status, EvaluationStatus::failed);
  EXPECT_EQ(killed.message.rfind("killed by signal 9", 0), 0u) << killed.message;

  CommandSettings s = settings_for("no-such-pantopt-pipeline", dir);
  const Evaluation missing = run(s, dir);
  EXPECT_EQ(missing.status, EvaluationStatus::failed);
  EXPECT_EQ(missing.message.rfind("could not start the command: 'no-such-pantopt-pipeline' was "
                                  "not found on PATH",
                                  0),
            0u)
      << missing.message;

  const std::string not_executable = dir.write("plain.txt", "hello\n");
  s.argv = {not_executable};
  const Evaluation refused = run(s, dir);
  EXPECT_NE(refused.message.find("Permission denied"), std::string::npos) << refused.message;
}

TEST(CommandEvaluator, BadTemplatesAreRefusedAtConstruction) {
  ScratchDir dir;
  CommandSettings s = settings_for("/bin/true", dir);
  s.argv.push_back("--speed={speed}");
  try {
    CommandEvaluator evaluator(s);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "command argv[4] '--speed={speed}': unknown placeholder {speed} (did you mean "
                 "'speed_kmh'?)");
  }
  s.argv = {"/bin/true", "{angle_deg"};
  EXPECT_THROW(CommandEvaluator{s}, Error);
  s.argv = {};
  EXPECT_THROW(CommandEvaluator{s}, Error);
  s.argv = {"/bin/true"};
  s.env = {{"X", "{nope}"}};
  EXPECT_THROW(CommandEvaluator{s}, Error);
}

TEST(CommandEvaluator, FingerprintNamesTheTemplateNotTheTimeouts) {
  ScratchDir dir;
  CommandSettings s = settings_for("/opt/cfd/run", dir);
  const std::string base = CommandEvaluator(s).fingerprint();
  EXPECT_EQ(base,
            "command:argv=[\"/opt/cfd/run\",\"{angle_deg}\",\"{direction}\",\"{speed_kmh}\"];"
            "directions=downstream:downstream,upstream:upstream;result_file=");
  s.timeout_s = 1.0;
  s.retries = 4;
  EXPECT_EQ(CommandEvaluator(s).fingerprint(), base);
  s.result_file = "r.json";
  EXPECT_NE(CommandEvaluator(s).fingerprint(), base);
}

TEST(CommandEvaluator, NeedsARunDirectory) {
  ScratchDir dir;
  CommandEvaluator evaluator(settings_for("/bin/true", dir));
  EXPECT_THROW(evaluator.evaluate(kPoint, {"", "p1"}), Error);
}

TEST(CommandEvaluator, ComponentLoadsAloneGiveAnOkResultWithoutUplift) {
  ScratchDir dir;
  const std::string script =
      dir.script("eval.sh", "echo '{\"components\": {\"panhead\": {\"Fz_N\": 10}}}'\n");
  const Evaluation e = run(settings_for(script, dir), dir);
  ASSERT_EQ(e.status, EvaluationStatus::ok) << e.message;
  EXPECT_FALSE(e.uplift_N.has_value());
  EXPECT_EQ(e.components_json, R"({"panhead":{"Fz_N":10}})");
}

// Polls `ready` every 10 ms for up to 20 s; true when it held.
template <class Predicate>
bool wait_until_true(Predicate ready) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!ready() && std::chrono::steady_clock::now() < end)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return ready();
}

// True while `pid` runs (a zombie has ended).
bool process_alive(int pid) {
  const std::string stat = read_text("/proc/" + std::to_string(pid) + "/stat");
  return !stat.empty() && stat.find(") Z ") == std::string::npos;
}

TEST(CommandEvaluator, BackgroundChildrenOfAFinishedProgramAreEnded) {
  ScratchDir dir;
  const std::string script =
      dir.script("eval.sh", "sleep 300 &\necho $! > child.pid\necho '{\"uplift_N\": 1.5}'\n");
  CommandSettings s = settings_for(script, dir);
  s.kill_grace_s = 2.0;
  const auto start = std::chrono::steady_clock::now();
  const Evaluation e = run(s, dir);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(e.status, EvaluationStatus::ok) << e.message;
  const int child = std::atoi(read_text(dir.path() / "runs/p1/child.pid").c_str());
  ASSERT_GT(child, 0);
  EXPECT_FALSE(process_alive(child)) << "the background sleep outlived its pipeline";
  EXPECT_LT(elapsed, 1.5) << "sleep dies of SIGTERM: no need to wait out the grace period";
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "runs/p1" / kProcessFileName));
}

TEST(CommandEvaluator, SymlinkedOutputFilesAreReplacedAndTheirTargetsUntouched) {
  ScratchDir dir;
  const std::string script = dir.script("eval.sh", "echo '{\"uplift_N\": 2.5}'\necho err >&2\n");
  const std::string victim = dir.write("victim.txt", "precious\n");
  std::filesystem::create_directories(dir.path() / "runs/p1");
  for (const char* name : {"stdout.txt", "stderr.txt", "command.txt", "pantopt-process.txt"})
    std::filesystem::create_symlink(victim, dir.path() / "runs/p1" / name);
  const Evaluation e = run(settings_for(script, dir), dir);
  ASSERT_EQ(e.status, EvaluationStatus::ok) << e.message;
  EXPECT_EQ(*e.uplift_N, 2.5);
  EXPECT_EQ(read_text(victim), "precious\n");
  for (const char* name : {"stdout.txt", "stderr.txt", "command.txt"})
    EXPECT_FALSE(std::filesystem::is_symlink(dir.path() / "runs/p1" / name)) << name;
  EXPECT_EQ(read_text(dir.path() / "runs/p1/stderr.txt"), "err\n");
}

TEST(CommandEvaluator, AStopRequestEndsTheProcessGroupWithoutRetrying) {
  ScratchDir dir;
  const std::string script = dir.script(
      "eval.sh", "echo start >> starts.txt\nsleep 300 &\necho $! > child.pid\nsleep 300\n");
  CommandSettings s = settings_for(script, dir);
  s.retries = 2;
  s.kill_grace_s = 1.0;
  std::thread stopper([&] {
    wait_until_true([&] { return !read_text(dir.path() / "runs/p1/child.pid").empty(); });
    request_batch_stop(SIGTERM);
  });
  const auto start = std::chrono::steady_clock::now();
  const Evaluation e = run(s, dir);
  stopper.join();
  clear_batch_stop();
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(e.status, EvaluationStatus::failed);
  EXPECT_NE(e.message.find("interrupted"), std::string::npos) << e.message;
  EXPECT_LT(elapsed, 10.0);
  EXPECT_EQ(read_text(dir.path() / "runs/p1/starts.txt"), "start\n") << "retried after a stop";
  const int child = std::atoi(read_text(dir.path() / "runs/p1/child.pid").c_str());
  ASSERT_GT(child, 0);
  EXPECT_FALSE(process_alive(child));
}

TEST(CommandEvaluator, ARecordedGroupStillRunningIsEndedOnlyWhenItIsThatPipeline) {
  ScratchDir dir;
  // A stand-in for a pipeline an earlier pantopt left running: its own process group.
  const pid_t orphan = ::fork();
  ASSERT_GE(orphan, 0);
  if (orphan == 0) {
    ::setpgid(0, 0);
    ::execl("/bin/sleep", "sleep", "300", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::setpgid(orphan, orphan);
  std::string stat;
  ASSERT_TRUE(wait_until_true([&] {
    stat = read_text("/proc/" + std::to_string(orphan) + "/stat");
    return stat.find("(sleep)") != std::string::npos;
  }));
  std::istringstream fields(stat.substr(stat.rfind(')') + 2));
  std::string field;
  for (int i = 3; i <= 22 && fields >> field; ++i) {
  }
  const std::string start_ticks = field;  // field 22
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  const std::string boot = read_text("/proc/sys/kernel/random/boot_id");
  const auto record = [&](const std::string& ticks) {
    return "pid=" + std::to_string(orphan) + "\npgid=" + std::to_string(orphan) +
           "\nstart_ticks=" + ticks + "\nboot=" + boot.substr(0, boot.find('\n')) +
           "\nhost=" + host + "\n";
  };
  const std::string file = dir.write("pantopt-process.txt", record("1"));  // another start time
  EXPECT_EQ(end_recorded_process(file, 1.0), "");
  EXPECT_TRUE(process_alive(orphan)) << "a reused pid must not be killed";
  EXPECT_FALSE(std::filesystem::exists(file));
  dir.write("pantopt-process.txt", record(start_ticks));
  EXPECT_NE(end_recorded_process(file, 1.0).find("ended process group " + std::to_string(orphan)),
            std::string::npos);
  int status = 0;
  ASSERT_EQ(::waitpid(orphan, &status, 0), orphan);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM);
}

}  // namespace
}  // namespace pantopt
