// One campaign over several speeds, end to end on the built-in model (whose Reynolds-dependent
// frame drag moves the equal-uplift angle from about 4.85 deg at 250 km/h to 4.66 deg at 400):
// every requested speed verified, fewer evaluations than one campaign per speed, and the answer
// at a speed that was never evaluated (330 km/h) against the model's own equalisation angle there.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/campaign_workspace.hpp"
#include "support/model_truth.hpp"
#include "support/paper_campaign.hpp"

namespace pantopt::test_support {
namespace {

using nlohmann::json;

TEST(SpeedCampaignCli, OneCampaignOverFourSpeedsAnswersAtAnUntestedSpeed) {
  CliWorkspace work;
  // The example campaign file (data/campaigns/paper-speeds.toml), as a user runs it.
  std::filesystem::copy_file(std::string(PANTOPT_DATA_DIR) + "/campaigns/paper-speeds.toml",
                             work.file("speeds.toml"));
  const json run = run_json(work, "speeds.toml");
  ASSERT_TRUE(run.is_object());
  EXPECT_EQ(run.at("campaign"), "paper-speeds");
  const json& answers = run.at("answers");
  ASSERT_EQ(answers.size(), 4u);
  int evaluations = 0;
  for (const json& answer : answers) {
    const double v = answer.at("speed_kmh").get<double>();
    // 250 km/h: the contact force (about 105 N) stays below 110 N at every angle: the
    // least-violating angle is the answer, verified as such.
    EXPECT_EQ(answer.at("stop_code"), v == 250.0 ? "verified-least-violating" : "verified") << v;
    evaluations += answer.at("evaluations").get<int>();
  }
  EXPECT_EQ(run.at("evaluations").get<int>(), evaluations);
  EXPECT_EQ(static_cast<int>(status_rows(work, "paper-speeds.db", "paper-speeds").size()),
            evaluations);

  // The same four speeds as four campaigns: 10 evaluations each (measured), 22 over speeds.
  int separate = 0;
  for (const std::string v : {"250", "300", "350", "400"}) {
    work.write("at-" + v + ".toml", paper_campaign("at-" + v, "speed_kmh = " + v));
    separate += run_json(work, "at-" + v + ".toml").at("evaluations").get<int>();
  }
  EXPECT_LT(evaluations, separate);

  // 330 km/h was never evaluated: the model over (angle, speed) there, measured 0.001 deg off.
  const CliResult at_330 =
      work.run({"optimize", "--store", "paper-speeds.db", "--speed", "330", "--json"});
  ASSERT_EQ(at_330.exit_status, 0) << at_330.err;
  const json answer = json::parse(at_330.out);
  EXPECT_EQ(answer.at("speed_model"), "angle-and-speed");
  EXPECT_FALSE(answer.at("extrapolated").get<bool>());
  EXPECT_NEAR(answer.at("angle_deg").get<double>(), model_equalisation_angle_deg(work, 330.0),
              0.05);
}

}  // namespace
}  // namespace pantopt::test_support
