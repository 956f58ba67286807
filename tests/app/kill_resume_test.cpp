// SIGKILL in the middle of a campaign, then `pantopt run` again: the campaign verifies, the store
// holds one row per point and none pending, and no point that had finished is evaluated again.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>

#include "support/campaign_workspace.hpp"

namespace pantopt::test_support {
namespace {

using nlohmann::json;

int count_events(const std::string& log_file, const std::string& event) {
  int n = 0;
  for (const auto& call : read_calls(log_file)) n += call.event == event;
  return n;
}

std::string describe(const PointKey& point) {
  return std::to_string(point.first) + " deg " + point.second;
}

TEST(KilledCampaign, ResumesWithoutRepeatingFinishedPoints) {
  CliWorkspace work;
  work.write("truth.py", pipeline_script("time.sleep(0.3)"));
  CampaignText campaign;
  work.write("truth.toml", campaign.text());
  const std::string log = work.file("calls.log");

  {
    BackgroundPantopt run(work.file("."), {"run", "truth.toml", "--json"});
    // Kill while the 5th evaluation is sleeping: 4 have finished.
    ASSERT_TRUE(wait_until([&] { return count_events(log, "start") >= 5 || !run.running(); },
                           std::chrono::seconds(20)));
    ASSERT_TRUE(run.running()) << "the campaign ended before it could be killed";
    run.kill_group_and_wait();
  }
  // The pipeline runs in a process group of its own: kill the one in flight too.
  std::map<int, int> events_by_pid;
  for (const auto& call : read_calls(log)) ++events_by_pid[call.pid];
  for (const auto& [pid, events] : events_by_pid)
    if (events == 1) ::kill(-pid, SIGKILL);  // started, not done

  const json rows_at_kill = status_rows(work, campaign.store(), campaign.name);
  std::set<PointKey> finished_at_kill, pending_at_kill;
  for (const auto& row : rows_at_kill)
    (row.at("status") == "pending" ? pending_at_kill : finished_at_kill).insert(point_of_row(row));
  EXPECT_GE(finished_at_kill.size(), 3u) << rows_at_kill.dump(2);
  EXPECT_GE(pending_at_kill.size(), 1u) << "the kill should have left the point in flight pending";
  const auto starts_at_kill = starts_by_point(read_calls(log));
  RecordProperty("finished_at_kill", static_cast<int>(finished_at_kill.size()));
  RecordProperty("pending_at_kill", static_cast<int>(pending_at_kill.size()));

  const CliResult rerun = work.run({"run", "truth.toml", "--json"});
  ASSERT_EQ(rerun.exit_status, 0) << rerun.err;
  // The killed run held the store's run lock: the rerun says it took it over, and from whom.
  EXPECT_NE(rerun.err.find("took over the store's run lock from pantopt run, pid "),
            std::string::npos)
      << rerun.err;
  const json result = json::parse(rerun.out);
  ASSERT_TRUE(result.is_object());
  EXPECT_TRUE(result.at("verified").get<bool>()) << result.dump(2);
  EXPECT_NEAR(result.at("angle_deg").get<double>(), truth_root_deg(), 0.05);

  const json rows = status_rows(work, campaign.store(), campaign.name);
  std::set<PointKey> points;
  for (const auto& row : rows) {
    EXPECT_NE(row.at("status"), "pending") << row.dump();
    EXPECT_TRUE(points.insert(point_of_row(row)).second) << "duplicate row " << row.dump();
  }
  EXPECT_EQ(result.at("evaluations").get<std::size_t>(), rows.size());

  const auto starts = starts_by_point(read_calls(log));
  RecordProperty("evaluations", static_cast<int>(rows.size()));
  RecordProperty("pipeline_starts", count_events(log, "start"));
  for (const auto& point : finished_at_kill) {
    const auto found = starts.find(point);
    EXPECT_EQ(found == starts.end() ? 0 : found->second, 1)
        << describe(point) << " finished before the kill, started again after it";
  }
  for (const auto& [point, n] : starts) {
    const bool in_flight = starts_at_kill.count(point) && !finished_at_kill.count(point);
    EXPECT_LE(n, in_flight ? 2 : 1) << describe(point);
  }
}

TEST(ConcurrentCampaign, ASecondRunOnTheSameStoreIsRefusedWhileTheFirstRuns) {
  CliWorkspace work;
  work.write("truth.py", pipeline_script("time.sleep(0.3)"));
  CampaignText campaign;
  work.write("truth.toml", campaign.text());
  const std::string log = work.file("calls.log");
  {
    BackgroundPantopt first(work.file("."), {"run", "truth.toml", "--json"});
    ASSERT_TRUE(wait_until([&] { return count_events(log, "start") >= 1 || !first.running(); },
                           std::chrono::seconds(20)));
    ASSERT_TRUE(first.running());
    const CliResult second = work.run({"run", "truth.toml"});
    EXPECT_EQ(second.exit_status, 1);
    EXPECT_NE(second.err.find("is in use by pantopt run (pid "), std::string::npos) << second.err;
    // The whole campaign (about 10 s here; minutes under the sanitizers), within ctest's
    // 600 s for the test.
    ASSERT_TRUE(wait_until([&] { return !first.running(); }, std::chrono::seconds(450)));
  }
  // The first run went on alone: every point once; a later run reuses them all.
  const auto starts = starts_by_point(read_calls(log));
  for (const auto& [point, count] : starts) EXPECT_EQ(count, 1) << describe(point);
  const CliResult later = work.run({"run", "truth.toml", "--json"});
  ASSERT_EQ(later.exit_status, 0) << later.err;
  EXPECT_EQ(later.err.find("took over"), std::string::npos) << later.err;  // released cleanly
  const json again = json::parse(later.out);
  ASSERT_TRUE(again.is_object());
  EXPECT_TRUE(again.at("verified").get<bool>());
  EXPECT_EQ(starts_by_point(read_calls(log)), starts);
}

TEST(ConcurrentCampaign, ASecondCampaignInTheSameWorkDirIsRefusedWhileTheFirstRuns) {
  CliWorkspace work;
  work.write("truth.py", pipeline_script("time.sleep(0.3)"));
  CampaignText campaign;
  work.write("truth.toml", campaign.text());
  // Another campaign, another store, the first one's run directories (truth.work, its default).
  CampaignText other;
  other.name = "other";
  std::string other_text = other.text();
  const std::string store_line = "store = \"other.db\"\n";
  ASSERT_NE(other_text.find(store_line), std::string::npos);
  other_text.replace(other_text.find(store_line), store_line.size(),
                     store_line + "work_dir = \"truth.work\"\n");
  work.write("other.toml", other_text);
  const std::string log = work.file("calls.log");
  {
    BackgroundPantopt first(work.file("."), {"run", "truth.toml", "--json"});
    ASSERT_TRUE(wait_until([&] { return count_events(log, "start") >= 1 || !first.running(); },
                           std::chrono::seconds(20)));
    ASSERT_TRUE(first.running());
    const CliResult second = work.run({"run", "other.toml"});
    EXPECT_EQ(second.exit_status, 1);
    EXPECT_NE(second.err.find("the work_dir " + work.file("truth.work") +
                              " is in use by pantopt run (pid "),
              std::string::npos)
        << second.err;
    EXPECT_NE(second.err.find("store " + work.file("truth.db")), std::string::npos) << second.err;
    EXPECT_FALSE(std::filesystem::exists(work.file("other.db")));  // refused before the store
    ASSERT_TRUE(wait_until([&] { return !first.running(); }, std::chrono::seconds(450)));
  }
  // The first campaign's evaluations all ran once and none failed.
  for (const auto& [point, count] : starts_by_point(read_calls(log)))
    EXPECT_EQ(count, 1) << describe(point);
  for (const auto& row : status_rows(work, campaign.store(), campaign.name))
    EXPECT_EQ(row.at("status"), "ok") << row.dump();
  // Once it has finished, the work_dir is free again.
  const CliResult later = work.run({"run", "other.toml", "--json"});
  EXPECT_EQ(later.exit_status, 0) << later.err;
}

}  // namespace
}  // namespace pantopt::test_support
