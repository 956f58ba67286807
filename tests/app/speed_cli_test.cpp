// pantopt optimize and fit at any speed, end to end on campaigns of the built-in model: the
// campaign's own problem as the defaults (options given override it), the v^2 scaling from one
// stored speed (said as an assumption), a model over (angle, speed) from two stored speeds
// (against the model's own equalisation angle by bisection with `pantopt eval`), and a speed
// outside the stored ones flagged as extrapolated.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cmath>
#include <filesystem>
#include <regex>

#include "support/campaign_workspace.hpp"
#include "support/model_truth.hpp"
#include "support/paper_campaign.hpp"

namespace pantopt::test_support {
namespace {

using nlohmann::json;

struct Answer {
  CliResult result;
  json document;
};

Answer optimize(const CliWorkspace& work, std::vector<std::string> args) {
  args.insert(args.begin(), "optimize");
  args.push_back("--json");
  Answer answer{work.run(args), nullptr};
  EXPECT_EQ(answer.result.exit_status, 0) << answer.result.err;
  if (answer.result.exit_status == 0) answer.document = json::parse(answer.result.out);
  return answer;
}

TEST(SpeedCli, OneStoredSpeedScalesTheUpliftByVSquaredAndSaysSo) {
  CliWorkspace work;
  std::filesystem::copy_file(std::string(PANTOPT_DATA_DIR) + "/campaigns/paper-350.toml",
                             work.file("paper-350.toml"));
  ASSERT_FALSE(run_json(work, "paper-350.toml").is_null());

  const Answer at_350 = optimize(work, {"--store", "paper-350.db", "--campaign", "paper-350"});
  const Answer at_300 =
      optimize(work, {"--store", "paper-350.db", "--campaign", "paper-350", "--speed", "300"});
  const json& a = at_350.document;
  const json& b = at_300.document;
  ASSERT_TRUE(a.is_object() && b.is_object());

  // At its own speed: today's per-speed model, no speed-model keys.
  EXPECT_FALSE(a.contains("speed_model"));
  EXPECT_FALSE(a.contains("assumptions"));
  EXPECT_EQ(a.at("problem_source"), "campaign paper-350");

  // At 300 km/h: U = q(300) C(angle), so the root of D is the same and the uplifts scale by
  // (300/350)^2 (the window stays inactive: contact about 116 N inside 110-180 N).
  EXPECT_TRUE(b.at("feasible").get<bool>());
  EXPECT_NEAR(b.at("angle_deg").get<double>(), a.at("angle_deg").get<double>(), 1e-6);
  const double ratio = (300.0 / 350.0) * (300.0 / 350.0);
  for (const char* d : {"downstream", "upstream"}) {
    const double expected_N = ratio * a.at("uplift_N").at(d).get<double>();
    EXPECT_NEAR(b.at("uplift_N").at(d).get<double>(), expected_N, 1e-6 * expected_N) << d;
  }
  EXPECT_DOUBLE_EQ(b.at("speed_kmh").get<double>(), 300.0);
  EXPECT_EQ(b.at("speed_model"), "one-speed");
  EXPECT_EQ(b.at("stored_speeds_kmh"), json::array({350.0}));
  EXPECT_DOUBLE_EQ(b.at("air_density_kg_m3").get<double>(), 1.225);
  EXPECT_TRUE(b.at("extrapolated").get<bool>());  // one stored speed: every other one is
  ASSERT_EQ(b.at("assumptions").size(), 1u);
  const std::string assumption = b.at("assumptions")[0].get<std::string>();
  EXPECT_NE(assumption.find("uplift coefficient U/q independent of speed"), std::string::npos);
  EXPECT_NE(assumption.find("350 km/h"), std::string::npos) << assumption;
  EXPECT_EQ(b.at("problem_source"), "campaign paper-350");
  EXPECT_EQ(b.at("problem_overrides"), json::array({"--speed"}));
  EXPECT_NE(at_300.result.err.find("warning: 300 km/h is outside the stored speeds"),
            std::string::npos)
      << at_300.result.err;

  const CliResult text = work.run({"optimize", "--store", "paper-350.db", "--speed", "300"});
  ASSERT_EQ(text.exit_status, 0) << text.err;
  EXPECT_EQ(text.out.find("optimal baffle angle"), 0u) << text.out;
  EXPECT_NE(text.out.find("assumption: " + assumption), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("problem: campaign paper-350"), std::string::npos) << text.out;
}

// The case: a campaign at 300 km/h; fit needs no --speed, optimize works at 320 km/h.
TEST(SpeedCli, CampaignAt300DefaultsFitsSpeedAndOptimizesAt320) {
  CliWorkspace work;
  // Its [surrogate] trend is linear (the paper's is constant): fit and optimize take it too.
  work.write("at-300.toml",
             std::regex_replace(paper_campaign("at-300", "speed_kmh = 300"),
                                std::regex("trend = \"constant\""), "trend = \"linear\""));
  ASSERT_FALSE(run_json(work, "at-300.toml").is_null());

  const CliResult fit = work.run({"fit", "--store", "at-300.db", "--json"});
  ASSERT_EQ(fit.exit_status, 0) << fit.err;
  const json fitted = json::parse(fit.out);
  EXPECT_DOUBLE_EQ(fitted.at("speed_kmh").get<double>(), 300.0);
  EXPECT_EQ(fitted.at("problem_source"), "campaign at-300");
  EXPECT_EQ(fitted.at("model"), "kriging");
  for (const char* d : {"downstream", "upstream"})
    EXPECT_NE(fitted.at(d).at("model").get<std::string>().find("linear trend"), std::string::npos)
        << fitted.at(d).at("model");
  const CliResult constant =
      work.run({"fit", "--store", "at-300.db", "--trend", "constant", "--json"});
  ASSERT_EQ(constant.exit_status, 0) << constant.err;
  EXPECT_NE(json::parse(constant.out)
                .at("downstream")
                .at("model")
                .get<std::string>()
                .find("constant trend"),
            std::string::npos);
  const CliResult text = work.run({"fit", "--store", "at-300.db"});
  ASSERT_EQ(text.exit_status, 0) << text.err;
  EXPECT_NE(text.out.find("speed 300 km/h, problem: campaign at-300"), std::string::npos)
      << text.out;

  const Answer at_320 = optimize(work, {"--store", "at-300.db", "--speed", "320"});
  ASSERT_TRUE(at_320.document.is_object());
  EXPECT_TRUE(at_320.document.at("feasible").get<bool>());
  EXPECT_NE(at_320.document.at("assumptions")[0].get<std::string>().find("300 km/h"),
            std::string::npos);
}

TEST(SpeedCli, TwoStoredSpeedsGiveOneModelOverAngleAndSpeed) {
  CliWorkspace work;
  // The built-in model has no noise: noise_over_speed matters only when a nugget is fitted.
  work.write("two.toml",
             paper_campaign("two", "speed_kmh = [300, 380]",
                            "window_N = [110, 180]\nnoise_over_speed = \"coefficient\""));
  const json run = run_json(work, "two.toml");
  // Several speeds: one object, the per-speed answers under "answers" (as `pantopt sweep --json`).
  ASSERT_TRUE(run.is_object()) << run.dump();
  EXPECT_EQ(run.at("campaign"), "two");
  EXPECT_EQ(run.at("problem_source"), "campaign two");
  EXPECT_EQ(run.at("model"), "kriging");
  EXPECT_EQ(run.at("speeds_kmh"), json::array({300.0, 380.0}));
  ASSERT_TRUE(run.at("answers").is_array());
  ASSERT_EQ(run.at("answers").size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_DOUBLE_EQ(run.at("answers")[i].at("speed_kmh").get<double>(), i == 0 ? 300.0 : 380.0);
    EXPECT_EQ(run.at("answers")[i].at("campaign"), "two");
    EXPECT_TRUE(run.at("answers")[i].at("verified").get<bool>()) << i;
  }

  // Inside the stored speeds: no v^2 assumption, not extrapolated, no warning.
  const Answer at_340 = optimize(work, {"--store", "two.db", "--speed", "340"});
  const json& m = at_340.document;
  ASSERT_TRUE(m.is_object());
  EXPECT_EQ(m.at("speed_model"), "angle-and-speed");
  EXPECT_EQ(m.at("stored_speeds_kmh"), json::array({300.0, 380.0}));
  EXPECT_FALSE(m.at("extrapolated").get<bool>());
  EXPECT_TRUE(m.at("assumptions").empty());
  EXPECT_EQ(at_340.result.err.find("warning"), std::string::npos) << at_340.result.err;
  EXPECT_TRUE(m.at("feasible").get<bool>());

  // The model's own equalisation angle drifts with speed (Reynolds-dependent frame drag: about
  // 4.81 deg at 300, 4.76 at 340 and 4.70 at 380 km/h). Each speed's campaign verified its angle
  // to tolerance_deg = 0.05; the model over (angle, speed) at 340 (measured 0.01 deg off) must be
  // within 0.03 deg, and lie between its own answers at the stored speeds.
  const double truth_deg = model_equalisation_angle_deg(work, 340.0);
  const double angle = m.at("angle_deg").get<double>();
  EXPECT_NEAR(angle, truth_deg, 0.03);
  const double at_300 =
      optimize(work, {"--store", "two.db", "--speed", "300"}).document.at("angle_deg");
  const double at_380 =
      optimize(work, {"--store", "two.db", "--speed", "380"}).document.at("angle_deg");
  EXPECT_GT(at_300, angle);
  EXPECT_LT(at_380, angle);
  // The predicted uplift against the model's at the answer's angle: within 0.2 N (0.4 %).
  for (const char* d : {"downstream", "upstream"})
    EXPECT_NEAR(m.at("uplift_N").at(d).get<double>(), model_uplift_N(work, angle, d, 340.0), 0.2)
        << d;

  // fit at 340 km/h summarises the same models: the speed model's, LOO in N at 340 km/h.
  const CliResult fit = work.run({"fit", "--store", "two.db", "--speed", "340", "--json"});
  ASSERT_EQ(fit.exit_status, 0) << fit.err;
  const json fitted = json::parse(fit.out);
  EXPECT_EQ(fitted.at("speed_model"), "angle-and-speed");
  EXPECT_EQ(fitted.at("stored_speeds_kmh"), json::array({300.0, 380.0}));
  EXPECT_TRUE(fitted.at("assumptions").empty());
  for (const char* d : {"downstream", "upstream"}) {
    EXPECT_NE(fitted.at(d).at("model").get<std::string>().find("uplift at 340 km/h"),
              std::string::npos)
        << fitted.at(d).at("model");
    EXPECT_GT(fitted.at(d).at("samples").get<int>(), 4) << d;
  }
  // Each recorded fit names its speed and speed model.
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open_v2(work.file("two.db").c_str(), &db, SQLITE_OPEN_READONLY, nullptr),
              SQLITE_OK);
    sqlite3_stmt* statement = nullptr;
    ASSERT_EQ(sqlite3_prepare_v2(db, "SELECT summary_json FROM fits ORDER BY id DESC LIMIT 1", -1,
                                 &statement, nullptr),
              SQLITE_OK);
    ASSERT_EQ(sqlite3_step(statement), SQLITE_ROW);
    const json recorded =
        json::parse(reinterpret_cast<const char*>(sqlite3_column_text(statement, 0)));
    sqlite3_finalize(statement);
    sqlite3_close(db);
    EXPECT_DOUBLE_EQ(recorded.at("speed_kmh").get<double>(), 340.0);
    EXPECT_EQ(recorded.at("speed_model"), "angle-and-speed");
    EXPECT_EQ(recorded.at("stored_speeds_kmh"), json::array({300.0, 380.0}));
    EXPECT_EQ(recorded.at("model"), fitted.at("upstream").at("model"));
  }
  const CliResult fit_text = work.run({"fit", "--store", "two.db", "--speed", "340"});
  ASSERT_EQ(fit_text.exit_status, 0) << fit_text.err;
  EXPECT_NE(fit_text.out.find("speed model: uplift coefficient U/q over angle and speed"),
            std::string::npos)
      << fit_text.out;

