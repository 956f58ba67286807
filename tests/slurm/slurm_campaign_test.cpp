// The Slurm executor against a real one-node Slurm cluster (the CTest fixture `slurm`,
// start_slurm.sh, gives SLURM_CONF): `pantopt run` to a verified optimum with jobs running at
// once; SIGKILL of pantopt while jobs run and a restart that re-attaches (no job submitted twice);
// SIGINT leaving the jobs running or, with --cancel-on-exit, cancelling them (and the next run
// submitting those points again); a failing, a cancelled and a timed-out job stored failed with
// Slurm's state and the reason; a failed job submitted again while the command's retries last.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <future>
#include <map>
#include <set>

#include "pantopt/core/command_evaluator.hpp"
#include "pantopt/core/results_store.hpp"
#include "pantopt/core/slurm_executor.hpp"
#include "pantopt/doe/evaluation_ledger.hpp"
#include "support/campaign_workspace.hpp"

namespace pantopt::test_support {
namespace {

using nlohmann::json;

// stdout of a shell command line (the Slurm clients), fails the test on a non-zero exit.
std::string shell_output(const std::string& command) {
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) {
    ADD_FAILURE() << "popen failed: " << command;
    return out;
  }
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
  const int status = ::pclose(pipe);
  EXPECT_EQ(status, 0) << command << "\n" << out;
  return out;
}

// Names of every job Slurm still knows (any state; the fixture keeps them 600 s) with a prefix.
std::map<std::string, int> jobs_named(const std::string& prefix) {
  std::map<std::string, int> names;
  for (const auto& name : split_lines(shell_output("squeue -h -t all -o %j")))
    if (name.rfind(prefix + "-", 0) == 0) ++names[name];
  return names;
}

class SlurmCluster : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* conf = std::getenv("SLURM_CONF");
    ASSERT_TRUE(conf && *conf) << "SLURM_CONF is not set: run through ctest (fixture `slurm`)";
    ASSERT_TRUE(std::filesystem::exists(conf)) << conf << " is missing: the fixture failed";
    clear_batch_stop();
  }
};

// The truth campaign (support/campaign_workspace.hpp) on the cluster: `prefix` names its jobs.
std::string slurm_campaign(const CampaignText& campaign, const std::string& prefix) {
  std::string text = campaign.text();
  const std::string local = "kind = \"local\"\n";
  text.replace(text.find(local), local.size(),
               "kind = \"slurm\"\npoll_interval_s = 0.2\ncpus_per_job = 1\njob_name_prefix = \"" +
                   prefix + "\"\n");
  return text;
}

// A pipeline hook that appends "START END" (epoch seconds) of its sleep to LOG.times.
const char* const kTimedSleep =
    "t0 = time.time()\n"
    "time.sleep(1.0)\n"
    "with open(log_path + '.times', 'a') as f:\n"
    "    f.write('%f %f\\n' % (t0, time.time()))\n";

TEST_F(SlurmCluster, CampaignReachesAVerifiedOptimumWithJobsAtOnce) {
  CliWorkspace work;
  work.write("truth.py", pipeline_script(kTimedSleep));
  CampaignText campaign;
  campaign.max_parallel = 2;
  work.write("truth.toml", slurm_campaign(campaign, "verified"));

  const json result = run_json(work, "truth.toml");
  ASSERT_TRUE(result.is_object());
  EXPECT_TRUE(result.at("verified").get<bool>()) << result.dump(2);
  EXPECT_NEAR(result.at("angle_deg").get<double>(), truth_root_deg(), 0.05);

  // Every evaluation was one job (by name), each point once.
  const json rows = status_rows(work, campaign.store(), campaign.name);
  const auto jobs = jobs_named("verified");
  EXPECT_EQ(jobs.size(), rows.size());
  for (const auto& [name, n] : jobs) EXPECT_EQ(n, 1) << name << " submitted " << n << " times";
  for (const auto& row : rows) EXPECT_EQ(row.at("status"), "ok") << row.dump();

  // At least two pipelines' sleeps overlapped.
  std::vector<std::pair<double, double>> spans;
  for (const auto& line : split_lines(read_text(work.file("calls.log.times")))) {
    double start = 0.0, end = 0.0;
    if (std::sscanf(line.c_str(), "%lf %lf", &start, &end) == 2) spans.emplace_back(start, end);
  }
  ASSERT_EQ(spans.size(), rows.size());
  int overlapping_pairs = 0;
  for (std::size_t i = 0; i < spans.size(); ++i)
    for (std::size_t j = i + 1; j < spans.size(); ++j)
      overlapping_pairs += spans[i].first < spans[j].second && spans[j].first < spans[i].second;
  EXPECT_GE(overlapping_pairs, 1) << "no two jobs ran at once";
  RecordProperty("evaluations", static_cast<int>(rows.size()));
  RecordProperty("overlapping_pairs", overlapping_pairs);

  // The job's script and outputs stay in its run directory.
  const std::string run_dir = work.file("truth.work/a-17.000000_downstream_v350");
  for (const char* name : {"job.sh", "stdout.txt", "stderr.txt", "command.txt"})
    EXPECT_TRUE(std::filesystem::exists(run_dir + "/" + name)) << run_dir << "/" << name;
}

