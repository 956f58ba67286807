// `pantopt run --log-format json`: one JSON object per progress event on the progress stream
// (stderr with --json), in the order the campaign made them, beside the usual final result.
// Plain progress off a terminal (a file, as a Slurm log): time-stamped lines flushed as they
// happen, "started" lines, "next" lines when proposed; --quiet prints only the answer.
#include <gtest/gtest.h>
#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <filesystem>
#include <regex>

#include "support/campaign_workspace.hpp"

namespace pantopt::test_support {
namespace {

using nlohmann::json;

TEST(ProgressLog, JsonLogFormatWritesOneEventPerLineInCampaignOrder) {
  CliWorkspace work;
  std::filesystem::copy_file(std::string(PANTOPT_DATA_DIR) + "/campaigns/paper-350.toml",
                             work.file("paper-350.toml"));
  const CliResult r = work.run({"run", "paper-350.toml", "--json", "--log-format", "json"});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const json result = json::parse(r.out);

  std::vector<json> events;
  for (const std::string& line : split_lines(r.err)) {
    ASSERT_NO_THROW(events.push_back(json::parse(line))) << "not a JSON line: " << line;
  }
  ASSERT_GE(events.size(), 4u);
  std::string last_time;
  double last_elapsed = 0.0;
  for (const json& e : events) {  // every event says when it happened
    const std::string time = e.at("time");
    EXPECT_TRUE(std::regex_match(time, std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3}Z)")))
        << time;
    EXPECT_GE(time, last_time);
    EXPECT_GE(e.at("elapsed_s").get<double>(), last_elapsed);
    last_time = time;
    last_elapsed = e.at("elapsed_s").get<double>();
  }
  EXPECT_EQ(events.front().at("event"), "campaign_started");
  EXPECT_EQ(events.front().at("campaign"), "paper-350");
  EXPECT_FALSE(events.front().at("resumed").get<bool>());
  EXPECT_EQ(events[1].at("event"), "design");
  EXPECT_EQ(events[1].at("angles_deg"), json::parse("[-17.0, 0.0, 17.0]"));
  EXPECT_EQ(events.back().at("event"), "campaign_finished");
  EXPECT_EQ(events.back().at("verified"), result.at("verified"));
  EXPECT_EQ(events.back().at("angle_deg"), result.at("angle_deg"));
  EXPECT_EQ(events.back().at("speed_kmh"), 350.0);

  int started = 0, finished = 0, iterations = 0;
  for (const json& e : events) {
    const std::string kind = e.at("event");
    started += kind == "evaluation_started";
    finished += kind == "evaluation_finished";
    iterations += kind == "iteration";
  }
  // A fresh campaign runs every evaluation it counts, each started before it finished.
  EXPECT_EQ(finished, result.at("evaluations").get<int>());
  EXPECT_EQ(started, finished);
  EXPECT_EQ(iterations, static_cast<int>(result.at("iterations").size()));
}

TEST(ProgressLog, WithoutJsonResultTheEventsGoToStderrAndStdoutKeepsTheTextResult) {
  CliWorkspace work;
  std::filesystem::copy_file(std::string(PANTOPT_DATA_DIR) + "/campaigns/paper-350.toml",
                             work.file("paper-350.toml"));
  ASSERT_EQ(work.run({"run", "paper-350.toml"}).exit_status, 0);
  const CliResult resumed = work.run({"run", "paper-350.toml", "--log-format", "json"});
  ASSERT_EQ(resumed.exit_status, 0) << resumed.err;
  const std::vector<std::string> lines = split_lines(resumed.err);
  ASSERT_FALSE(lines.empty());
  for (const std::string& line : lines) EXPECT_TRUE(json::accept(line)) << line;
  EXPECT_TRUE(json::parse(lines.front()).at("resumed").get<bool>());
  EXPECT_EQ(resumed.out.find("\"event\""), std::string::npos) << resumed.out;
  EXPECT_FALSE(resumed.out.empty());
}

int count_calls(const std::string& log_file, const std::string& event) {
  int n = 0;
  for (const auto& call : read_calls(log_file)) n += call.event == event;
  return n;
}

TEST(ProgressLog, PlainLinesOffATerminalAreTimeStampedAndFlushedAsTheyHappen) {
  CliWorkspace work;
  work.write("truth.py", pipeline_script("time.sleep(0.4)"));
  CampaignText campaign;
  work.write("truth.toml", campaign.text());
  const std::string log = work.file("calls.log");
  const std::string out = work.file(".background.stdout");
  BackgroundPantopt run(work.file("."), {"run", "truth.toml"});

  // The first evaluation's line is in the file within a second of the pipeline finishing it,
  // and its "started" line came before it.
  ASSERT_TRUE(wait_until([&] { return count_calls(log, "done") >= 1 || !run.running(); },
                         std::chrono::seconds(30)));
  ASSERT_TRUE(run.running()) << read_text(out);
  EXPECT_TRUE(wait_until([&] { return read_text(out).find("] angle") != std::string::npos; },
                         std::chrono::seconds(1)))
      << "stdout after the first evaluation:\n"
      << read_text(out);
  const std::string early = read_text(out);
  EXPECT_NE(early.find("submitted: angle -17 deg, downstream"), std::string::npos) << early;
  EXPECT_LT(early.find("submitted: angle -17 deg, downstream"), early.find("] angle")) << early;

  // The 7th pipeline start is the first refinement point: its "next" line was written before.
  ASSERT_TRUE(wait_until([&] { return count_calls(log, "start") >= 7 || !run.running(); },
                         std::chrono::seconds(30)));
  if (count_calls(log, "start") >= 7) {
    EXPECT_NE(read_text(out).find("next at 350 km/h:"), std::string::npos) << read_text(out);
  }
  ASSERT_TRUE(wait_until([&] { return !run.running(); }, std::chrono::seconds(120)));

  // Every progress line: "<UTC ISO 8601 with ms>Z +<elapsed>s <text>", times not decreasing.
  const std::regex stamp(R"(^(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3}Z) \+(\d+\.\d)s (.*)$)");
  std::string last_time;
  double last_elapsed = 0.0;
  int stamped = 0, started = 0, finished = 0;
  bool in_result = false;
  for (const std::string& line : split_lines(read_text(out))) {
    std::smatch match;
    if (!std::regex_match(line, match, stamp)) {
      in_result = true;  // the result follows the progress
      continue;
    }
    EXPECT_FALSE(in_result) << "a progress line after the result: " << line;
    ++stamped;
    EXPECT_GE(match[1].str(), last_time) << line;
    EXPECT_GE(std::stod(match[2].str()), last_elapsed) << line;
    last_time = match[1].str();
    last_elapsed = std::stod(match[2].str());
    const std::string text = match[3];
    started += text.rfind("  submitted: ", 0) == 0;
    finished += std::regex_search(text, std::regex(R"(^  \[\d+/\d+\] angle )"));
  }
  EXPECT_GT(stamped, 10);
  EXPECT_EQ(started, count_calls(log, "start"));
  EXPECT_EQ(finished, count_calls(log, "done"));
  EXPECT_TRUE(in_result) << "no result after the progress";
  // Six evaluations of 0.4 s or more each: the last stamp is some seconds after the first.
  EXPECT_GT(last_elapsed, 2.0);
}

// Runs pantopt with `args` in `dir` on a pseudo terminal (TERM=xterm) and returns what it wrote.
std::string run_on_terminal(const std::string& dir, std::vector<std::string> args) {
  args.insert(args.begin(), PANTOPT_EXE);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  int master = -1;
  const pid_t pid = ::forkpty(&master, nullptr, nullptr, nullptr);
  if (pid < 0) throw std::runtime_error("forkpty failed");
  if (pid == 0) {
    ::setenv("TERM", "xterm", 1);
    if (::chdir(dir.c_str()) != 0) ::_exit(127);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  std::string output;
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(master, buffer, sizeof buffer);
    if (n > 0) {
      output.append(buffer, static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    break;  // EIO: the child closed the terminal
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ::close(master);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << output;
  return output;
}

TEST(ProgressLog, OnATerminalOneStatusLineIsRedrawnInPlace) {
  CliWorkspace work;
  work.write("truth.py", pipeline_script("time.sleep(0.3)"));
  CampaignText campaign;
  campaign.max_parallel = 2;
  work.write("truth.toml", campaign.text());
  const std::string output = run_on_terminal(work.file("."), {"run", "truth.toml"});
  // Redrawn with carriage return + erase to the end of the line, never a new line per job.
  EXPECT_NE(output.find("\r\033[Kbatch 0/6 done, 2 running, 4 queued, 0 failed"), std::string::npos)
      << output;
  EXPECT_TRUE(std::regex_search(output, std::regex(R"(\r\x1b\[Kbatch [1-5]/6 done, \d running, )"
                                                   R"((\d queued, )?0 failed \| \d+:\d\d )"
                                                   R"(elapsed, ETA \d+:\d\d)")))
      << output;
  EXPECT_TRUE(std::regex_search(output, std::regex(R"(\| estimate -?\d+\.\d{3} deg, sd )")))
      << "a refinement batch shows the estimate:\n"
      << output;
  EXPECT_EQ(output.find("started:"), std::string::npos) << "jobs are in the status line";
  EXPECT_EQ(output.find("batch 6/6 done"), std::string::npos) << "a finished batch is not drawn";
  EXPECT_FALSE(std::regex_search(output, std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d)")))
      << "no time stamps on a terminal";
  EXPECT_NE(output.find("iteration 1 at 350 km/h: estimate"), std::string::npos) << output;
  EXPECT_NE(output.find("next at 350 km/h:"), std::string::npos) << output;
}

TEST(ProgressLog, QuietPrintsOnlyTheAnswer) {
  CliWorkspace work;
  std::filesystem::copy_file(std::string(PANTOPT_DATA_DIR) + "/campaigns/paper-350.toml",
                             work.file("paper-350.toml"));
  const CliResult quiet = work.run({"run", "paper-350.toml", "--quiet"});
  ASSERT_EQ(quiet.exit_status, 0) << quiet.err;
  EXPECT_EQ(quiet.err, "");
  for (const char* progress : {"started:", "iteration ", "next at", "initial design", "] angle"})
    EXPECT_EQ(quiet.out.find(progress), std::string::npos) << progress << " in\n" << quiet.out;
  // The answer is all there is, the same as the one a resumed run prints after its progress.
  const CliResult again = work.run({"run", "paper-350.toml"});
  ASSERT_EQ(again.exit_status, 0) << again.err;
  ASSERT_FALSE(quiet.out.empty());
  EXPECT_EQ(again.out.substr(again.out.size() - quiet.out.size()), quiet.out);
  const CliResult json_quiet = work.run({"run", "paper-350.toml", "--quiet", "--json"});
  ASSERT_EQ(json_quiet.exit_status, 0) << json_quiet.err;
  EXPECT_EQ(json_quiet.err, "");
  EXPECT_NO_THROW(json::parse(json_quiet.out)) << json_quiet.out;
}

TEST(ProgressLog, AnUnknownLogFormatIsAnArgumentError) {
  CliWorkspace work;
  std::filesystem::copy_file(std::string(PANTOPT_DATA_DIR) + "/campaigns/paper-350.toml",
                             work.file("paper-350.toml"));
  const CliResult r = work.run({"run", "paper-350.toml", "--log-format", "xml"});
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("--log-format"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(work.file("paper-350.db")));
}

}  // namespace
}  // namespace pantopt::test_support