  // Outside: extrapolated, with a warning, still no v^2 assumption.
  const Answer at_420 = optimize(work, {"--store", "two.db", "--speed", "420"});
  ASSERT_TRUE(at_420.document.is_object());
  EXPECT_TRUE(at_420.document.at("extrapolated").get<bool>());
  EXPECT_TRUE(at_420.document.at("assumptions").empty());
  EXPECT_NE(at_420.result.err.find(
                "warning: 420 km/h is outside the stored speeds (300-380 km/h): the uplift "
                "coefficient is extrapolated in speed"),
            std::string::npos)
      << at_420.result.err;

  // Downstream evaluated at 420 km/h too, upstream not: 400 lies inside the stored speeds but
  // outside those evaluated in both directions, and is extrapolated.
  const CliResult exported = work.run({"export", "--store", "two.db", "--format", "json"});
  ASSERT_EQ(exported.exit_status, 0) << exported.err;
  json table = json::parse(exported.out);
  json added = json::array();
  for (const json& row : table.at("evaluations"))
    if (row.at("direction") == "downstream" && row.at("speed_kmh") == 380.0 &&
        row.at("status") == "ok") {
      json faster = row;
      faster["speed_kmh"] = 420.0;
      faster["uplift_N"] = row.at("uplift_N").get<double>() * (420.0 / 380.0) * (420.0 / 380.0);
      added.push_back(faster);
    }
  ASSERT_FALSE(added.empty());
  for (const json& row : added) table["evaluations"].push_back(row);
  work.write("partial.json", table.dump());
  ASSERT_EQ(work.run({"import", "--store", "partial.db", "partial.json"}).exit_status, 0);
  const Answer at_400 = optimize(work, {"--store", "partial.db", "--speed", "400"});
  ASSERT_TRUE(at_400.document.is_object()) << at_400.result.err;
  EXPECT_EQ(at_400.document.at("stored_speeds_kmh"), json::parse("[300.0, 380.0, 420.0]"));
  EXPECT_TRUE(at_400.document.at("extrapolated").get<bool>());
  EXPECT_NE(at_400.result.err.find("warning: 400 km/h is outside the speeds evaluated in both "
                                   "directions (300-380 km/h)"),
            std::string::npos)
      << at_400.result.err;
  EXPECT_FALSE(
      optimize(work, {"--store", "partial.db", "--speed", "340"}).document.at("extrapolated"));
  // An imported table keeps no campaign file, but its evaluations' speeds are the defaults: with
  // several of them --speed is needed (it answered at the paper's 350 km/h, never evaluated).
  for (const std::string command : {"optimize", "fit", "predict"}) {
    const CliResult no_speed = work.run({command, "--store", "partial.db"});
    EXPECT_EQ(no_speed.exit_status, 2) << command << ": " << no_speed.out;
    EXPECT_NE(no_speed.err.find("the evaluations in partial.db are at several speeds (300, 380, "
                                "420 km/h): give the one to use with --speed"),
              std::string::npos)
        << no_speed.err;
  }

