// `pantopt run --log-format json`: one JSON object per progress event on the progress stream
// (stderr with --json), in the order the campaign made them, beside the usual final result.
#include <gtest/gtest.h>

#include <filesystem>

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
