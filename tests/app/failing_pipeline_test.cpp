// A pipeline that fails on some points (exit status 1, no JSON on stdout, a timeout): the campaign
// goes on without them, verifies the truth's angle and lists every failure with its reason.
#include <gtest/gtest.h>

#include <filesystem>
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

// Fails at every angle outside the design while a file "broken" sits beside the campaign.
const char* const kBrokenAfterTheDesignHook =
    "if os.path.exists(os.path.join(os.path.dirname(log_path), 'broken')) and \\\n"
    "        angle not in (-17.0, 0.0, 17.0):\n"
    "    sys.stderr.write('mesh failed\\n')\n"
    "    sys.exit(1)\n";

TEST(FailingPipeline, APipelineThatKeepsFailingStopsTheCampaignAndRetryFailedResumesIt) {
  CliWorkspace work;
  work.write("truth.py", pipeline_script(kBrokenAfterTheDesignHook));
  work.write("broken", "");
  CampaignText campaign;
  work.write("truth.toml", campaign.text());

  // The design's 6 succeed, then every pair fails: after 3 failed pairs 6 of the latest 8
  // evaluations failed, more than half: stop, exit 1, not the whole budget of 30.
  const CliResult stopped = work.run({"run", "truth.toml", "--json"});
  EXPECT_EQ(stopped.exit_status, 1) << stopped.err;
  const json first = json::parse(stopped.out);
  EXPECT_EQ(first.at("stop_code"), "too-many-failures");
  EXPECT_NE(first.at("stop_reason")
                .get<std::string>()
                .find("(6 of the latest 8 failed, more than max_failure_fraction 0.5; the last at "
                      "angle "),
            std::string::npos)
      << first.at("stop_reason");
  EXPECT_EQ(first.at("evaluations").get<int>(), 12);
  EXPECT_NE(first.at("stop_reason").get<std::string>().find("--retry-failed"), std::string::npos);

  // Fixed, but run again as it was: the failed rows are reused and it stops at once.
  std::filesystem::remove(work.file("broken"));
  const auto starts_before = read_calls(work.file("calls.log")).size();
  const CliResult again = work.run({"run", "truth.toml", "--json"});
  EXPECT_EQ(again.exit_status, 1);
  EXPECT_EQ(read_calls(work.file("calls.log")).size(), starts_before);

  // --retry-failed evaluates the 6 failed points again and goes on to a verified answer.
  const CliResult retried = work.run({"run", "truth.toml", "--json", "--retry-failed"});
  ASSERT_EQ(retried.exit_status, 0) << retried.err;
  const json answer = json::parse(retried.out);
  EXPECT_TRUE(answer.at("verified").get<bool>()) << answer.dump(2);
  EXPECT_NEAR(answer.at("angle_deg").get<double>(), truth_root_deg(), 0.05);
  EXPECT_TRUE(answer.at("failed").empty()) << answer.at("failed").dump(2);
}

TEST(FailingPipeline, ADesignThatFailsEverywhereStopsOnFailuresNotOnTheFit) {
  CliWorkspace work;
  work.write("truth.py", pipeline_script("sys.stderr.write('no licence\\n')\nsys.exit(1)"));
  CampaignText campaign;  // 3 design angles: 6 evaluations, fewer than the window of 8
  work.write("truth.toml", campaign.text());
  const CliResult stopped = work.run({"run", "truth.toml", "--json"});
  EXPECT_EQ(stopped.exit_status, 1) << stopped.err;
  const json result = json::parse(stopped.out);
  EXPECT_EQ(result.at("stop_code"), "too-many-failures") << result.dump(2);
  EXPECT_NE(result.at("stop_reason").get<std::string>().find("(6 of the latest 6 failed"),
            std::string::npos)
      << result.at("stop_reason");
  EXPECT_NE(result.at("stop_reason").get<std::string>().find("no licence"), std::string::npos);
  EXPECT_EQ(result.at("evaluations").get<int>(), 6);
}

// A solver's stderr need not be UTF-8 (a locale's bytes, a binary dump): the reason keeps each bad
// byte as \xNN, and every JSON output (the run's, its progress lines, status, export) stays valid.
TEST(FailingPipeline, AReasonThatIsNotUtf8IsStoredEscapedAndEveryJsonOutputStaysValid) {
  CliWorkspace work;
  work.write("truth.py", pipeline_script("if angle == 17:\n"
                                         "    sys.stderr.buffer.write(b'\\xff\\xfe diverged\\n')\n"
                                         "    sys.exit(1)\n"));
  CampaignText campaign;
  campaign.design_angles_deg = "[-17, -8, 0, 8, 17]";
  work.write("truth.toml", campaign.text());
  const CliResult run = work.run({"run", "truth.toml", "--json", "--log-format", "json"});
  ASSERT_EQ(run.exit_status, 0) << run.err;
  const json result = json::parse(run.out);
  EXPECT_TRUE(result.at("verified").get<bool>()) << result.dump(2);
  ASSERT_EQ(result.at("failed").size(), 2u) << result.at("failed").dump(2);
  for (const auto& f : result.at("failed"))
    EXPECT_EQ(f.at("message"), "exit code 1: \\xff\\xfe diverged") << f.dump();
  std::istringstream progress(run.err);
  std::size_t lines = 0;
  for (std::string line; std::getline(progress, line); ++lines)
    EXPECT_TRUE(json::accept(line)) << line;
  EXPECT_GT(lines, 6u);

  const CliResult status = work.run({"status", "--store", campaign.store(), "--json"});
  ASSERT_EQ(status.exit_status, 0) << status.err;
  EXPECT_NE(json::parse(status.out).dump().find("\\\\xff\\\\xfe diverged"), std::string::npos)
      << status.out;
  const CliResult exported =
      work.run({"export", "--store", campaign.store(), "--format", "json", "--out", "all.json"});
  ASSERT_EQ(exported.exit_status, 0) << exported.err;
  EXPECT_TRUE(json::accept(read_text(work.file("all.json"))));
}

}  // namespace
}  // namespace pantopt::test_support