  // With a nugget the answer names the noise's shape: the campaign's noise_over_speed
  // (coefficient), or --noise-over-speed.
  const auto noise_assumption = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = {"--store", "two.db", "--speed", "340", "--nugget", "1e-4"};
    args.insert(args.end(), extra.begin(), extra.end());
    const Answer a = optimize(work, args);
    if (!a.document.is_object() || a.document.at("assumptions").size() != 1u) return std::string();
    return a.document.at("assumptions")[0].get<std::string>();
  };
  EXPECT_NE(noise_assumption({}).find("proportional to the dynamic pressure"), std::string::npos)
      << noise_assumption({});
  EXPECT_NE(noise_assumption({"--noise-over-speed", "force"}).find("noise constant in N"),
            std::string::npos);
  // fit and predict take the speed model's options too: the fit's JSON names the noise's shape
  // and the air density given; predict's sd follows the noise assumed.
  const auto fit_json = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = {"fit", "--store",  "two.db", "--speed",
                                     "340", "--nugget", "1e-4",   "--json"};
    args.insert(args.end(), extra.begin(), extra.end());
    const CliResult r = work.run(args);
    EXPECT_EQ(r.exit_status, 0) << r.err;
    return r.exit_status == 0 ? json::parse(r.out) : json();
  };
  const json fit_force = fit_json({"--noise-over-speed", "force", "--air-density", "1.1"});
  ASSERT_EQ(fit_force.at("assumptions").size(), 1u);
  EXPECT_NE(fit_force.at("assumptions")[0].get<std::string>().find("noise constant in N"),
            std::string::npos);
  EXPECT_DOUBLE_EQ(fit_force.at("air_density_kg_m3").get<double>(), 1.1);
  EXPECT_NE(fit_json({}).at("assumptions")[0].get<std::string>().find(
                "proportional to the dynamic pressure"),
            std::string::npos);
  const auto predicted_sd_N = [&](const std::string& noise) {
    const CliResult r = work.run({"predict", "--store", "two.db", "--speed", "340", "--nugget",
                                  "1e-4", "--angles", "5", "--noise-over-speed", noise, "--json"});
    EXPECT_EQ(r.exit_status, 0) << r.err;
    return r.exit_status == 0 ? json::parse(r.out).at("upstream").at("sd_N")[0].get<double>() : 0.0;
  };
  EXPECT_NE(predicted_sd_N("force"), predicted_sd_N("coefficient"));
  EXPECT_EQ(work.run({"fit", "--store", "two.db", "--noise-over-speed", "forse"}).exit_status, 2);
  const CliResult bad_noise =
      work.run({"optimize", "--store", "two.db", "--speed", "340", "--noise-over-speed", "forse"});
  EXPECT_EQ(bad_noise.exit_status, 2);
  EXPECT_NE(bad_noise.err.find("--noise-over-speed"), std::string::npos) << bad_noise.err;

  // The campaign's own answers name it too, when its fits carry a nugget (a fixed one here).
  std::string fixed_nugget = paper_campaign("fixed", "speed_kmh = [300, 380]",
                                            "window_N = [110, 180]\nnoise_over_speed = "
                                            "\"coefficient\"");
  const std::string auto_nugget = "nugget = \"auto\"";
  ASSERT_NE(fixed_nugget.find(auto_nugget), std::string::npos);
  fixed_nugget.replace(fixed_nugget.find(auto_nugget), auto_nugget.size(), "nugget = 1e-4");
  work.write("fixed.toml", fixed_nugget);
  const json fixed_run = run_json(work, "fixed.toml");
  ASSERT_TRUE(fixed_run.is_object()) << fixed_run.dump();
  for (const json& answer : fixed_run.at("answers")) {
    ASSERT_EQ(answer.at("assumptions").size(), 1u) << answer.dump();
    EXPECT_NE(
        answer.at("assumptions")[0].get<std::string>().find("proportional to the dynamic pressure"),
        std::string::npos);
  }
  EXPECT_TRUE(run.at("answers")[0].at("assumptions").empty());  // no nugget: nothing assumed
  const CliResult fixed_text = work.run({"run", "fixed.toml"});
  EXPECT_NE(fixed_text.out.find("  assumption: evaluation noise proportional to the dynamic "
                                "pressure"),
            std::string::npos)
      << fixed_text.out;

  // Without --speed, a campaign of two speeds names them: a usage error, as a missing required
  // option is.
  for (const std::string command : {"optimize", "fit", "predict"}) {
    const CliResult no_speed = work.run({command, "--store", "two.db"});
    EXPECT_EQ(no_speed.exit_status, 2) << command;
    EXPECT_NE(no_speed.err.find("campaign two has several speeds (300, 380 km/h): give the one to "
                                "use with --speed"),
              std::string::npos)
        << no_speed.err;
  }
  // An empty campaign name selects none: refused, not taken for "every campaign".
  for (const std::string command : {"optimize", "export"}) {
    const CliResult empty = work.run({command, "--store", "two.db", "--campaign", ""});
    EXPECT_EQ(empty.exit_status, 2) << command;
    EXPECT_NE(empty.err.find("--campaign: an empty name selects no campaign"), std::string::npos)
        << empty.err;
    EXPECT_TRUE(empty.out.empty()) << empty.out;
  }
}

