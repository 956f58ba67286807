// pantopt sweep, end to end on the built-in model's paper campaign (data/campaigns/paper-350.toml
// run with `pantopt run`): one answer per speed, the same as `pantopt optimize --speed V`; the
// EN 50367 AC window, whose upper limit grows with the speed, active at the lowest speed of the
// sweep; a window table and a static-uplift table over speed, interpolated at each speed; CSV; bad
// --speeds refused before the store is opened.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "pantopt/core/results_store.hpp"
#include "support/campaign_workspace.hpp"
#include "support/model_truth.hpp"

namespace pantopt::test_support {
namespace {

using nlohmann::json;

// The paper's campaign run in `work`: store paper-350.db, evaluations at 350 km/h only.
void run_paper_campaign(const CliWorkspace& work) {
  std::filesystem::copy_file(std::string(PANTOPT_DATA_DIR) + "/campaigns/paper-350.toml",
                             work.file("paper-350.toml"));
  ASSERT_FALSE(run_json(work, "paper-350.toml").is_null());
}

json run_for_json(const CliWorkspace& work, std::vector<std::string> args) {
  args.push_back("--json");
  const CliResult r = work.run(args);
  EXPECT_EQ(r.exit_status, 0) << r.err;
  if (r.exit_status != 0) return nullptr;
  return json::parse(r.out);
}

json sweep(const CliWorkspace& work, std::vector<std::string> extra = {}) {
  std::vector<std::string> args{"sweep", "--store", "paper-350.db", "--speeds", "300:400:50"};
  args.insert(args.end(), extra.begin(), extra.end());
  return run_for_json(work, args);
}

double upper_of_both(const json& answer, const char* field) {
  return std::max(answer.at(field).at("downstream").get<double>(),
                  answer.at(field).at("upstream").get<double>());
}

// EN 50367 AC upper limit above 200 km/h.
double ac_upper_N(double speed_kmh) { return 0.00097 * speed_kmh * speed_kmh + 70.0; }

TEST(SweepCli, OneAnswerPerSpeedAsOptimizeGivesIt) {
  CliWorkspace work;
  run_paper_campaign(work);

  const json result = sweep(work);
  ASSERT_TRUE(result.is_object());
  const json& answers = result.at("answers");
  ASSERT_EQ(answers.size(), 3u);
  EXPECT_EQ(result.at("problem_source"), "campaign paper-350");
  EXPECT_EQ(result.at("problem_overrides"), json::array({"--speeds"}));
  // 300 and 400 km/h come from the one-speed model (v^2 scaling), said once.
  ASSERT_EQ(result.at("assumptions").size(), 1u);
  EXPECT_NE(result.at("assumptions")[0].get<std::string>().find(
                "uplift coefficient U/q independent of speed"),
            std::string::npos);

  const double speeds[] = {300.0, 350.0, 400.0};
  for (std::size_t i = 0; i < 3; ++i) {
    const json& a = answers[i];
    EXPECT_DOUBLE_EQ(a.at("speed_kmh").get<double>(), speeds[i]);
    EXPECT_TRUE(a.at("feasible").get<bool>()) << speeds[i];
    EXPECT_TRUE(a.at("active_constraints").empty()) << speeds[i];
    // The equal-uplift angle lies inside its band (110-180 N keeps contact 115-143 N inside).
    ASSERT_TRUE(a.at("band_deg").is_array()) << speeds[i];
    EXPECT_LT(a.at("band_deg")[0].get<double>(), a.at("angle_deg").get<double>());
    EXPECT_GT(a.at("band_deg")[1].get<double>(), a.at("angle_deg").get<double>());
    EXPECT_TRUE(a.at("band_contiguous").get<bool>());

    // The same answer as optimize --speed V: the angle to 1e-9 deg, and every other optimize key
    // (the same models, fitted the same way) but the options given.
    const json alone = run_for_json(
        work, {"optimize", "--store", "paper-350.db", "--speed", exact_text(speeds[i])});
    ASSERT_TRUE(alone.is_object());
    EXPECT_NEAR(a.at("angle_deg").get<double>(), alone.at("angle_deg").get<double>(), 1e-9);
    for (const auto& [key, value] : alone.items())
      if (key != "problem_overrides" && key != "format_version") {
        EXPECT_EQ(a.at(key), value) << speeds[i] << " " << key;
      }
  }
  // At its own speed the per-speed model, no speed-model keys; elsewhere extrapolated.
  EXPECT_FALSE(answers[1].contains("speed_model"));
  EXPECT_TRUE(answers[0].at("extrapolated").get<bool>());
  EXPECT_TRUE(answers[2].at("extrapolated").get<bool>());

  // A comma list, text output.
  const CliResult text = work.run({"sweep", "--store", "paper-350.db", "--speeds", "300,350,400"});
  ASSERT_EQ(text.exit_status, 0) << text.err;
  const auto lines = split_lines(text.out);
  ASSERT_GE(lines.size(), 5u) << text.out;
  EXPECT_EQ(lines[0].find("300 km/h: angle "), 0u) << text.out;
  EXPECT_EQ(lines[1].find("350 km/h: angle "), 0u) << text.out;
  EXPECT_EQ(lines[2].find("400 km/h: angle "), 0u) << text.out;
  // A speed between whole km/h is printed as given (it read "300 km/h" and "301 km/h").
  const CliResult between = work.run({"sweep", "--store", "paper-350.db", "--speeds", "300.5"});
  EXPECT_EQ(between.out.find("300.5 km/h: angle "), 0u) << between.out;
  // Blanks around the numbers of a list are allowed on both sides.
  const CliResult blanks =
      work.run({"sweep", "--store", "paper-350.db", "--speeds", "300, 350 ,400 ", "--csv"});
  ASSERT_EQ(blanks.exit_status, 0) << blanks.err;
  EXPECT_EQ(split_lines(blanks.out).size(), 4u) << blanks.out;
  // A grid of one value is MIN, not MAX (the snap of the last value onto MAX moved it).
  const CliResult one =
      work.run({"sweep", "--store", "paper-350.db", "--speeds", "349.9999999:350:1", "--csv"});
  ASSERT_EQ(one.exit_status, 0) << one.err;
  const auto csv_lines = split_lines(one.out);
  ASSERT_EQ(csv_lines.size(), 2u) << one.out;
  EXPECT_EQ(csv_lines[1].rfind("349.9999999,", 0), 0u) << one.out;
  // Blanks around a number option's value are allowed too (CLI11's conversion refused a trailing
  // one after the check passed it), and its speed is printed as it reads back.
  const CliResult optimum =
      work.run({"optimize", "--store", "paper-350.db", "--speed", " 300.1234567 "});
  ASSERT_EQ(optimum.exit_status, 0) << optimum.err;
  EXPECT_NE(optimum.out.find(" deg) at 300.1234567 km/h\n"), std::string::npos) << optimum.out;
  EXPECT_NE(text.out.find("  problem: campaign paper-350"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("  assumption: uplift coefficient U/q independent of speed"),
            std::string::npos)
      << text.out;
  EXPECT_NE(text.err.find("warning: 300, 400 km/h lie outside the stored speeds (350 km/h)"),
            std::string::npos)
      << text.err;

  // CSV: the header and one row per speed.
  const CliResult csv =
      work.run({"sweep", "--store", "paper-350.db", "--speeds", "300:400:50", "--csv"});
  ASSERT_EQ(csv.exit_status, 0) << csv.err;
  const auto rows = split_lines(csv.out);
  ASSERT_EQ(rows.size(), 4u) << csv.out;
  EXPECT_EQ(rows[0],
            "speed_kmh,angle_deg,root_sd_deg,uplift_downstream_N,uplift_upstream_N,"
            "contact_downstream_N,contact_upstream_N,feasible,active_limit,band_min_deg,"
            "band_max_deg,extrapolated");
  EXPECT_EQ(rows[1].find("300,"), 0u);
  EXPECT_EQ(rows[2].find("350,"), 0u);
  EXPECT_EQ(rows[3].find("400,"), 0u);
  EXPECT_NE(rows[2].find(",true,,"), std::string::npos) << rows[2];  // feasible, no active limit
  EXPECT_EQ(rows[2].substr(rows[2].rfind(',')), ",false");  // 350: stored speed, fixed window
}

// The built-in model's downstream uplift rises and its upstream uplift falls with the angle, so
// with one static uplift for both directions max(contact) is lowest at the equal-uplift angle: a
// window upper limit below the contact there leaves no angle inside, and the limit is active at a
// feasible answer only when it touches that contact. The AC upper limit grows faster with speed
// (157.3 N at 300, 188.8 at 350, 225.2 at 400 km/h) than the uplift (about 35.5, 48.4, 63.2 N),
// so a static uplift of 157.3 N - U(300) (about 121.8 N) makes it active at 300 km/h alone.
TEST(SweepCli, AcUpperLimitActiveAtTheLowestSpeedOfTheSweep) {
  CliWorkspace work;
  run_paper_campaign(work);

  const json plain = sweep(work);
  ASSERT_TRUE(plain.is_object());
  const json& at_300 = plain.at("answers")[0];
  const double uplift_300_N = upper_of_both(at_300, "uplift_N");
  const double equal_angle_deg = at_300.at("angle_deg").get<double>();
  // The sweep's uplift at 300 km/h (v^2 scaled from 350) against the model's own there.
  EXPECT_NEAR(uplift_300_N, 35.5, 0.1);
  EXPECT_NEAR(uplift_300_N, model_uplift_N(work, equal_angle_deg, "downstream", 300.0), 0.5);
  // 3e-6 N below the touching value: inside the window, within the 1e-5 N of an active limit.
  const double static_N = ac_upper_N(300.0) - uplift_300_N - 3e-6;
  EXPECT_NEAR(static_N, 121.78, 0.01);

  const json ac = sweep(work, {"--window", "en50367-ac", "--static-uplift", exact_text(static_N)});
  ASSERT_TRUE(ac.is_object());
  const json& answers = ac.at("answers");
  ASSERT_EQ(answers.size(), 3u);
  const json& limited = answers[0];
  EXPECT_TRUE(limited.at("feasible").get<bool>());
  EXPECT_NEAR(limited.at("window_N")[1].get<double>(), 157.3, 1e-9);
  EXPECT_FALSE(limited.at("window_extrapolated").get<bool>());  // published up to 320 km/h
  ASSERT_FALSE(limited.at("active_constraints").empty());
  for (const auto& active : limited.at("active_constraints"))
    EXPECT_NE(active.get<std::string>().find("contact <= 157.3 N"), std::string::npos) << active;
  EXPECT_NEAR(upper_of_both(limited, "contact_N"), 157.3, 1e-5);
  const double angle_deg = limited.at("angle_deg").get<double>();
  EXPECT_NEAR(angle_deg, equal_angle_deg, 1e-3);
  // The band shrinks to the constrained optimum: both edges at its angle.
  ASSERT_TRUE(limited.at("band_deg").is_array());
  EXPECT_NEAR(limited.at("band_deg")[0].get<double>(), angle_deg, 1e-3);
  EXPECT_NEAR(limited.at("band_deg")[1].get<double>(), angle_deg, 1e-3);
  for (std::size_t i = 1; i < 3; ++i) {
    const double v = answers[i].at("speed_kmh").get<double>();
    EXPECT_TRUE(answers[i].at("feasible").get<bool>()) << v;
    EXPECT_TRUE(answers[i].at("active_constraints").empty()) << v;
    EXPECT_NEAR(answers[i].at("window_N")[1].get<double>(), ac_upper_N(v), 1e-9);
    EXPECT_TRUE(answers[i].at("window_extrapolated").get<bool>()) << v;  // above 320 km/h
    EXPECT_LT(upper_of_both(answers[i], "contact_N"), ac_upper_N(v) - 10.0) << v;
  }

  // 0.2 N more static uplift: no angle is inside at 300 km/h; said, with no band.
  const json over =
      sweep(work, {"--window", "en50367-ac", "--static-uplift", exact_text(static_N + 0.2)});
  ASSERT_TRUE(over.is_object());
  const json& broken = over.at("answers")[0];
  EXPECT_FALSE(broken.at("feasible").get<bool>());
  EXPECT_TRUE(broken.at("band_deg").is_null());
  ASSERT_FALSE(broken.at("broken_limits").empty());
  const json& first = broken.at("broken_limits")[0];
  EXPECT_NE(first.at("message").get<std::string>().find("> 157.3 N"), std::string::npos) << first;
  EXPECT_EQ(first.at("limit"), "max");
  EXPECT_NEAR(first.at("limit_N").get<double>(), 157.3, 0.05) << first;
  EXPECT_GT(first.at("by_N").get<double>(), 0.0) << first;
  EXPECT_TRUE(over.at("answers")[1].at("feasible").get<bool>());
}

// Tables over speed given on the command line: at each speed of the sweep the window's limits and
// the static uplift are the tables' interpolated values, the answer is solved with them (contact =
// static + uplift; the 400 km/h row's upper limit is broken), and both are printed with it.
TEST(SweepCli, WindowAndStaticUpliftTablesGiveTheInterpolatedValuesAtEachSpeed) {
  CliWorkspace work;
  run_paper_campaign(work);

  const std::vector<std::string> tables{"--window", "200=70:150,400=110:160", "--static-uplift",
                                        "200=60,400=100"};
  std::vector<std::string> args{"sweep", "--store", "paper-350.db", "--speeds", "200:400:100"};
  args.insert(args.end(), tables.begin(), tables.end());
  const json result = run_for_json(work, args);
  ASSERT_TRUE(result.is_object());
  EXPECT_EQ(result.at("problem_overrides"),
            json::array({"--speeds", "--static-uplift", "--window"}));
  EXPECT_NE(result.at("problem").get<std::string>().find(
                "static uplift table over 200-400 km/h, 2 rows (200=60, 400=100 N), window table "
                "over 200-400 km/h, 2 rows (200=70:150, 400=110:160 N)"),
            std::string::npos)
      << result.at("problem");
  const json& answers = result.at("answers");
  ASSERT_EQ(answers.size(), 3u);
  struct Expected {
    double speed_kmh, static_N, min_N, max_N;
  };
  const Expected expected[] = {{200, 60, 70, 150}, {300, 80, 90, 155}, {400, 100, 110, 160}};
  for (std::size_t i = 0; i < 3; ++i) {
    const json& a = answers[i];
    const Expected& e = expected[i];
    SCOPED_TRACE(e.speed_kmh);
    EXPECT_DOUBLE_EQ(a.at("speed_kmh").get<double>(), e.speed_kmh);
    EXPECT_NEAR(a.at("static_uplift_N").get<double>(), e.static_N, 1e-12);
    EXPECT_NEAR(a.at("window_N")[0].get<double>(), e.min_N, 1e-12);
    EXPECT_NEAR(a.at("window_N")[1].get<double>(), e.max_N, 1e-12);
    EXPECT_FALSE(a.at("window_extrapolated").get<bool>());
    const json& window = a.at("window");
    EXPECT_EQ(window.at("kind"), "table");
    EXPECT_EQ(window.at("describe"), "table over 200-400 km/h, 2 rows (200=70:150, 400=110:160 N)");
    EXPECT_NEAR(window.at("min_N").get<double>(), e.min_N, 1e-12);
    EXPECT_NEAR(window.at("max_N").get<double>(), e.max_N, 1e-12);
    EXPECT_FALSE(window.at("extrapolated").get<bool>());
    EXPECT_EQ(a.at("static_uplift").at("kind"), "table");
    EXPECT_FALSE(a.at("static_uplift").at("extrapolated").get<bool>());
    for (const char* d : {"downstream", "upstream"})
      EXPECT_NEAR(a.at("contact_N").at(d).get<double>(),
                  e.static_N + a.at("uplift_N").at(d).get<double>(), 1e-9)
          << d;
  }
  // 200 and 300 km/h: contact about 76 and 116 N, inside; 400 km/h: about 163 N > 160 N.
  EXPECT_TRUE(answers[0].at("feasible").get<bool>());
  EXPECT_TRUE(answers[1].at("feasible").get<bool>());
  EXPECT_TRUE(answers[0].at("active_constraints").empty());
  EXPECT_TRUE(answers[1].at("active_constraints").empty());
  EXPECT_FALSE(answers[2].at("feasible").get<bool>());
  EXPECT_TRUE(answers[2].at("band_deg").is_null());
  ASSERT_FALSE(answers[2].at("broken_limits").empty());
  const json& over_160 = answers[2].at("broken_limits")[0];
  EXPECT_NE(over_160.at("message").get<std::string>().find("> 160 N"), std::string::npos)
      << over_160;
  EXPECT_EQ(over_160.at("limit"), "max");
  EXPECT_DOUBLE_EQ(over_160.at("limit_N").get<double>(), 160.0);
  EXPECT_NEAR(over_160.at("contact_N").get<double>() - over_160.at("by_N").get<double>(), 160.0,
              1e-9);
  EXPECT_NEAR(upper_of_both(answers[1], "contact_N"), 80.0 + 35.5, 0.2);

  // Outside both tables: the nearest rows held, said as extrapolated.
  std::vector<std::string> outside{"sweep", "--store", "paper-350.db", "--speeds", "150,450"};
  outside.insert(outside.end(), tables.begin(), tables.end());
  const json held = run_for_json(work, outside);
  ASSERT_TRUE(held.is_object());
  const json& low = held.at("answers")[0];
  const json& high = held.at("answers")[1];
  EXPECT_DOUBLE_EQ(low.at("static_uplift_N").get<double>(), 60.0);
  EXPECT_DOUBLE_EQ(low.at("window").at("max_N").get<double>(), 150.0);
  EXPECT_TRUE(low.at("window").at("extrapolated").get<bool>());
  EXPECT_TRUE(low.at("window_extrapolated").get<bool>());
  EXPECT_TRUE(low.at("static_uplift").at("extrapolated").get<bool>());
  EXPECT_DOUBLE_EQ(high.at("static_uplift_N").get<double>(), 100.0);
  EXPECT_DOUBLE_EQ(high.at("window").at("min_N").get<double>(), 110.0);
  EXPECT_DOUBLE_EQ(high.at("window").at("max_N").get<double>(), 160.0);
  EXPECT_TRUE(high.at("window").at("extrapolated").get<bool>());

  // Text: the static uplift at each speed on its line.
  std::vector<std::string> text_args{"sweep", "--store", "paper-350.db", "--speeds", "300"};
  text_args.insert(text_args.end(), tables.begin(), tables.end());
  const CliResult text = work.run(text_args);
  ASSERT_EQ(text.exit_status, 0) << text.err;
  EXPECT_NE(text.out.find(", static 80.00 N, window 90.00-155.00 N"), std::string::npos)
      << text.out;
}

// EN 50367 AC at 200 km/h: upper limit 0.00047 v^2 + 90 = 108.8 N, below the default lower 110 N.
// No contact force lies in that window: the speed is answered as infeasible (the least-violating
// angle, the window named empty) and the other speeds of the sweep as usual.
TEST(SweepCli, AnEmptyWindowAtASpeedIsAnInfeasibleAnswer) {
  CliWorkspace work;
  run_paper_campaign(work);
  const json sweep = run_for_json(work, {"sweep", "--store", "paper-350.db", "--speeds",
                                         "200:400:100", "--window", "en50367-ac"});
  const json& answers = sweep.at("answers");
  ASSERT_EQ(answers.size(), 3u);
  const json& empty = answers[0];
  EXPECT_DOUBLE_EQ(empty.at("speed_kmh").get<double>(), 200.0);
  EXPECT_FALSE(empty.at("feasible").get<bool>());
  EXPECT_DOUBLE_EQ(empty.at("window").at("min_N").get<double>(), 110.0);
  EXPECT_NEAR(empty.at("window").at("max_N").get<double>(), 108.8, 1e-9);
  EXPECT_NE(empty.at("status").get<std::string>().find(
                "the contact window is empty (its min 110 N is above its max 108.8 N)"),
            std::string::npos)
      << empty.at("status");
  // Both contact forces (80 N + the paper's uplift scaled to 200 km/h, about 96 N) are below the
  // lower limit at every angle: the least violation is where the lower of the two is highest,
  // where they cross, and breaks the lower limit in both directions by as much.
  const double down_N = empty.at("contact_N").at("downstream").get<double>();
  const double up_N = empty.at("contact_N").at("upstream").get<double>();
  EXPECT_NEAR(down_N, up_N, 1e-3);
  EXPECT_NEAR(down_N, 80.0 + 48.35 * (200.0 / 350.0) * (200.0 / 350.0), 0.1);
  const json& broken = empty.at("broken_limits");
  ASSERT_EQ(broken.size(), 2u) << broken;
  for (const json& limit : broken) {
    EXPECT_EQ(limit.at("limit"), "min") << limit;
    EXPECT_NEAR(limit.at("by_N").get<double>(), 110.0 - down_N, 1e-3) << limit;
  }
  // 300 and 400 km/h: upper limits 157.3 and 225.2 N hold the paper's 129 N at 350 scaled.
  EXPECT_TRUE(answers[1].at("feasible").get<bool>()) << answers[1];
  EXPECT_TRUE(answers[2].at("feasible").get<bool>()) << answers[2];
  EXPECT_NEAR(answers[2].at("window").at("max_N").get<double>(), 0.00097 * 400 * 400 + 70, 1e-9);

  // The text says so on the speed's line; optimize at that speed answers the same way (exit 0).
  const CliResult text = work.run(
      {"sweep", "--store", "paper-350.db", "--speeds", "200,300", "--window", "en50367-ac"});
  ASSERT_EQ(text.exit_status, 0) << text.err;
  EXPECT_NE(text.out.find("200 km/h: INFEASIBLE"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("window 110.00-108.80 N (empty)"), std::string::npos) << text.out;
  const CliResult single =
      work.run({"optimize", "--store", "paper-350.db", "--speed", "200", "--window", "en50367-ac"});
  ASSERT_EQ(single.exit_status, 0) << single.err;
  EXPECT_NE(single.out.find("window 110.00 - 108.80 N (empty: its min is above its max"),
            std::string::npos)
      << single.out;
}

TEST(SweepCli, BadSpeedsAreRefusedNamingTheText) {
  CliWorkspace work;
  for (const std::string text : {"300:400", "fast", "400:300:50", "300:400:0", "0:100:10",
                                 "300,,350", "300:400:x", "1:1001:1", "1e308", "300,0.5"}) {
    const CliResult r = work.run({"sweep", "--store", "none.db", "--speeds", text});
    EXPECT_EQ(r.exit_status, 2) << text;  // a usage error
    EXPECT_NE(r.err.find("--speeds: '" + text + "'"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << text;
  }
  const CliResult too_many = work.run({"sweep", "--store", "none.db", "--speeds", "1:1001:1"});
  EXPECT_NE(too_many.err.find("more than 1000 speeds"), std::string::npos) << too_many.err;
  // Without --speeds, or with both --json and --csv: a usage error.
  EXPECT_EQ(work.run({"sweep", "--store", "none.db"}).exit_status, 2);
  EXPECT_EQ(
      work.run({"sweep", "--store", "none.db", "--speeds", "300", "--json", "--csv"}).exit_status,
      2);
  // A good list and a missing store: the store's error.
  const CliResult no_store = work.run({"sweep", "--store", "none.db", "--speeds", "300"});
  EXPECT_EQ(no_store.exit_status, 1);
  EXPECT_NE(no_store.err.find("'none.db' does not exist"), std::string::npos) << no_store.err;
}

}  // namespace
}  // namespace pantopt::test_support