TEST_F(SlurmCluster, KilledCoordinatorReattachesWithoutSubmittingTwice) {
  CliWorkspace work;
  work.write("truth.py", pipeline_script("time.sleep(1.5)"));
  CampaignText campaign;
  campaign.max_parallel = 2;
  work.write("truth.toml", slurm_campaign(campaign, "reattach"));
  const std::string log = work.file("calls.log");
  const auto starts = [&] {
    int n = 0;
    for (const auto& call : read_calls(log)) n += call.event == "start";
    return n;
  };
  {
    // The killed pantopt cannot remove its temporary folder: it goes into the workspace.
    const std::string tmpdir = std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "";
    ::setenv("TMPDIR", work.file(".").c_str(), 1);
    BackgroundPantopt run(work.file("."), {"run", "truth.toml", "--json"});
    tmpdir.empty() ? ::unsetenv("TMPDIR") : ::setenv("TMPDIR", tmpdir.c_str(), 1);
    // Two jobs have run, two more are running, the rest of the design is held in Slurm's queue.
    ASSERT_TRUE(
        wait_until([&] { return starts() >= 3 || !run.running(); }, std::chrono::seconds(60)));
    ASSERT_TRUE(run.running()) << "the campaign ended before it could be killed";
    run.kill_group_and_wait();
  }
  const json rows_at_kill = status_rows(work, campaign.store(), campaign.name);
  int pending_at_kill = 0;
  int queued_at_kill = 0;  // pending rows whose job squeue shows running or waiting
  for (const auto& row : rows_at_kill) {
    if (row.at("status") != "pending") continue;
    ++pending_at_kill;
    EXPECT_TRUE(row.at("job_id").is_string()) << row.dump();
    const std::string state = row.at("scheduler_state").get<std::string>();
    queued_at_kill += state == "RUNNING" || state == "PENDING";
  }
  EXPECT_GE(pending_at_kill, 2) << rows_at_kill.dump(2);
  EXPECT_GE(queued_at_kill, 2) << rows_at_kill.dump(2);
  const auto jobs_at_kill = jobs_named("reattach");
  EXPECT_EQ(jobs_at_kill.size(), 6u) << "the whole initial design is submitted at once";

  const json result = run_json(work, "truth.toml");
  ASSERT_TRUE(result.is_object());
  EXPECT_TRUE(result.at("verified").get<bool>()) << result.dump(2);
  EXPECT_NEAR(result.at("angle_deg").get<double>(), truth_root_deg(), 0.05);

  const json rows = status_rows(work, campaign.store(), campaign.name);
  for (const auto& row : rows) EXPECT_EQ(row.at("status"), "ok") << row.dump();
  const auto jobs = jobs_named("reattach");
  EXPECT_EQ(jobs.size(), rows.size());
  for (const auto& [name, n] : jobs) EXPECT_EQ(n, 1) << name << " submitted " << n << " times";
  for (const auto& [point, n] : starts_by_point(read_calls(log)))
    EXPECT_EQ(n, 1) << point.first << " deg " << point.second << " ran " << n << " times";
  RecordProperty("pending_at_kill", pending_at_kill);
  RecordProperty("evaluations", static_cast<int>(rows.size()));
}

// pantopt ARGS... in `dir` (its own process group), stderr to dir/.interrupted.stderr; SIGINT once
// `ready` holds; returns the exit status.
int interrupted_run(const std::string& dir, std::vector<std::string> args,
                    const std::function<bool()>& ready) {
  args.insert(args.begin(), PANTOPT_EXE);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string err_file = dir + "/.interrupted.stderr";
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    ::setpgid(0, 0);
    const int out = ::open("/dev/null", O_WRONLY);
    const int err = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out < 0 || err < 0 || ::chdir(dir.c_str()) != 0 || ::dup2(out, 1) < 0 || ::dup2(err, 2) < 0)
      ::_exit(127);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  const bool was_ready = wait_until(ready, std::chrono::seconds(60));
  EXPECT_TRUE(was_ready) << "the campaign did not get far enough to be interrupted";
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Jobs named <prefix>-... by squeue state.
std::map<std::string, int> job_states(const std::string& prefix) {
  std::map<std::string, int> states;
  for (const auto& line : split_lines(shell_output("squeue -h -t all -o '%j %T'"))) {
    std::istringstream in(line);
    std::string name, state;
    if (in >> name >> state && name.rfind(prefix + "-", 0) == 0) ++states[state];
  }
  return states;
}

