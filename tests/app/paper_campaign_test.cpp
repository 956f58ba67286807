// `pantopt run` on the paper's campaign file with the built-in model: a verified optimum within
// tolerance of the model's own equalisation angle (found here by bisection with `pantopt eval`).
#include <gtest/gtest.h>

#include <filesystem>

#include "support/campaign_workspace.hpp"

namespace pantopt::test_support {
namespace {

using nlohmann::json;

double model_uplift_N(const CliWorkspace& work, double angle_deg, const std::string& direction) {
  const CliResult r = work.run({"eval", "--angle", std::to_string(angle_deg), "--direction",
                                direction, "--speed", "350", "--json"});
  EXPECT_EQ(r.exit_status, 0) << r.err;
  return json::parse(r.out).at("uplift_N").get<double>();
}

// The built-in model's equal-uplift angle at 350 km/h: bisection on U_down - U_up over [0, 17].
double model_equalisation_angle_deg(const CliWorkspace& work) {
  auto mismatch_N = [&](double a) {
    return model_uplift_N(work, a, "downstream") - model_uplift_N(work, a, "upstream");
  };
  double lo = 0.0, hi = 17.0;
  const double at_lo = mismatch_N(lo);
  EXPECT_LT(at_lo * mismatch_N(hi), 0.0) << "no sign change of the mismatch over [0, 17] deg";
  while (hi - lo > 1e-4) {
    const double mid = 0.5 * (lo + hi);
    ((mismatch_N(mid) < 0.0) == (at_lo < 0.0) ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(PaperCampaign, VerifiesTheModelsEqualisationAngleInTenEvaluations) {
  CliWorkspace work;
  std::filesystem::copy_file(std::string(PANTOPT_DATA_DIR) + "/campaigns/paper-350.toml",
                             work.file("paper-350.toml"));
  const double truth_deg = model_equalisation_angle_deg(work);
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

}  // namespace
}  // namespace pantopt::test_support