TEST(SpeedCli, CampaignWindowAndStaticUpliftAreTheDefaultsAndOptionsOverrideThem) {
  CliWorkspace work;
  work.write("en.toml", paper_campaign("en", "speed_kmh = 350", "window = \"en50367-ac\"",
                                       "static_uplift_N = 70"));
  ASSERT_FALSE(run_json(work, "en.toml").is_null());
  const double upper_N = 0.00097 * 350.0 * 350.0 + 70.0;  // EN 50367 AC above 200 km/h

  const json own = optimize(work, {"--store", "en.db", "--campaign", "en"}).document;
  ASSERT_TRUE(own.is_object());
  EXPECT_EQ(own.at("problem_source"), "campaign en");
  EXPECT_TRUE(own.at("problem_overrides").empty());
  EXPECT_DOUBLE_EQ(own.at("static_uplift_N").get<double>(), 70.0);
  EXPECT_DOUBLE_EQ(own.at("window_N")[0].get<double>(), 110.0);
  EXPECT_NEAR(own.at("window_N")[1].get<double>(), upper_N, 1e-9);
  EXPECT_TRUE(own.at("window_extrapolated").get<bool>());  // the rule is published to 320 km/h
  for (const char* d : {"downstream", "upstream"})
    EXPECT_NEAR(own.at("contact_N").at(d).get<double>(),
                70.0 + own.at("uplift_N").at(d).get<double>(), 1e-9);

  const json given =
      optimize(work, {"--store", "en.db", "--campaign", "en", "--static-uplift", "80"}).document;
  ASSERT_TRUE(given.is_object());
  EXPECT_DOUBLE_EQ(given.at("static_uplift_N").get<double>(), 80.0);
  EXPECT_NEAR(given.at("window_N")[1].get<double>(), upper_N, 1e-9);
  EXPECT_EQ(given.at("problem_overrides"), json::array({"--static-uplift"}));
  EXPECT_NEAR(given.at("angle_deg").get<double>(), own.at("angle_deg").get<double>(), 1e-6);
  for (const char* d : {"downstream", "upstream"})
    EXPECT_NEAR(given.at("contact_N").at(d).get<double>(),
                80.0 + given.at("uplift_N").at(d).get<double>(), 1e-9);

  const CliResult text = work.run({"optimize", "--store", "en.db", "--campaign", "en"});
  ASSERT_EQ(text.exit_status, 0) << text.err;
  EXPECT_NE(text.out.find("problem: campaign en (static uplift 70 N, window EN 50367 AC rule"),
            std::string::npos)
      << text.out;
}