TEST_F(SlurmCluster, InterruptedRunLeavesTheJobsRunningForTheNextRun) {
  CliWorkspace work;
  work.write("truth.py", pipeline_script("time.sleep(1.5)"));
  CampaignText campaign;
  campaign.max_parallel = 2;
  work.write("truth.toml", slurm_campaign(campaign, "sigint"));
  const std::string log = work.file("calls.log");
  const int status = interrupted_run(work.file("."), {"run", "truth.toml"},
                                     [&] { return !read_calls(log).empty(); });
  EXPECT_EQ(status, 130);
  const std::string err = read_text(work.file(".interrupted.stderr"));
  EXPECT_NE(err.find("the Slurm jobs keep running"), std::string::npos) << err;
  const auto states = job_states("sigint");
  EXPECT_EQ(states.count("CANCELLED"), 0u);
  EXPECT_GE(states.count("RUNNING") + states.count("PENDING") + states.count("COMPLETED"), 1u);

  const json result = run_json(work, "truth.toml");
  ASSERT_TRUE(result.is_object());
  EXPECT_TRUE(result.at("verified").get<bool>()) << result.dump(2);
  for (const auto& [name, n] : jobs_named("sigint"))
    EXPECT_EQ(n, 1) << name << " submitted " << n << " times";
}

TEST_F(SlurmCluster, InterruptedRunWithCancelOnExitCancelsItsJobs) {
  CliWorkspace work;
  work.write("truth.py", pipeline_script("time.sleep(30)"));
  CampaignText campaign;
  campaign.max_parallel = 2;
  work.write("truth.toml", slurm_campaign(campaign, "cancelexit"));
  const std::string log = work.file("calls.log");
  const int status = interrupted_run(work.file("."), {"run", "truth.toml", "--cancel-on-exit"},
                                     [&] { return read_calls(log).size() >= 2; });
  EXPECT_EQ(status, 130);
  const std::string err = read_text(work.file(".interrupted.stderr"));
  EXPECT_NE(err.find("cancelled (scancel)"), std::string::npos) << err;
  // Cancelling takes Slurm a moment: every job of the campaign ends CANCELLED.
  const bool all_cancelled = wait_until(
      [&] {
        const auto states = job_states("cancelexit");
        return states.size() == 1 && states.count("CANCELLED") == 1;
      },
      std::chrono::seconds(20));
  EXPECT_TRUE(all_cancelled) << shell_output("squeue -h -t all -o '%j %T'");
  EXPECT_EQ(jobs_named("cancelexit").size(), 6u);

  // The next run submits the cancelled points again instead of storing them failed as CANCELLED.
  work.write("truth.py", pipeline_script("pass"));
  const json result = run_json(work, "truth.toml");
  ASSERT_TRUE(result.is_object());
  EXPECT_TRUE(result.at("verified").get<bool>()) << result.dump(2);
  const ResultsStore store(work.file(campaign.store()));
  EvaluationFilter all;
  all.campaign_id = store.campaign(campaign.name)->id;
  for (const StoredEvaluation& row : store.evaluations(all))
    EXPECT_EQ(row.evaluation.status, EvaluationStatus::ok)
        << row.evaluation.point.describe() << ": " << row.evaluation.message;
  const auto names = jobs_named("cancelexit");
  const std::size_t resubmitted = std::count_if(
      names.begin(), names.end(), [](const auto& entry) { return entry.second == 2; });
  EXPECT_GE(resubmitted, 2u) << "the cancelled points were not submitted again";
}

// One point through an EvaluationLedger on a SlurmExecutor; `meanwhile` runs on this thread while
// the ledger waits for the job. Returns the stored row.
struct OneJob {
  CliWorkspace work;
  std::string prefix;
  SlurmSettings settings;
  std::string hook = "pass";
  int retries = 0;

  Evaluation run(const std::function<void(const std::string& log)>& meanwhile) {
    work.write("truth.py", pipeline_script(hook));
    CommandSettings command;
    command.argv = {"/usr/bin/python3", work.file("truth.py"), "{angle_deg}", "{direction}",
                    work.file("calls.log")};
    command.direction_names = {"down", "up"};
    command.retries = retries;
    const CommandEvaluator evaluator(command);
    settings.poll_interval_s = 0.2;
    settings.job_name_prefix = prefix;
    SlurmExecutor executor(settings, *evaluator.batch_command());
    ResultsStore store(work.file("one.db"));
    const std::int64_t campaign_id = store.ensure_campaign("one", "", "");
    doe::EvaluationLedger ledger(store, campaign_id, evaluator, executor, work.file("runs"),
                                 nullptr);
    const DesignPoint point{0.0, Direction::downstream, 350.0};
    auto result = std::async(std::launch::async, [&] { return ledger.evaluate({point}); });
    if (meanwhile) meanwhile(work.file("calls.log"));
    const auto results = result.get();
    const auto stored = store.find_evaluation(campaign_id, evaluator.fingerprint(), point);
    EXPECT_TRUE(stored.has_value());
    EXPECT_EQ(results.at(0).message, stored ? stored->evaluation.message : "");
    return stored ? stored->evaluation : Evaluation{};
  }
};

