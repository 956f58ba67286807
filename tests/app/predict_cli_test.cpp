// pantopt predict on the store of the paper campaign (the built-in model: noise-free): at the
// evaluated angles the surrogates' mean is the stored uplift and their sd is near zero; between
// evaluated angles the sd is larger. --csv gives the same numbers as --json. (The campaign's store
// is also exported and re-imported: the round trip of a real campaign's rows.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "support/campaign_workspace.hpp"

namespace pantopt::test_support {
namespace {

using nlohmann::json;

std::string join(const std::vector<double>& values) {
  std::ostringstream text;
  text.precision(17);
  for (std::size_t i = 0; i < values.size(); ++i) text << (i ? "," : "") << values[i];
  return text.str();
}

TEST(PredictCli, MeanIsTheStoredUpliftAtEvaluatedAnglesAndSdGrowsBetweenThem) {
  CliWorkspace work;
  std::filesystem::copy_file(std::string(PANTOPT_DATA_DIR) + "/campaigns/paper-350.toml",
                             work.file("paper-350.toml"));
  ASSERT_EQ(work.run({"run", "paper-350.toml", "--quiet"}).exit_status, 0);

  // A campaign's own store (component loads, extra outputs, times, run directories) survives
  // export -> import -> export byte for byte.
  const CliResult exported = work.run({"export", "--store", "paper-350.db", "--out", "a.csv"});
  ASSERT_EQ(exported.exit_status, 0) << exported.err;
  ASSERT_EQ(work.run({"import", "--store", "copy.db", "a.csv"}).exit_status, 0);
  const CliResult again = work.run({"export", "--store", "copy.db"});
  ASSERT_EQ(again.exit_status, 0) << again.err;
  EXPECT_EQ(again.out, read_text(work.file("a.csv")));
  EXPECT_NE(again.out.find("components_json"), std::string::npos);

  // The stored uplifts per direction and angle.
  std::map<std::string, std::map<double, double>> stored;
  for (const json& row : status_rows(work, "paper-350.db", "paper-350"))
    if (row.at("status") == "ok" && !row.at("angle_deg").is_null())
      stored[row.at("direction")][row.at("angle_deg").get<double>()] =
          row.at("uplift_N").get<double>();
  ASSERT_GE(stored["downstream"].size(), 3u);
  std::vector<double> evaluated;
  for (const auto& [angle, uplift] : stored["downstream"]) evaluated.push_back(angle);
  // Between neighbours of the widest gap: the point farthest from the data.
  double gap_mid = 0.0, widest = 0.0;
  for (std::size_t i = 1; i < evaluated.size(); ++i)
    if (evaluated[i] - evaluated[i - 1] > widest) {
      widest = evaluated[i] - evaluated[i - 1];
      gap_mid = 0.5 * (evaluated[i] + evaluated[i - 1]);
    }
  ASSERT_GT(widest, 1.0);
  std::vector<double> grid = evaluated;
  grid.push_back(gap_mid);

  const CliResult r =
      work.run({"predict", "--store", "paper-350.db", "--angles", join(grid), "--json"});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const json document = json::parse(r.out);
  EXPECT_EQ(document.at("format_version"), 1);
  EXPECT_EQ(document.at("speed_kmh").get<double>(), 350.0);
  EXPECT_EQ(document.at("angles_deg").size(), grid.size());
  for (const std::string direction : {"downstream", "upstream"}) {
    const json& mean = document.at(direction).at("mean_N");
    const json& sd = document.at(direction).at("sd_N");
    ASSERT_EQ(mean.size(), grid.size());
    double largest_sd_at_data = 0.0;
    for (std::size_t i = 0; i < evaluated.size(); ++i) {
      const auto found = stored[direction].find(evaluated[i]);
      if (found == stored[direction].end()) continue;  // evaluated in the other direction only
      EXPECT_NEAR(mean[i].get<double>(), found->second, 1e-3)
          << direction << " at " << evaluated[i] << " deg";
      largest_sd_at_data = std::max(largest_sd_at_data, sd[i].get<double>());
    }
    EXPECT_LT(largest_sd_at_data, 1e-2) << direction;
    const double sd_between = sd[grid.size() - 1].get<double>();
    EXPECT_GT(sd_between, 10.0 * largest_sd_at_data) << direction << " at " << gap_mid;
    EXPECT_GT(sd_between, 1e-3) << direction << " at " << gap_mid;
  }

  // --csv: one row per angle, the same numbers to the last digit.
  const CliResult csv =
      work.run({"predict", "--store", "paper-350.db", "--angles", join(grid), "--csv"});
  ASSERT_EQ(csv.exit_status, 0) << csv.err;
  const auto lines = split_lines(csv.out);
  ASSERT_EQ(lines.size(), grid.size() + 1);
  EXPECT_EQ(lines[0],
            "angle_deg,speed_kmh,downstream_mean_N,downstream_sd_N,upstream_mean_N,upstream_sd_N");
  std::istringstream first(lines[1]);
  std::vector<double> cells;
  for (std::string cell; std::getline(first, cell, ',');) cells.push_back(std::stod(cell));
  ASSERT_EQ(cells.size(), 6u);
  EXPECT_EQ(cells[0], grid[0]);
  EXPECT_EQ(cells[2], document.at("downstream").at("mean_N")[0].get<double>());
  EXPECT_EQ(cells[5], document.at("upstream").at("sd_N")[0].get<double>());
}

TEST(PredictCli, AGridRangeCoversTheBoundsAndBadAnglesAreArgumentErrors) {
  CliWorkspace work;
  ASSERT_EQ(work.import_paper("s.db").exit_status, 0);
  const CliResult r = work.run({"predict", "--store", "s.db", "--angles", "-17:17:0.5", "--json"});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const json angles = json::parse(r.out).at("angles_deg");
  ASSERT_EQ(angles.size(), 69u);
  EXPECT_EQ(angles.front().get<double>(), -17.0);
  EXPECT_EQ(angles.back().get<double>(), 17.0);
  const CliResult defaults = work.run({"predict", "--store", "s.db", "--json"});
  ASSERT_EQ(defaults.exit_status, 0) << defaults.err;
  EXPECT_EQ(json::parse(defaults.out).at("angles_deg"), angles) << "the bounds, 0.5 deg apart";
  const CliResult text = work.run({"predict", "--store", "s.db", "--angles", "0,4.75"});
  ASSERT_EQ(text.exit_status, 0) << text.err;
  EXPECT_EQ(split_lines(text.out).size(), 4u) << text.out;

  // A step far beyond the range: MIN alone, not MAX (MAX is on the grid when it is reached).
  for (const std::string wide : {"0:0.001:1e7", "-1:4:1e12"}) {
    const CliResult one = work.run({"predict", "--store", "s.db", "--angles", wide, "--json"});
    ASSERT_EQ(one.exit_status, 0) << wide << ": " << one.err;
    EXPECT_EQ(json::parse(one.out).at("angles_deg"), json::parse(wide[0] == '0' ? "[0]" : "[-1]"))
        << wide;
  }
  const CliResult tenths =
      work.run({"predict", "--store", "s.db", "--angles", "0:0.3:0.1", "--json"});
  ASSERT_EQ(tenths.exit_status, 0) << tenths.err;
  const json tenth_angles = json::parse(tenths.out).at("angles_deg");
  ASSERT_EQ(tenth_angles.size(), 4u);
  EXPECT_EQ(tenth_angles.back().get<double>(), 0.3) << "0.30000000000000004: rounding only";

  const CliResult bad = work.run({"predict", "--store", "s.db", "--angles", "5:-5:1"});
  EXPECT_EQ(bad.exit_status, 2);  // a usage error
  EXPECT_NE(bad.err.find("--angles: '5:-5:1': MAX must be >= MIN"), std::string::npos) << bad.err;
  // Beyond +-90 deg (the surrogates' means were -nan there): refused like optimize's --angles.
  for (const std::string text : {"1e308", "-1e308:1e308:1e300", "0,90.5"}) {
    const CliResult far = work.run({"predict", "--store", "s.db", "--angles", text});
    EXPECT_EQ(far.exit_status, 2) << text;
    EXPECT_NE(far.err.find("--angles: '" + text + "'"), std::string::npos) << far.err;
    EXPECT_TRUE(far.out.empty()) << far.out;
  }
  EXPECT_EQ(work.run({"predict", "--store", "s.db", "--csv", "--json"}).exit_status, 2);
}

}  // namespace
}  // namespace pantopt::test_support