// A campaign file with a window table, a static-uplift table and its own air density: `pantopt run`
// at 350 km/h runs with the tables' values there and prints them; `optimize` on its store takes
// all three by default (the speed model's basis names the campaign's rho), options override them.
TEST(SpeedCli, CampaignTablesAndAirDensityAreTheDefaults) {
  CliWorkspace work;
  work.write("tables.toml", paper_campaign("tables", "speed_kmh = 350",
                                           "window_table = [[300, 110, 170], [400, 110, 200]]\n"
                                           "air_density_kg_m3 = 1.1",
                                           "static_uplift_N = [[300, 70], [400, 100]]"));
  const json run = run_json(work, "tables.toml");
  ASSERT_FALSE(run.is_null());
  const json& ran = run.is_array() ? run[0] : run;  // one speed: one object
  EXPECT_DOUBLE_EQ(ran.at("static_uplift_N").get<double>(), 85.0);
  EXPECT_DOUBLE_EQ(ran.at("window").at("max_N").get<double>(), 185.0);
  EXPECT_EQ(ran.at("window").at("kind"), "table");
  EXPECT_EQ(ran.at("static_uplift").at("describe"),
            "table over 300-400 km/h, 2 rows (300=70, 400=100 N)");
  for (const char* d : {"downstream", "upstream"})
    EXPECT_NEAR(ran.at("contact_N").at(d).get<double>(),
                85.0 + ran.at("uplift_N").at(d).get<double>(), 1e-9);
  const CliResult text = work.run({"run", "tables.toml"});
  ASSERT_EQ(text.exit_status, 0) << text.err;
  EXPECT_NE(text.out.find("  static uplift 85.00 N at 350 km/h (table over 300-400 km/h"),
            std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("  window in force: table over 300-400 km/h, 2 rows"), std::string::npos)
      << text.out;

  // optimize at the campaign's speed: the same values, from the stored campaign file.
  const json own = optimize(work, {"--store", "tables.db"}).document;
  ASSERT_TRUE(own.is_object());
  EXPECT_EQ(own.at("problem_source"), "campaign tables");
  EXPECT_TRUE(own.at("problem_overrides").empty());
  EXPECT_DOUBLE_EQ(own.at("static_uplift_N").get<double>(), 85.0);
  EXPECT_DOUBLE_EQ(own.at("window_N")[0].get<double>(), 110.0);
  EXPECT_DOUBLE_EQ(own.at("window_N")[1].get<double>(), 185.0);
  EXPECT_EQ(own.at("window"), ran.at("window"));
  EXPECT_FALSE(own.contains("speed_model"));  // evaluations at 350 km/h alone
  for (const char* d : {"downstream", "upstream"})
    EXPECT_NEAR(own.at("contact_N").at(d).get<double>(),
                85.0 + own.at("uplift_N").at(d).get<double>(), 1e-9);

  // At 320 km/h: the tables there (76 N, 110-176 N) and the speed model with rho 1.1.
  const Answer at_320 = optimize(work, {"--store", "tables.db", "--speed", "320"});
  const json& b = at_320.document;
  ASSERT_TRUE(b.is_object());
  EXPECT_NEAR(b.at("static_uplift_N").get<double>(), 76.0, 1e-12);
  EXPECT_NEAR(b.at("window_N")[1].get<double>(), 176.0, 1e-12);
  EXPECT_EQ(b.at("speed_model"), "one-speed");
  EXPECT_DOUBLE_EQ(b.at("air_density_kg_m3").get<double>(), 1.1);
  for (const char* d : {"downstream", "upstream"})
    EXPECT_NEAR(b.at("contact_N").at(d).get<double>(), 76.0 + b.at("uplift_N").at(d).get<double>(),
                1e-9);
  const CliResult text_320 = work.run({"optimize", "--store", "tables.db", "--speed", "320"});
  ASSERT_EQ(text_320.exit_status, 0) << text_320.err;
  EXPECT_NE(text_320.out.find("rho 1.1 kg/m^3"), std::string::npos) << text_320.out;

  // --air-density, --static-uplift and --window replace the campaign's.
  const json given = optimize(work, {"--store", "tables.db", "--speed", "320", "--air-density",
                                     "1.3", "--static-uplift", "75", "--window", "100:190"})
                         .document;
  ASSERT_TRUE(given.is_object());
  EXPECT_DOUBLE_EQ(given.at("air_density_kg_m3").get<double>(), 1.3);
  EXPECT_DOUBLE_EQ(given.at("static_uplift_N").get<double>(), 75.0);
  EXPECT_EQ(given.at("static_uplift").at("kind"), "constant");
  EXPECT_EQ(given.at("window").at("kind"), "fixed");
  EXPECT_DOUBLE_EQ(given.at("window_N")[1].get<double>(), 190.0);
  EXPECT_EQ(given.at("problem_overrides"),
            json::array({"--speed", "--static-uplift", "--window", "--air-density"}));
  // U = q(V) C with C = U(350) / q(350): rho cancels from the one-speed model's uplift.
  for (const char* d : {"downstream", "upstream"})
    EXPECT_NEAR(given.at("uplift_N").at(d).get<double>(), b.at("uplift_N").at(d).get<double>(),
                1e-9);
  const CliResult bad = work.run({"optimize", "--store", "tables.db", "--air-density", "0"});
  EXPECT_EQ(bad.exit_status, 2);
  EXPECT_NE(bad.err.find("--air-density"), std::string::npos) << bad.err;
}

