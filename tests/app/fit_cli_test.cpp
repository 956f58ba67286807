// pantopt fit --json, end to end: one summary per direction with its leave-one-out statistics.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "support/pantopt_process.hpp"

namespace pantopt::test_support {
namespace {

using nlohmann::json;

// Distinct baffle angles per direction in the paper's table (the no-baffle rows are not fitted).
std::size_t baffle_angles(const std::string& direction) {
  std::set<std::string> angles;
  for (const auto& line : split_lines(read_text(paper_table()))) {
    if (line.rfind(direction + ",", 0) != 0) continue;
    const auto angle = line.substr(direction.size() + 1,
                                   line.find(',', direction.size() + 1) - direction.size() - 1);
    if (!angle.empty()) angles.insert(angle);
  }
  return angles.size();
}

// The uplifts of the baffle rows of one direction in the paper's table.
std::vector<double> baffle_uplifts(const std::string& direction) {
  std::vector<double> uplifts;
  for (const auto& line : split_lines(read_text(paper_table()))) {
    if (line.rfind(direction + ",", 0) != 0) continue;
    std::vector<std::string> cells;
    std::size_t begin = 0;
    for (std::size_t comma; (comma = line.find(',', begin)) != std::string::npos; begin = comma + 1)
      cells.push_back(line.substr(begin, comma - begin));
    cells.push_back(line.substr(begin));
    if (!cells[1].empty()) uplifts.push_back(std::stod(cells[3]));  // angle_deg, uplift_N
  }
  return uplifts;
}

TEST(FitCli, JsonHasLeaveOneOutStatisticsForBothDirections) {
  CliWorkspace work;
  ASSERT_EQ(work.import_paper("study.db").exit_status, 0);
  for (const std::string model : {"kriging", "linear"}) {
    SCOPED_TRACE(model);
    const CliResult r = work.run({"fit", "--store", "study.db", "--model", model, "--json"});
    ASSERT_EQ(r.exit_status, 0) << r.err;
    const json document = json::parse(r.out);
    EXPECT_EQ(document.at("model"), model);
    for (const std::string d : {"downstream", "upstream"}) {
      SCOPED_TRACE(d);
      const json& summary = document.at(d);
      const std::size_t samples = baffle_angles(d);
      ASSERT_EQ(samples, 4u);  // -17, 0, 4.75, 17 deg
      EXPECT_EQ(summary.at("samples").get<std::size_t>(), samples);
      const double rmse = summary.at("loo_rmse").get<double>();
      EXPECT_TRUE(std::isfinite(rmse) && rmse > 0.0) << rmse;
      // Q2 = 1 - PRESS / sum (y - mean)^2, PRESS = n LOO RMSE^2.
      const std::vector<double> y = baffle_uplifts(d);
      ASSERT_EQ(y.size(), samples);
      double mean = 0.0, total = 0.0;
      for (double v : y) mean += v / static_cast<double>(y.size());
      for (double v : y) total += (v - mean) * (v - mean);
      EXPECT_NEAR(summary.at("q2").get<double>(),
                  1.0 - static_cast<double>(samples) * rmse * rmse / total, 1e-9);
      const json& residuals = summary.at("standardized_loo_residuals");
      ASSERT_EQ(residuals.size(), samples);
      for (const auto& residual : residuals) EXPECT_TRUE(std::isfinite(residual.get<double>()));
    }
  }
}

TEST(FitCli, TextSummaryNamesBothDirections) {
  CliWorkspace work;
  ASSERT_EQ(work.import_paper("study.db").exit_status, 0);
  const CliResult r = work.run({"fit", "--store", "study.db"});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_EQ(r.out.find("downstream: "), 0u) << r.out;
  EXPECT_NE(r.out.find("\nupstream: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("LOO RMSE"), std::string::npos) << r.out;
}

// The same values as CampaignSpecSurrogate.NuggetValuesFollowTheSurrogateRule: one rule
// (surrogate::validate) for the command line and campaign files; 0 is a fixed nugget of zero.
TEST(FitCli, NuggetValuesFollowTheSurrogateRule) {
  CliWorkspace work;
  ASSERT_EQ(work.import_paper("study.db").exit_status, 0);
  for (const std::string value : {"0", "0.0", "1e-6", "2.5"}) {
    SCOPED_TRACE(value);
    const CliResult r = work.run(
        {"fit", "--store", "study.db", "--kernel", "gaussian", "--nugget", value, "--json"});
    ASSERT_EQ(r.exit_status, 0) << r.err;
    EXPECT_EQ(json::parse(r.out).at("downstream").at("model"),
              "kriging(gaussian, constant trend, fixed nugget)");
  }
  for (const std::string value : {"-1", "-1e-9", "inf", "nan", "1e-6x"}) {
    SCOPED_TRACE(value);
    const CliResult r = work.run({"fit", "--store", "study.db", "--nugget=" + value});
    EXPECT_EQ(r.exit_status, 2) << r.err;  // a usage error, as every other bad option
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_NE(r.err.find("--nugget: "), std::string::npos) << r.err;
  }
  const CliResult negative = work.run({"fit", "--store", "study.db", "--nugget=-1"});
  EXPECT_NE(negative.err.find("the fixed nugget must be a finite number >= 0, got -1"),
            std::string::npos)
      << negative.err;
}

}  // namespace
}  // namespace pantopt::test_support
