// Rerunning a finished campaign evaluates nothing and reports the same angle; a campaign file
// edited to another evaluator or another speed is refused, and the store is left as it was.
#include <gtest/gtest.h>

#include "pantopt/core/results_store.hpp"
#include "support/campaign_workspace.hpp"

namespace pantopt::test_support {
namespace {

using nlohmann::json;

struct StoreSnapshot {
  std::string rows_json;
  std::string spec_hash;
  std::size_t optima = 0;
  bool operator==(const StoreSnapshot& o) const {
    return rows_json == o.rows_json && spec_hash == o.spec_hash && optima == o.optima;
  }
};

StoreSnapshot snapshot(const CliWorkspace& work, const CampaignText& campaign) {
  const ResultsStore store(work.file(campaign.store()));
  return {status_rows(work, campaign.store(), campaign.name).dump(),
          store.campaign(campaign.name).value().spec_hash, store.count_optima()};
}

class FinishedCampaign : public ::testing::Test {
 protected:
  void SetUp() override {
    work_.write("truth.py", pipeline_script(""));
    work_.write("truth.toml", campaign_.text());
    first_ = run_json(work_, "truth.toml");
    ASSERT_TRUE(first_.is_object());
    ASSERT_TRUE(first_.at("verified").get<bool>()) << first_.dump(2);
    ASSERT_NEAR(first_.at("angle_deg").get<double>(), truth_root_deg(), 0.05);
  }

  // Runs the campaign file edited to `edited`: it must be refused with `reason`, store unchanged.
  void expect_refused(const CampaignText& edited, const std::string& reason) {
    const StoreSnapshot before = snapshot(work_, campaign_);
    const std::string calls_before = read_text(work_.file(campaign_.log));
    work_.write("truth.toml", edited.text());
    const CliResult r = work_.run({"run", "truth.toml", "--json"});
    EXPECT_EQ(r.exit_status, 1) << r.out << r.err;
    EXPECT_NE(r.err.find("campaign '" + campaign_.name + "'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(reason), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_TRUE(snapshot(work_, campaign_) == before) << "the refused run changed the store";
    EXPECT_EQ(read_text(work_.file(campaign_.log)), calls_before);
  }

  CliWorkspace work_;
  CampaignText campaign_;
  json first_;
};

TEST_F(FinishedCampaign, RunningAgainEvaluatesNothingAndReportsTheSameAngle) {
  const std::string calls_before = read_text(work_.file(campaign_.log));
  const StoreSnapshot before = snapshot(work_, campaign_);
  const json again = run_json(work_, "truth.toml");
  ASSERT_TRUE(again.is_object());
  EXPECT_EQ(read_text(work_.file(campaign_.log)), calls_before) << "the rerun evaluated points";
  EXPECT_EQ(again.at("angle_deg").get<double>(), first_.at("angle_deg").get<double>());
  EXPECT_TRUE(again.at("verified").get<bool>());
  EXPECT_EQ(again.at("evaluations"), first_.at("evaluations"));
  EXPECT_EQ(status_rows(work_, campaign_.store(), campaign_.name).dump(), before.rows_json);
}

TEST_F(FinishedCampaign, AnotherEvaluatorIsRefused) {
  CampaignText edited = campaign_;
  edited.extra_argv = ", \"--variant\"";
  expect_refused(edited, "another evaluator");
}

TEST_F(FinishedCampaign, AnotherSpeedIsRefused) {
  CampaignText edited = campaign_;
  edited.speed_kmh = "300";
  expect_refused(edited, "speeds");
}

}  // namespace
}  // namespace pantopt::test_support
