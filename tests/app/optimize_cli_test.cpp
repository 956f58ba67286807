// pantopt optimize, end to end: the paper's optimum from its table, the three-angle study, and an
// infeasible window reported as an answer.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>

#include "support/pantopt_process.hpp"

namespace pantopt::test_support {
namespace {

using nlohmann::json;

json optimize_json(const CliWorkspace& work, const std::string& store,
                   const std::vector<std::string>& extra) {
  std::vector<std::string> args{"optimize", "--store", store, "--json"};
  args.insert(args.end(), extra.begin(), extra.end());
  const CliResult r = work.run(args);
  EXPECT_EQ(r.exit_status, 0) << r.err;
  return json::parse(r.out);
}

TEST(OptimizeCli, PaperTableGivesThePublishedAngleWithTheDocumentedKeys) {
  CliWorkspace work;
  ASSERT_EQ(work.import_paper("study.db").exit_status, 0);
  const json result = optimize_json(work, "study.db", {"--model", "kriging"});

  const std::set<std::string> documented{
      "angle_deg",           "uplift_N",    "uplift_sd_N",   "contact_N",     "window_N",
      "window_extrapolated", "feasible",    "status",        "model",         "speed_kmh",
      "static_uplift_N",     "mismatch_N",  "mismatch_sd_N", "root_sd_deg",   "active_constraints",
      "broken_limits",       "violation_N", "window",        "static_uplift", "format_version"};
  std::set<std::string> keys;
  for (const auto& [key, value] : result.items()) keys.insert(key);
  EXPECT_EQ(keys, documented);
  for (const char* per_direction : {"uplift_N", "uplift_sd_N", "contact_N"}) {
    EXPECT_EQ(result.at(per_direction).size(), 2u) << per_direction;
    EXPECT_TRUE(result.at(per_direction).at("downstream").is_number()) << per_direction;
    EXPECT_TRUE(result.at(per_direction).at("upstream").is_number()) << per_direction;
  }
  ASSERT_TRUE(result.at("window_N").is_array());
  ASSERT_EQ(result.at("window_N").size(), 2u);
  EXPECT_DOUBLE_EQ(result["window_N"][0].get<double>(), 110.0);
  EXPECT_DOUBLE_EQ(result["window_N"][1].get<double>(), 180.0);
  // The window and static uplift in force, with their kinds.
  EXPECT_EQ(result.at("window"), (json{{"kind", "fixed"},
                                       {"describe", "fixed 110-180 N"},
                                       {"min_N", 110.0},
                                       {"max_N", 180.0},
                                       {"extrapolated", false}}));
  EXPECT_EQ(result.at("static_uplift"),
            (json{{"kind", "constant"}, {"describe", "80 N"}, {"extrapolated", false}}));

  const double angle = result.at("angle_deg").get<double>();
  EXPECT_GE(angle, 4.70);
  EXPECT_LE(angle, 4.85);
  for (const char* d : {"downstream", "upstream"}) {
    const double contact = result["contact_N"][d].get<double>();
    EXPECT_GE(contact, 127.0) << d;
    EXPECT_LE(contact, 131.0) << d;
  }
  EXPECT_TRUE(result.at("feasible").get<bool>());
  EXPECT_EQ(result.at("model"), "kriging");
  EXPECT_DOUBLE_EQ(result.at("speed_kmh").get<double>(), 350.0);
  EXPECT_TRUE(result.at("broken_limits").empty());
}

TEST(OptimizeCli, ThreeAnglesLinearGivesTheInterpolatedCrossing) {
  CliWorkspace work;
  work.write("three.csv", paper_rows_at({"-17", "0", "17"}));
  ASSERT_EQ(work.run({"import", "--store", "three.db", "three.csv"}).exit_status, 0);
  const json result = optimize_json(work, "three.db", {"--model", "linear"});
  EXPECT_NEAR(result.at("angle_deg").get<double>(), 6.79, 0.02);
  EXPECT_TRUE(result.at("feasible").get<bool>());
}

TEST(OptimizeCli, ThreeAnglesKrigingIsLessCertainThanTheFullTable) {
  CliWorkspace work;
  work.write("three.csv", paper_rows_at({"-17", "0", "17"}));
  ASSERT_EQ(work.run({"import", "--store", "three.db", "three.csv"}).exit_status, 0);
  ASSERT_EQ(work.import_paper("full.db").exit_status, 0);
  const json three = optimize_json(work, "three.db", {"--model", "kriging"});
  const json full = optimize_json(work, "full.db", {"--model", "kriging"});

  const double angle = three.at("angle_deg").get<double>();
  EXPECT_GE(angle, 4.0);
  EXPECT_LE(angle, 8.0);
  for (const char* d : {"downstream", "upstream"})
    EXPECT_GT(three["uplift_sd_N"][d].get<double>(), full["uplift_sd_N"][d].get<double>()) << d;
}

TEST(OptimizeCli, NarrowWindowIsReportedInfeasibleWithExitStatusZero) {
  CliWorkspace work;
  ASSERT_EQ(work.import_paper("study.db").exit_status, 0);
  const json result = optimize_json(work, "study.db", {"--window", "110:120"});
  EXPECT_FALSE(result.at("feasible").get<bool>());
  EXPECT_FALSE(result.at("broken_limits").empty());
  EXPECT_GT(result.at("violation_N").get<double>(), 0.0);

  const CliResult text = work.run({"optimize", "--store", "study.db", "--window", "110:120"});
  EXPECT_EQ(text.exit_status, 0) << text.err;
  const auto lines = split_lines(text.out);
  ASSERT_FALSE(lines.empty());
  EXPECT_NE(lines.front().find("INFEASIBLE"), std::string::npos) << text.out;
  EXPECT_EQ(text.out.find("optimal"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("  window 110.00 - 120.00 N\n"), std::string::npos) << text.out;
  // Each broken limit as numbers, its sentence in the text output.
  for (const auto& broken : result.at("broken_limits")) {
    EXPECT_EQ(broken.at("limit"), "max") << broken;  // both contacts are above 120 N
    EXPECT_DOUBLE_EQ(broken.at("limit_N").get<double>(), 120.0) << broken;
    EXPECT_NEAR(broken.at("by_N").get<double>(),
                broken.at("contact_N").get<double>() - broken.at("limit_N").get<double>(), 1e-9);
    const std::string d = broken.at("direction").get<std::string>();
    EXPECT_NEAR(broken.at("contact_N").get<double>(), result.at("contact_N").at(d).get<double>(),
                1e-9)
        << broken;
    EXPECT_NE(text.out.find("broken: " + broken.at("message").get<std::string>()),
              std::string::npos)
        << text.out;
  }
}

}  // namespace
}  // namespace pantopt::test_support
