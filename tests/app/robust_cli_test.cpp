// pantopt optimize / sweep --robust K: mean contact +/- K predictive sd held inside the window, on
// a study from the paper's table at 350 km/h.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/pantopt_process.hpp"

namespace pantopt::test_support {
namespace {

using nlohmann::json;

json run_json_command(const CliWorkspace& work, std::vector<std::string> args) {
  args.push_back("--json");
  const CliResult r = work.run(args);
  EXPECT_EQ(r.exit_status, 0) << r.err;
  if (r.exit_status != 0) return nullptr;
  return json::parse(r.out);
}

// The paper's table at -17, 0 and 17 deg, and downstream also at 4.75 deg: near the crossing
// (about 5 deg, contact 131 N) the downstream sd is ~0.1 N, the upstream one ~7 N. In a 110-144 N
// window the mean answer is the crossing, whose upstream contact + 2 sd (about 145 N) breaks
// 144 N; K = 2 moves the answer to larger angles, where the upstream contact falls, onto that
// limit.
void import_study(const CliWorkspace& work) {
  std::string table = paper_rows_at({"-17", "0", "17"});
  for (const auto& line : split_lines(paper_rows_at({"4.75"})))
    if (line.rfind("downstream,4.75,", 0) == 0) table += line + "\n";
  work.write("four.csv", table);
  const CliResult r = work.run({"import", "--store", "study.db", "four.csv"});
  ASSERT_EQ(r.exit_status, 0) << r.err;
}

TEST(RobustCli, OptimizeHoldsContactPlusTwoSdInsideTheWindow) {
  CliWorkspace work;
  ASSERT_NO_FATAL_FAILURE(import_study(work));
  const std::vector<std::string> base{"optimize", "--store", "study.db", "--window", "110:144"};
  const json mean = run_json_command(work, base);
  ASSERT_TRUE(mean.is_object());
  EXPECT_FALSE(mean.contains("robust_k"));  // K = 0: today's keys
  EXPECT_TRUE(mean.at("active_constraints").empty()) << mean.dump(2);

  std::vector<std::string> robust_args = base;
  robust_args.insert(robust_args.end(), {"--robust", "2"});
  const json robust = run_json_command(work, robust_args);
  ASSERT_TRUE(robust.is_object());
  EXPECT_DOUBLE_EQ(robust.at("robust_k").get<double>(), 2.0);
  EXPECT_TRUE(robust.at("feasible").get<bool>()) << robust.dump(2);
  bool on_a_robust_limit = false;
  for (const char* d : {"downstream", "upstream"}) {
    const double contact = robust.at("contact_N").at(d).get<double>();
    const double sd = robust.at("uplift_sd_N").at(d).get<double>();
    EXPECT_GT(sd, 0.0) << d;
    EXPECT_GE(contact - 2.0 * sd, 110.0 - 1e-6) << d;
    EXPECT_LE(contact + 2.0 * sd, 144.0 + 1e-6) << d;
    // The mean answer's contact + 2 sd breaks 144 N: the robust window is the one that binds.
    const double mean_contact = mean.at("contact_N").at(d).get<double>();
    const double mean_sd = mean.at("uplift_sd_N").at(d).get<double>();
    on_a_robust_limit = on_a_robust_limit || mean_contact + 2.0 * mean_sd > 144.0 + 0.1;
  }
  EXPECT_TRUE(on_a_robust_limit) << mean.dump(2);
  ASSERT_FALSE(robust.at("active_constraints").empty()) << robust.dump(2);
  EXPECT_EQ(robust.at("active_constraints"),
            json::array({"upstream contact + 2 sd <= 144 N (robust K=2)"}));
  EXPECT_GT(robust.at("angle_deg").get<double>(), mean.at("angle_deg").get<double>() + 0.1);

  // The text says it too.
  std::vector<std::string> text_args = robust_args;
  const CliResult text = work.run(text_args);
  ASSERT_EQ(text.exit_status, 0) << text.err;
  EXPECT_NE(text.out.find("active: upstream contact + 2 sd <= 144 N (robust K=2)"),
            std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("angles -17..17 deg, robust K=2: contact +/- 2 sd in the window"),
            std::string::npos)
      << text.out;

  // sweep at the stored speed gives the same robust answer.
  const json sweep = run_json_command(work, {"sweep", "--store", "study.db", "--speeds", "350",
                                             "--window", "110:144", "--robust", "2"});
  ASSERT_TRUE(sweep.is_object());
  EXPECT_NE(sweep.at("problem").get<std::string>().find("robust K=2"), std::string::npos)
      << sweep.at("problem");
  ASSERT_EQ(sweep.at("answers").size(), 1u);
  const json& at_350 = sweep.at("answers")[0];
  EXPECT_DOUBLE_EQ(at_350.at("robust_k").get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(at_350.at("angle_deg").get<double>(), robust.at("angle_deg").get<double>());
  // Its band is the robust one: every angle in it holds contact +/- 2 sd inside, so the answer
  // on the limit is one of its edges.
  ASSERT_TRUE(at_350.at("band_deg").is_array()) << at_350.dump(2);
  const double angle = at_350.at("angle_deg").get<double>();
  const double lo = at_350.at("band_deg")[0].get<double>(), hi = at_350.at("band_deg")[1];
  EXPECT_LT(std::min(std::abs(angle - lo), std::abs(angle - hi)), 1e-6) << at_350.dump(2);
}

// K from 0 to 10: a larger K (1e200 ended in a non-finite prediction) is refused as well.
TEST(RobustCli, NegativeOrNonNumericKIsRefusedNamingTheValue) {
  CliWorkspace work;
  ASSERT_NO_FATAL_FAILURE(import_study(work));
  for (const std::string& k : {std::string("-1"), std::string("nan"), std::string("two"),
                               std::string("10.5"), std::string("1e200")}) {
    for (const char* command : {"optimize", "sweep"}) {
      std::vector<std::string> args{command, "--store", "study.db", "--robust", k};
      if (std::string(command) == "sweep") args.insert(args.end(), {"--speeds", "350"});
      const CliResult r = work.run(args);
      EXPECT_EQ(r.exit_status, 2) << command << " " << k;
      EXPECT_NE(r.err.find("--robust"), std::string::npos) << r.err;
      EXPECT_NE(r.err.find("'" + k + "'"), std::string::npos) << r.err;
      EXPECT_TRUE(r.out.empty()) << r.out;
    }
  }
}

}  // namespace
}  // namespace pantopt::test_support