TEST(SpeedCli, ImportedTablesKeepTheDefaults) {
  CliWorkspace work;
  ASSERT_EQ(work.import_paper("study.db").exit_status, 0);
  const CliResult fit = work.run({"fit", "--store", "study.db", "--json"});
  ASSERT_EQ(fit.exit_status, 0) << fit.err;
  EXPECT_EQ(json::parse(fit.out).at("problem_source"), "defaults");
  const json result = optimize(work, {"--store", "study.db"}).document;
  EXPECT_FALSE(result.contains("problem_source"));
  EXPECT_DOUBLE_EQ(result.at("static_uplift_N").get<double>(), 80.0);
  EXPECT_DOUBLE_EQ(result.at("speed_kmh").get<double>(), 350.0);  // the paper's rows' one speed

  // Rows at one other speed: that speed is the default, not the paper's 350 km/h.
  work.write("at300.csv",
             "angle_deg,direction,speed_kmh,uplift_N\n-17,downstream,300,-33\n0,downstream,300,"
             "7.8\n17,downstream,300,97\n-17,upstream,300,149\n0,upstream,300,60\n17,upstream,"
             "300,19\n");
  ASSERT_EQ(work.run({"import", "--store", "at300.db", "at300.csv"}).exit_status, 0);
  const json at300 = optimize(work, {"--store", "at300.db"}).document;
  ASSERT_TRUE(at300.is_object());
  EXPECT_DOUBLE_EQ(at300.at("speed_kmh").get<double>(), 300.0);
  // No-baffle reference rows at another speed are no speed of the fits (they have no angle).
  work.write("reference.csv",
             "angle_deg,direction,speed_kmh,uplift_N\n,downstream,250,20\n,upstream,250,25\n");
  ASSERT_EQ(work.run({"import", "--store", "at300.db", "reference.csv"}).exit_status, 0);
  const json still300 = optimize(work, {"--store", "at300.db"}).document;
  ASSERT_TRUE(still300.is_object());
  EXPECT_DOUBLE_EQ(still300.at("speed_kmh").get<double>(), 300.0);
}

}  // namespace
}  // namespace pantopt::test_support