TEST_F(SlurmCluster, FailingJobIsStoredFailedWithTheReason) {
  OneJob job;
  job.prefix = "failing";
  job.hook = "sys.stderr.write('mesh generation failed\\n')\nsys.exit(1)";
  const Evaluation e = job.run(nullptr);
  EXPECT_EQ(e.status, EvaluationStatus::failed);
  EXPECT_NE(e.message.find("FAILED"), std::string::npos) << e.message;
  EXPECT_NE(e.message.find("exit code 1:0"), std::string::npos) << e.message;
  EXPECT_NE(e.message.find("mesh generation failed"), std::string::npos) << e.message;
  EXPECT_FALSE(e.job_id.empty());
}

// A pipeline that fails on its first run only (a busy licence server, a node lost...).
const char* const kFailsOnce =
    "marker = log_path + '.failed-once'\n"
    "if not os.path.exists(marker):\n"
    "    open(marker, 'w').close()\n"
    "    sys.stderr.write('licence server busy\\n')\n"
    "    sys.exit(3)";

TEST_F(SlurmCluster, FailedJobIsSubmittedAgainWhileRetriesLast) {
  OneJob job;
  job.prefix = "retried";
  job.retries = 2;
  job.hook = kFailsOnce;
  const Evaluation e = job.run(nullptr);
  EXPECT_EQ(e.status, EvaluationStatus::ok) << e.message;
  EXPECT_NEAR(e.uplift_N.value_or(0.0), truth_down_uplift_N(0.0), 1e-9);
  EXPECT_EQ(jobs_named("retried").begin()->second, 2) << "one resubmission expected";
  // The first attempt's output is kept beside the second's; the store keeps the first job's id.
  const std::filesystem::path run_dir = e.run_dir;
  EXPECT_NE(read_text((run_dir / "stderr.attempt1.txt").string()).find("licence server busy"),
            std::string::npos);
  const auto jobs = split_lines(read_text((run_dir / "slurm-jobs.txt").string()));
  ASSERT_EQ(jobs.size(), 2u);
  EXPECT_EQ(jobs[0], "1 " + e.job_id);
  EXPECT_EQ(jobs[1].rfind("2 ", 0), 0u) << jobs[1];
}

TEST_F(SlurmCluster, FailingJobIsStoredFailedOnceItsAttemptsAreSpent) {
  OneJob job;
  job.prefix = "spent";
  job.retries = 1;
  job.hook = "sys.stderr.write('diverged\\n')\nsys.exit(2)";
  const Evaluation e = job.run(nullptr);
  EXPECT_EQ(e.status, EvaluationStatus::failed);
  EXPECT_NE(e.message.find("diverged (attempt 2 of 2)"), std::string::npos) << e.message;
  EXPECT_EQ(jobs_named("spent").begin()->second, 2);
}

TEST_F(SlurmCluster, CancelledJobIsStoredFailedAsCancelled) {
  OneJob job;
  job.prefix = "cancelled";
  job.hook = "time.sleep(120)";
  const Evaluation e = job.run([&](const std::string& log) {
    ASSERT_TRUE(wait_until([&] { return !read_calls(log).empty(); }, std::chrono::seconds(60)))
        << "the job did not start";
    shell_output("scancel --name=cancelled-a0.000000_downstream_v350");
  });
  EXPECT_EQ(e.status, EvaluationStatus::failed);
  EXPECT_NE(e.message.find("CANCELLED"), std::string::npos) << e.message;
}

// Slurm's time limits have minute granularity and are enforced by a sweep about every 30 s: this
// one takes 60 to 100 s.
TEST_F(SlurmCluster, JobPastItsTimeLimitIsStoredFailedAsTimeout) {
  OneJob job;
  job.prefix = "timeout";
  job.settings.time_limit = "1";
  job.hook = "time.sleep(300)";
  const auto start = std::chrono::steady_clock::now();
  const Evaluation e = job.run(nullptr);
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(e.status, EvaluationStatus::failed);
  EXPECT_NE(e.message.find("TIMEOUT"), std::string::npos) << e.message;
  EXPECT_NE(e.message.find("TimeLimit"), std::string::npos) << e.message;
  EXPECT_GE(elapsed_s, 55.0);
  RecordProperty("elapsed_s", static_cast<int>(elapsed_s));
}

}  // namespace
}  // namespace pantopt::test_support
