// A pipeline that fails on some points (exit status 1, no JSON on stdout, a timeout): the campaign
// goes on without them, verifies the truth's angle and lists every failure with its reason.
#include <gtest/gtest.h>

#include <map>

#include "support/campaign_workspace.hpp"

namespace pantopt::test_support {
namespace {

using nlohmann::json;

// Fails at 17 deg (both directions, exit 1), at 0 deg upstream (prints "hello", exit 0) and at
// 8 deg downstream (sleeps past timeout_s = 1).
const char* const kFailingHook =
    "if angle == 17:\n"
    "    sys.stderr.write('solver diverged\\n')\n"
    "    sys.exit(1)\n"
    "if angle == 0 and direction == 'up':\n"
    "    print('hello')\n"
    "    sys.exit(0)\n"
    "if angle == 8 and direction == 'down':\n"
    "    time.sleep(30)\n";

CampaignText failing_campaign() {
  CampaignText campaign;
  campaign.design_angles_deg = "[-17, -10, 0, 4, 8, 12, 17]";
  campaign.timeout_s = 1.0;
  return campaign;
}

// Expected failures: (angle, direction) -> a part of the reason.
const std::map<PointKey, std::string> kExpectedFailures{
    {{17.0, "downstream"}, "exit code 1: solver diverged"},
    {{17.0, "upstream"}, "exit code 1: solver diverged"},
    {{0.0, "upstream"}, "no JSON object on stdout (last line: 'hello')"},
    {{8.0, "downstream"}, "timed out after 1 s"}};

TEST(FailingPipeline, CampaignVerifiesAndReportsEachFailureWithItsReason) {
  CliWorkspace work;
  work.write("truth.py", pipeline_script(kFailingHook));
  const CampaignText campaign = failing_campaign();
  work.write("truth.toml", campaign.text());

  const json result = run_json(work, "truth.toml");
  ASSERT_TRUE(result.is_object());
  EXPECT_TRUE(result.at("verified").get<bool>()) << result.dump(2);
  EXPECT_NEAR(result.at("angle_deg").get<double>(), truth_root_deg(), 0.05);

  ASSERT_EQ(result.at("failed_count").get<std::size_t>(), kExpectedFailures.size())
      << result.at("failed").dump(2);
  ASSERT_EQ(result.at("failed").size(), kExpectedFailures.size());
  std::map<PointKey, std::string> failed;
  for (const auto& f : result.at("failed")) {
    EXPECT_DOUBLE_EQ(f.at("speed_kmh").get<double>(), 350.0);
    failed[{f.at("angle_deg").get<double>(), f.at("direction").get<std::string>()}] =
        f.at("message").get<std::string>();
  }
  for (const auto& [point, reason] : kExpectedFailures) {
    ASSERT_EQ(failed.count(point), 1u) << point.first << " " << point.second;
    EXPECT_NE(failed.at(point).find(reason), std::string::npos)
        << point.first << " " << point.second << ": " << failed.at(point);
  }

  // The text form lists them too (the rerun reuses every stored result: nothing runs again).
  const std::string calls_before = read_text(work.file(campaign.log));
  const CliResult text = work.run({"run", "truth.toml"});
  EXPECT_EQ(text.exit_status, 0) << text.err;
  EXPECT_EQ(read_text(work.file(campaign.log)), calls_before);
  EXPECT_NE(text.out.find("(4 failed)"), std::string::npos) << text.out;
  for (const auto& [point, reason] : kExpectedFailures) {
    std::ostringstream head;
    head << "failed: angle " << point.first << " deg, " << point.second << ", 350 km/h: ";
    const auto at = text.out.find(head.str());
    ASSERT_NE(at, std::string::npos) << head.str() << "\n" << text.out;
    const std::string line = text.out.substr(at, text.out.find('\n', at) - at);
    EXPECT_NE(line.find(reason), std::string::npos) << line;
  }
}

}  // namespace
}  // namespace pantopt::test_support
