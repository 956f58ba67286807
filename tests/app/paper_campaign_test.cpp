// `pantopt run` on the paper's campaign file with the built-in model: a verified optimum within
// tolerance of the model's own equalisation angle (found here by bisection with `pantopt eval`).
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "support/campaign_workspace.hpp"
#include "support/model_truth.hpp"
#include "support/paper_campaign.hpp"

namespace pantopt::test_support {
namespace {

using nlohmann::json;

TEST(PaperCampaign, VerifiesTheModelsEqualisationAngleInTenEvaluations) {
  CliWorkspace work;
  std::filesystem::copy_file(std::string(PANTOPT_DATA_DIR) + "/campaigns/paper-350.toml",
                             work.file("paper-350.toml"));
  const double truth_deg = model_equalisation_angle_deg(work, 350.0);
  EXPECT_NEAR(truth_deg, 4.75, 0.3);

  const json result = run_json(work, "paper-350.toml");
  ASSERT_TRUE(result.is_object());
  EXPECT_TRUE(result.at("verified").get<bool>()) << result.dump(2);
  EXPECT_LE(result.at("evaluations").get<int>(), 10);
  EXPECT_EQ(result.at("failed_count").get<int>(), 0);
  EXPECT_NEAR(result.at("angle_deg").get<double>(), truth_deg, 0.05);
  for (const char* d : {"downstream", "upstream"}) {
    const double contact_N = result.at("evaluated_contact_N").at(d).get<double>();
    EXPECT_GE(contact_N, 127.0) << d;
    EXPECT_LE(contact_N, 131.0) << d;
  }
  EXPECT_EQ(result.at("campaign"), "paper-350");
  EXPECT_TRUE(std::filesystem::exists(work.file("paper-350.db")))
      << "the store should sit beside the campaign file";
}

// A budget spent on the design alone: the answer is the estimate, where nothing was evaluated.
// It used to carry verification_error_deg 0 and "evaluated mismatch over slope 0.000 deg", which
// read as a perfect verification.
TEST(PaperCampaign, AnUnverifiedAnswerClaimsNoEvaluatedMismatch) {
  CliWorkspace work;
  work.write("short.toml",
             std::regex_replace(paper_campaign("short", "speed_kmh = 350"),
                                std::regex("max_evaluations = 30"), "max_evaluations = 6"));
  const json result = run_json(work, "short.toml");
  ASSERT_TRUE(result.is_object());
  EXPECT_FALSE(result.at("verified").get<bool>());
  EXPECT_EQ(result.at("stop_code"), "budget-spent");
  EXPECT_EQ(result.at("evaluations").get<int>(), 6);
  EXPECT_TRUE(result.at("verification_error_deg").is_null()) << result.dump(2);
  EXPECT_TRUE(result.at("evaluated_uplift_N").is_null());
  EXPECT_DOUBLE_EQ(result.at("angle_deg").get<double>(),
                   result.at("predicted_root_deg").get<double>());

  const CliResult text = work.run({"run", "short.toml"});  // resumed: the same answer
  EXPECT_EQ(text.exit_status, 0) << text.err;
  EXPECT_NE(text.out.find("surrogates' root "), std::string::npos) << text.out;
  EXPECT_EQ(text.out.find("evaluated mismatch over slope"), std::string::npos) << text.out;
}

}  // namespace
}  // namespace pantopt::test_support
