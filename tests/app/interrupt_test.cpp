// Signals to `pantopt run` with the local executor: SIGTERM, SIGINT and SIGHUP end the running
// pipeline's whole process group (a background child too), leave its row pending, print one line
// and exit 128 + signal; the rerun completes. After SIGKILL of pantopt, the rerun ends the pipeline
// it left running before starting the point again, instead of running a copy beside it.
#include <gtest/gtest.h>

#include <signal.h>

#include <sstream>

#include "support/campaign_workspace.hpp"

namespace pantopt::test_support {
namespace {

using nlohmann::json;

// True while `pid` runs (a zombie has ended).
bool alive(int pid) {
  const std::string stat = read_text("/proc/" + std::to_string(pid) + "/stat");
  return !stat.empty() && stat.find(") Z ") == std::string::npos;
}

// Sleeps (with a background child that sleeps too) unless the file `fast` exists beside the log;
// writes "PIPELINE_PID CHILD_PID" to `pids` first.
const char* const kSlowWithChild =
    "d = os.path.dirname(log_path)\n"
    "if not os.path.exists(os.path.join(d, 'fast')):\n"
    "    import subprocess\n"
    "    child = subprocess.Popen(['sleep', '300'])\n"
    "    with open(os.path.join(d, 'pids'), 'a') as f:\n"
    "        f.write('%d %d\\n' % (os.getpid(), child.pid))\n"
    "    time.sleep(300)\n";

void expect_clean_stop(int signal, int expected_exit, const std::string& name) {
  CliWorkspace work;
  work.write("truth.py", pipeline_script(kSlowWithChild));
  CampaignText campaign;
  work.write("truth.toml", campaign.text());
  std::vector<int> pids;
  {
    BackgroundPantopt run(work.file("."), {"run", "truth.toml"});
    ASSERT_TRUE(wait_until([&] { return !read_text(work.file("pids")).empty() || !run.running(); },
                           std::chrono::seconds(30)));
    ASSERT_TRUE(run.running()) << read_text(work.file(".background.stderr"));
    std::istringstream in(read_text(work.file("pids")));
    for (int pid; in >> pid;) pids.push_back(pid);
    ASSERT_EQ(pids.size(), 2u);
    ::kill(run.pid(), signal);  // pantopt alone, as a terminal or a scheduler would
    ASSERT_TRUE(wait_until([&] { return !run.running(); }, std::chrono::seconds(20)))
        << name << " did not stop pantopt run";
    EXPECT_EQ(run.exit_status(), expected_exit) << name;
  }
  const auto err_lines = split_lines(read_text(work.file(".background.stderr")));
  ASSERT_EQ(err_lines.size(), 1u) << read_text(work.file(".background.stderr"));
  EXPECT_NE(err_lines[0].find("pantopt run: interrupted by " + name), std::string::npos)
      << err_lines[0];
  for (int pid : pids) EXPECT_FALSE(alive(pid)) << "pid " << pid << " outlived pantopt run";
  // The point in flight (and the design's points queued behind it) stay pending, none failed.
  const auto calls = read_calls(work.file("calls.log"));
  ASSERT_EQ(calls.size(), 1u);
  const json rows = status_rows(work, campaign.store(), campaign.name);
  bool in_flight_pending = false;
  for (const auto& row : rows) {
    EXPECT_EQ(row.at("status"), "pending") << row.dump();
    in_flight_pending = in_flight_pending || point_of_row(row) == calls.front().point();
  }
  EXPECT_TRUE(in_flight_pending) << rows.dump(2);

  work.write("fast", "");
  const json result = run_json(work, "truth.toml");
  ASSERT_TRUE(result.is_object());
  EXPECT_TRUE(result.at("verified").get<bool>()) << result.dump(2);
  for (const auto& row : status_rows(work, campaign.store(), campaign.name))
    EXPECT_NE(row.at("status"), "pending") << row.dump();
}

TEST(InterruptedCampaign, SigtermEndsThePipelineGroupAndLeavesThePointPending) {
  expect_clean_stop(SIGTERM, 143, "SIGTERM");
}

TEST(InterruptedCampaign, SigintAndSighupStopTheSameWay) {
  expect_clean_stop(SIGINT, 130, "SIGINT");
  expect_clean_stop(SIGHUP, 129, "SIGHUP");
}

TEST(KilledCampaign, RerunEndsThePipelineLeftRunningBeforeStartingThePointAgain) {
  CliWorkspace work;
  // Each start notes every earlier start whose process still runs; the first start sleeps.
  work.write("truth.py",
             pipeline_script("d = os.path.dirname(log_path)\n"
                             "def running(pid):\n"
                             "    try:\n"
                             "        stat = open('/proc/%d/stat' % pid).read()\n"
                             "    except OSError:\n"
                             "        return False\n"
                             "    return stat.rsplit(')', 1)[1].split()[0] not in 'ZX'\n"
                             "for line in open(log_path).read().splitlines():\n"
                             "    f = line.split()\n"
                             "    if f[0] == 'start' and int(f[3]) != os.getpid() and "
                             "running(int(f[3])):\n"
                             "        with open(os.path.join(d, 'overlaps'), 'a') as o:\n"
                             "            o.write(line + '\\n')\n"
                             "if not os.path.exists(os.path.join(d, 'slow.done')):\n"
                             "    open(os.path.join(d, 'slow.done'), 'w').close()\n"
                             "    time.sleep(300)\n"));
  CampaignText campaign;
  work.write("truth.toml", campaign.text());
  const std::string log = work.file("calls.log");
  {
    BackgroundPantopt run(work.file("."), {"run", "truth.toml"});
    ASSERT_TRUE(wait_until([&] { return std::filesystem::exists(work.file("slow.done")); },
                           std::chrono::seconds(30)));
    run.kill_group_and_wait();  // pantopt's group; the pipeline runs in a group of its own
  }
  const auto calls_at_kill = read_calls(log);
  ASSERT_EQ(calls_at_kill.size(), 1u);
  const int orphan = calls_at_kill.front().pid;
  ASSERT_TRUE(alive(orphan)) << "the pipeline should outlive a SIGKILLed pantopt";

  const CliResult rerun = work.run({"run", "truth.toml", "--json"});
  if (alive(orphan)) ::kill(-orphan, SIGKILL);  // do not leave it behind when the test fails
  EXPECT_EQ(rerun.exit_status, 0) << rerun.err;
  EXPECT_EQ(read_text(work.file("overlaps")), "")
      << "the rerun started a point while the killed run's pipeline still ran";
  EXPECT_NE(rerun.err.find("that an earlier pantopt left running"), std::string::npos) << rerun.err;
  const auto starts = starts_by_point(read_calls(log));
  EXPECT_EQ(starts.at(calls_at_kill.front().point()), 2);
  const json result = json::parse(rerun.out, nullptr, false);
  ASSERT_TRUE(result.is_object()) << rerun.out;
  EXPECT_TRUE(result.at("verified").get<bool>());
}

}  // namespace
}  // namespace pantopt::test_support
