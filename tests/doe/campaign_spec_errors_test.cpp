#include <gtest/gtest.h>

#include "pantopt/core/error.hpp"
#include "pantopt/doe/campaign/campaign_spec.hpp"

namespace pantopt::doe {
namespace {

// Lines 1-16; tests append or replace lines to make one mistake at a known line.
const std::string kGood =
    "[campaign]\n"             // 1
    "name = \"paper-350\"\n"   // 2
    "\n"                       // 3
    "[problem]\n"              // 4
    "angle_deg = [-17, 17]\n"  // 5
    "speed_kmh = 350\n"        // 6
    "static_uplift_N = 80\n"   // 7
    "window_N = [110, 180]\n"  // 8
    "\n"                       // 9
    "[evaluator]\n"            // 10
    "kind = \"model\"\n"       // 11
    "\n"                       // 12
    "[refine]\n"               // 13
    "tolerance_deg = 0.05\n"   // 14
    "max_evaluations = 30\n"   // 15
    "\n";                      // 16

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("no '" + from + "' in the test text");
  return text.replace(at, from.size(), to);
}

std::string error_of(const std::string& text) {
  try {
    parse_campaign_spec(text, "paper-350.toml", "/studies");
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(CampaignSpecErrors, TheGoodTextParses) { EXPECT_EQ(error_of(kGood), "(no error)"); }

TEST(CampaignSpecErrors, UnknownKeyNamesFileLineTableAndTheNearestKey) {
  EXPECT_EQ(error_of(replaced(kGood, "tolerance_deg", "tolerence_deg")),
            "paper-350.toml:14: [refine] unknown key 'tolerence_deg' (did you mean "
            "'tolerance_deg'?)");
  EXPECT_EQ(error_of(kGood + "[executor]\nmax_parralel = 2\n"),
            "paper-350.toml:18: [executor] unknown key 'max_parralel' (did you mean "
            "'max_parallel'?)");
}

TEST(CampaignSpecErrors, UnknownKeyFarFromAnyListsTheKeys) {
  EXPECT_EQ(error_of(kGood + "[executor]\nhosts = 2\n"),
            "paper-350.toml:18: [executor] unknown key 'hosts' (expected one of: kind, "
            "max_parallel)");
}

TEST(CampaignSpecErrors, UnknownTableSuggestsTheNearest) {
  EXPECT_EQ(error_of(kGood + "[surogate]\nmodel = \"linear\"\n"),
            "paper-350.toml:17: unknown table [surogate] (did you mean 'surrogate'?)");
}

TEST(CampaignSpecErrors, KeysOutsideTablesSayWhereTheyBelong) {
  EXPECT_EQ(error_of("speed_kmh = 350\n" + kGood),
            "paper-350.toml:1: key 'speed_kmh' is outside any table (it belongs in [problem])");
  EXPECT_EQ(error_of(replaced(kGood, "[campaign]", "[campaign.extra]\nx = 1\n[campaign]")),
            "paper-350.toml:1: [campaign] unknown key 'extra' (expected one of: name, store, "
            "work_dir)");
}

TEST(CampaignSpecErrors, WrongTypesSayWhatWasExpectedAndWhatCame) {
  EXPECT_EQ(error_of(replaced(kGood, "angle_deg = [-17, 17]", "angle_deg = \"-17:17\"")),
            "paper-350.toml:5: [problem] angle_deg must be an array of two numbers [min, max], "
            "got a string");
  EXPECT_EQ(error_of(replaced(kGood, "angle_deg = [-17, 17]", "angle_deg = [-17, 0, 17]")),
            "paper-350.toml:5: [problem] angle_deg must be an array of two numbers [min, max], "
            "got 3 numbers");
  EXPECT_EQ(error_of(replaced(kGood, "static_uplift_N = 80", "static_uplift_N = \"80\"")),
            "paper-350.toml:7: [problem] static_uplift_N must be a number or an array of rows "
            "[speed_kmh, N], got a string");
  EXPECT_EQ(error_of(replaced(kGood, "max_evaluations = 30", "max_evaluations = 30.5")),
            "paper-350.toml:15: [refine] max_evaluations must be an integer, got a "
            "floating-point number");
  EXPECT_EQ(error_of(replaced(kGood, "speed_kmh = 350", "speed_kmh = [350, \"fast\"]")),
            "paper-350.toml:6: [problem] speed_kmh must be a number or an array of numbers "
            "(km/h), got an element that is a string");
}

TEST(CampaignSpecErrors, ImpossibleValuesAreRefused) {
  EXPECT_EQ(error_of(replaced(kGood, "angle_deg = [-17, 17]", "angle_deg = [17, -17]")),
            "paper-350.toml:5: [problem] angle_deg [min, max]: min 17 must be below max -17");
  EXPECT_EQ(error_of(replaced(kGood, "angle_deg = [-17, 17]", "angle_deg = [3, 3]")),
            "paper-350.toml:5: [problem] angle_deg [min, max]: min 3 must be below max 3");
  EXPECT_EQ(error_of(replaced(kGood, "tolerance_deg = 0.05", "tolerance_deg = 0")),
            "paper-350.toml:14: [refine] tolerance_deg must be positive, got 0");
  EXPECT_EQ(error_of(replaced(kGood, "tolerance_deg = 0.05", "tolerance_deg = 34")),
            "paper-350.toml:14: [refine] tolerance_deg 34 is not below the width of [problem] "
            "angle_deg (34 deg): every angle would be within it of the answer");
  // Without tolerance_deg, its default 0.05 deg against a range 0.02 deg wide: named at angle_deg.
  const std::string narrow = replaced(kGood, "angle_deg = [-17, 17]", "angle_deg = [4.7, 4.72]");
  EXPECT_EQ(error_of(replaced(narrow, "tolerance_deg = 0.05\n", "")),
            "paper-350.toml:5: [problem] the default [refine] tolerance_deg 0.05 is not below the "
            "width of angle_deg (0.02 deg): set [refine] tolerance_deg below it");
  EXPECT_EQ(error_of(replaced(narrow, "tolerance_deg = 0.05", "tolerance_deg = 0.01")),
            "(no error)");
  EXPECT_EQ(error_of(replaced(kGood, "window_N = [110, 180]", "window_N = [180, 110]")),
            "paper-350.toml:8: [problem] contact window 180:110 N: the minimum must be below "
            "the maximum");
  EXPECT_EQ(error_of(kGood + "[design]\nangles_deg = [-17, 0, 20]\n"),
            "paper-350.toml:18: [design] angles_deg: 20 is outside [problem] angle_deg [-17, 17]");
  EXPECT_EQ(error_of(kGood + "[design]\nangles_deg = [0, 5, 0]\n"),
            "paper-350.toml:18: [design] angles_deg: 0 is given twice");
  EXPECT_EQ(error_of(kGood + "[design]\nangles_deg = [0, 5, 1e-7]\n"),
            "paper-350.toml:18: [design] angles_deg: 0 and 1e-07 are one point (the store tells "
            "angles apart to 1e-6 deg)");
  EXPECT_EQ(error_of(kGood + "[executor]\nmax_parallel = 0\n"),
            "paper-350.toml:18: [executor] max_parallel must be at least 1, got 0");
  // Implausible speeds and angles (core/design_point.hpp), before anything is evaluated.
  EXPECT_EQ(error_of(replaced(kGood, "speed_kmh = 350", "speed_kmh = [250, 350.0000001, 350]")),
            "paper-350.toml:6: [problem] speed_kmh: 350.0000001 and 350 are one speed (the store "
            "tells speeds apart to 1e-6 km/h)");
  EXPECT_EQ(error_of(replaced(kGood, "speed_kmh = 350", "speed_kmh = [250, 1e308]")),
            "paper-350.toml:6: [problem] speed_kmh must be from 1 to 1000 km/h, got 1e+308");
  EXPECT_EQ(error_of(replaced(kGood, "speed_kmh = 350", "speed_kmh = 1e-300")),
            "paper-350.toml:6: [problem] speed_kmh must be from 1 to 1000 km/h, got 1e-300");
  EXPECT_EQ(error_of(replaced(kGood, "speed_kmh = 350", "speed_kmh = 0")),
            "paper-350.toml:6: [problem] speed_kmh must be from 1 to 1000 km/h, got 0");
  EXPECT_EQ(error_of(replaced(kGood, "angle_deg = [-17, 17]", "angle_deg = [-17, 1e308]")),
            "paper-350.toml:5: [problem] angle_deg must be within +/-90 deg, got 1e+308");
}

// The window and static uplift over speed, and the air density: each error names the line of the
// row (or key) at fault.
TEST(CampaignSpecErrors, SpeedTablesAndAirDensityNameTheirLine) {
  const auto with_window = [&](const std::string& table) {
    return error_of(replaced(kGood, "window_N = [110, 180]", table));
  };
  EXPECT_EQ(with_window("window_table = [[200, 110, 160],\n  [200, 110, 170]]"),
            "paper-350.toml:9: [problem] window_table: contact window table: row 2 (200 km/h, "
            "110:170 N): speeds must be strictly ascending (the row before is at 200 km/h)");
  EXPECT_EQ(with_window("window_table = [[200, 110, 160], [300, 180, 170]]"),
            "paper-350.toml:8: [problem] window_table: contact window table: row 2 (300 km/h, "
            "180:170 N): the minimum must be below the maximum");
  EXPECT_EQ(with_window("window_table = [[200, 110, 160], [300, 110]]"),
            "paper-350.toml:8: [problem] window_table row 2 must be 3 numbers [speed_kmh, min_N, "
            "max_N], got 2");
  EXPECT_EQ(with_window("window_table = [200, 110, 160]"),
            "paper-350.toml:8: [problem] window_table row 1 must be an array [speed_kmh, min_N, "
            "max_N], got an integer");
  EXPECT_EQ(with_window("window_table = [[200, 110, \"x\"]]"),
            "paper-350.toml:8: [problem] window_table row 1 must be numbers, got an element that "
            "is a string");
  EXPECT_EQ(with_window("window_table = []"),
            "paper-350.toml:8: [problem] window_table must not be an empty array");
  EXPECT_EQ(with_window("window_table = [[200, 110, 160]]\nwindow_N = [110, 180]"),
            "paper-350.toml:8: [problem] give one of window_N = [min, max], window = "
            "\"en50367-ac\" and window_table = [[speed_kmh, min_N, max_N], ...], not several");
  EXPECT_EQ(with_window("window = \"en50367-ac\"\nwindow_table = [[200, 110, 160]]"),
            "paper-350.toml:9: [problem] give one of window_N = [min, max], window = "
            "\"en50367-ac\" and window_table = [[speed_kmh, min_N, max_N], ...], not several");
  EXPECT_EQ(with_window("window_table = [[200, 110, 160]]\nwindow_lower_N = 100"),
            "paper-350.toml:9: [problem] window_lower_N goes with window = \"en50367-ac\"; "
            "window_table already gives the lower limit");

  const auto with_static = [&](const std::string& line) {
    return error_of(replaced(kGood, "static_uplift_N = 80", line));
  };
  // The rule a campaign file and --static-uplift share: finite, from 0 to 1000 N.
  EXPECT_EQ(with_static("static_uplift_N = -5"),
            "paper-350.toml:7: [problem] static_uplift_N: static uplift -5 N must be a finite "
            "number from 0 to 1000 N");
  EXPECT_EQ(with_static("static_uplift_N = 1e308"),
            "paper-350.toml:7: [problem] static_uplift_N: static uplift 1e+308 N must be a finite "
            "number from 0 to 1000 N");
  EXPECT_EQ(with_static("static_uplift_N = [[200, 70],\n  [350, -1]]"),
            "paper-350.toml:8: [problem] static_uplift_N: static uplift table: row 2 (350 km/h, "
            "-1 N): the static uplift must be a finite number from 0 to 1000 N");
  EXPECT_EQ(with_static("static_uplift_N = [[350, 70], [200, 80]]"),
            "paper-350.toml:7: [problem] static_uplift_N: static uplift table: row 2 (200 km/h, "
            "80 N): speeds must be strictly ascending (the row before is at 350 km/h)");
  EXPECT_EQ(with_static("static_uplift_N = [[200, 70, 1]]"),
            "paper-350.toml:7: [problem] static_uplift_N row 1 must be 2 numbers [speed_kmh, N], "
            "got 3");
  EXPECT_EQ(with_static("static_uplift_N = [70, 80]"),
            "paper-350.toml:7: [problem] static_uplift_N row 1 must be an array [speed_kmh, N], "
            "got an integer");

  const auto with_rho = [&](const std::string& value) {
    return error_of(replaced(kGood, "window_N = [110, 180]\n",
                             "window_N = [110, 180]\nair_density_kg_m3 = " + value + "\n"));
  };
  const std::string rule =
      "paper-350.toml:9: [problem] air_density_kg_m3 must be from 0.01 to 10 (kg/m^3), got ";
  EXPECT_EQ(with_rho("0"), rule + "0");
  EXPECT_EQ(with_rho("1e-300"), rule + "1e-300");
  EXPECT_EQ(with_rho("-1.2"), rule + "-1.2");
  EXPECT_EQ(with_rho("1e308"), rule + "1e+308");
  EXPECT_EQ(with_rho("nan"),
            "paper-350.toml:9: [problem] air_density_kg_m3 must be a finite number");
  EXPECT_EQ(with_rho("\"1.2\""),
            "paper-350.toml:9: [problem] air_density_kg_m3 must be a number, got a string");
  EXPECT_EQ(error_of(replaced(kGood, "window_N", "air_density = 1.2\nwindow_N")),
            "paper-350.toml:8: [problem] unknown key 'air_density' (did you mean "
            "'air_density_kg_m3'?)");
  EXPECT_EQ(error_of(replaced(kGood, "window_N", "noise_over_speed = \"forse\"\nwindow_N")),
            "paper-350.toml:8: [problem] noise_over_speed \"forse\" is not known (did you mean "
            "'force'?)");
}

TEST(CampaignSpecErrors, MisspeltValuesGetADidYouMean) {
  EXPECT_EQ(error_of(replaced(kGood, "kind = \"model\"", "kind = \"modle\"")),
            "paper-350.toml:11: [evaluator] kind \"modle\" is not known (did you mean 'model'?)");
  EXPECT_EQ(error_of(replaced(kGood, "kind = \"model\"", "kind = \"model\"\ncase = \"papr\"")),
            "paper-350.toml:12: [evaluator] case \"papr\" is not known (did you mean 'paper'?)");
  EXPECT_EQ(error_of(kGood + "[surrogate]\nkernel = \"matern32\"\n"),
            "paper-350.toml:18: [surrogate] kernel \"matern32\" is not known (did you mean "
            "'matern52'?)");
  EXPECT_EQ(error_of(replaced(kGood, "speed_kmh = 350", "speed_kmh = 350\ndirections = [\"dwn\"]")),
            "paper-350.toml:7: [problem] directions: unknown direction 'dwn' (expected downstream "
            "/ knuckle-downstream / down, or upstream / knuckle-upstream / up)");
  // Said without a line before, once the file had been read.
  EXPECT_EQ(error_of(replaced(kGood, "speed_kmh = 350", "speed_kmh = 350\ndirections = [\"up\"]")),
            "paper-350.toml:7: [problem] directions: equalising the uplift needs both running "
            "directions (\"downstream\", \"upstream\"), got only upstream");
}

TEST(CampaignSpecErrors, MissingRequiredKeysNameTheTable) {
  EXPECT_EQ(error_of(replaced(kGood, "static_uplift_N = 80\n", "")),
            "paper-350.toml:4: [problem] missing required key 'static_uplift_N' (the static "
            "contact force in N)");
  EXPECT_EQ(error_of(replaced(kGood, "window_N = [110, 180]\n", "")),
            "paper-350.toml:4: [problem] missing required key 'window_N' (the contact-force "
            "window [min, max] in N), 'window' (\"en50367-ac\") or 'window_table' ([[speed_kmh, "
            "min_N, max_N], ...])");
  EXPECT_EQ(error_of(replaced(kGood, "[evaluator]\nkind = \"model\"\n", "")),
            "paper-350.toml: missing table [evaluator] (it needs kind: \"model\" or \"command\")");
  EXPECT_EQ(error_of(replaced(kGood, "kind = \"model\"", "kind = \"command\"")),
            "paper-350.toml:10: [evaluator] missing required key 'argv' (the command to run, an "
            "array of strings with placeholders such as {angle_deg})");
}

TEST(CampaignSpecErrors, KeysOfAnotherKindAreRefused) {
  EXPECT_EQ(error_of(replaced(kGood, "kind = \"model\"", "kind = \"model\"\ntimeout_s = 60")),
            "paper-350.toml:12: [evaluator] timeout_s applies to kind = \"command\" only");
  EXPECT_EQ(error_of(kGood + "[design]\nkind = \"grid\"\npoints = 5\nseed = 3\n"),
            "paper-350.toml:20: [design] seed applies to kind = \"lhs\" only (\"grid\" is "
            "deterministic)");
}

TEST(CampaignSpecErrors, SlurmAsAnEvaluatorKindPointsToTheExecutor) {
  EXPECT_EQ(error_of(replaced(kGood, "kind = \"model\"", "kind = \"slurm\"")),
            "paper-350.toml:11: [evaluator] kind \"slurm\" is an executor, not an evaluator: use "
            "kind = \"command\" here and [executor] kind = \"slurm\" to run its points as Slurm "
            "jobs");
}

TEST(CampaignSpecErrors, UnknownPlaceholderInArgvIsCaughtWhenReading) {
  const std::string text = replaced(
      kGood, "kind = \"model\"", "kind = \"command\"\nargv = [\"run\", \"--angle={angel_deg}\"]");
  EXPECT_EQ(error_of(text),
            "paper-350.toml:12: [evaluator] command argv[1] '--angle={angel_deg}': unknown "
            "placeholder {angel_deg} (did you mean 'angle_deg'?)");
}

TEST(CampaignSpecErrors, DirectionNamesTakeOnlyTheTwoDirections) {
  const std::string text = replaced(kGood, "kind = \"model\"",
                                    "kind = \"command\"\nargv = [\"run\"]\n"
                                    "direction_names = { downstream = \"d\", upstram = \"u\" }");
  EXPECT_EQ(error_of(text),
            "paper-350.toml:13: [evaluator.direction_names] unknown key 'upstram' (did you mean "
            "'upstream'?)");
}

TEST(CampaignSpecErrors, DirectionNamesMustDiffer) {
  const std::string text =
      replaced(kGood, "kind = \"model\"",
               "kind = \"command\"\nargv = [\"run\", \"{direction}\"]\n"
               "direction_names = { downstream = \"same\", upstream = \"same\" }");
  EXPECT_EQ(error_of(text),
            "paper-350.toml:13: [evaluator] direction_names: downstream and upstream are both "
            "'same': {direction} would not tell the pipeline which one to run");
}

// Without `store`, the name gives the store's file beside the campaign file.
TEST(CampaignSpecErrors, ANameThatCannotNameTheDefaultStoreIsRefused) {
  for (const char* name : {"../../escaped", "sub/x", ".", ".hidden"})
    EXPECT_NE(
        error_of(replaced(kGood, "name = \"paper-350\"", std::string("name = \"") + name + "\""))
            .find("paper-350.toml:2: [campaign] name '"),
        std::string::npos)
        << name;
  EXPECT_EQ(error_of(replaced(kGood, "name = \"paper-350\"", "name = \"sub/x\"\nstore = \"x.db\"")),
            "(no error)");
}

TEST(CampaignSpecErrors, TomlSyntaxErrorsGiveLineAndColumn) {
  const std::string message = error_of(replaced(kGood, "speed_kmh = 350", "speed_kmh = = 350"));
  EXPECT_EQ(message.rfind("paper-350.toml:6:", 0), 0u) << message;
  EXPECT_NE(message.find("TOML syntax error"), std::string::npos) << message;
}

TEST(CampaignSpecErrors, AMissingFileSaysSo) {
  try {
    load_campaign_spec("/nonexistent/campaign.toml");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "campaign file '/nonexistent/campaign.toml' cannot be read: No such file or "
                 "directory");
  }
}

}  // namespace
}  // namespace pantopt::doe
