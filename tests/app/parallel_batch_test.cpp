// max_parallel = 2: evaluations overlap in time, each refinement step fills one wave (batch
// defaults to max_parallel / 2: one angle, its two directions at once), and the campaign still
// verifies.
#include <gtest/gtest.h>

#include <algorithm>

#include "support/campaign_workspace.hpp"

namespace pantopt::test_support {
namespace {

using nlohmann::json;

TEST(ParallelCampaign, StepsOfOneWaveRunTwoAtATimeAndVerify) {
  CliWorkspace work;
  work.write("truth.py", pipeline_script("time.sleep(0.3)"));
  CampaignText campaign;
  campaign.max_parallel = 2;
  work.write("truth.toml", campaign.text());

  const json result = run_json(work, "truth.toml");
  ASSERT_TRUE(result.is_object());
  EXPECT_TRUE(result.at("verified").get<bool>()) << result.dump(2);
  EXPECT_NEAR(result.at("angle_deg").get<double>(), truth_root_deg(), 0.05);
  const json& iterations = result.at("iterations");
  ASSERT_GE(iterations.size(), 2u) << result.dump(2);
  EXPECT_EQ(iterations[0].at("evaluations").get<int>(), 6);
  EXPECT_EQ(iterations[1].at("evaluations").get<int>() - iterations[0].at("evaluations").get<int>(),
            2);

  // Two pipelines ran at once: some evaluation started before the one before it was done.
  const auto calls = read_calls(work.file(campaign.log));
  int running = 0, most_running = 0;
  for (const auto& call : calls) {
    running += call.event == "start" ? 1 : -1;
    most_running = std::max(most_running, running);
  }
  EXPECT_EQ(most_running, 2);
}

}  // namespace
}  // namespace pantopt::test_support
