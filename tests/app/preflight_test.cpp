// Pre-flight checks of `pantopt run` (before the design is spent and before the store is made):
// a missing program or script, a window no contact force meets, and [evaluator] smoke_test; and
// text from pipelines and stores printed to the terminal with control characters escaped.
#include <gtest/gtest.h>

#include <filesystem>

#include "pantopt/core/results_store.hpp"
#include "support/campaign_workspace.hpp"

namespace pantopt::test_support {
namespace {

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

int starts(const CliWorkspace& work) {
  int n = 0;
  for (const auto& call : read_calls(work.file("calls.log"))) n += call.event == "start";
  return n;
}

TEST(Preflight, AMissingScriptIsRefusedBeforeAnyPointRuns) {
  CliWorkspace work;
  CampaignText campaign;
  campaign.script = "missing.py";  // never written
  work.write("truth.toml", campaign.text());
  const CliResult r = work.run({"run", "truth.toml"});
  EXPECT_EQ(r.exit_status, 1) << r.out;
  EXPECT_NE(r.err.find("truth.toml: [evaluator] argv[1]: the script '"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("missing.py' that python3 should run does not exist"), std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(work.file(campaign.store())))
      << "the design was spent on a missing script";
}

TEST(Preflight, AProgramNotOnPathIsRefused) {
  CliWorkspace work;
  CampaignText campaign;
  work.write("truth.toml",
             replaced(campaign.text(), "\"/usr/bin/python3\"", "\"no-such-pantopt-pipeline\""));
  const CliResult r = work.run({"run", "truth.toml"});
  EXPECT_EQ(r.exit_status, 1);
  EXPECT_NE(r.err.find("[evaluator] argv[0]: 'no-such-pantopt-pipeline' was not found on PATH"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(work.file(campaign.store())));
}

TEST(Preflight, AWindowNoContactForceMeetsIsRefused) {
  CliWorkspace work;
  work.write("truth.py", pipeline_script(""));
  CampaignText campaign;
  // EN 50367 upper limit at 350 km/h: 0.00097 * 350^2 + 70 = 188.8 N, below the lower 200 N.
  work.write("truth.toml", replaced(campaign.text(), "window_N = [110, 180]",
                                    "window = \"en50367-ac\"\nwindow_lower_N = 200"));
  const CliResult r = work.run({"run", "truth.toml"});
  EXPECT_EQ(r.exit_status, 1);
  EXPECT_NE(r.err.find("is 200 to 188.825 N at 350 km/h, which no contact force meets"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(starts(work), 0);
  EXPECT_FALSE(std::filesystem::exists(work.file(campaign.store())));
}

// A design whose evaluations no fit could use, whatever they return.
TEST(Preflight, ADesignTheSurrogatesCannotBeFittedToIsRefused) {
  CliWorkspace work;
  work.write("truth.py", pipeline_script(""));
  CampaignText one_angle;
  one_angle.design_angles_deg = "[0]";
  work.write("one.toml", one_angle.text());
  const CliResult r = work.run({"run", "one.toml"});
  EXPECT_EQ(r.exit_status, 1);
  EXPECT_NE(r.err.find("one.toml: [design] the initial design (1 angle(s)): the [surrogate] "
                       "settings cannot fit it: 1 distinct angle(s), and the kriging model of "
                       "each direction needs at least 2; add angles to [design], or choose "
                       "another [surrogate] model (pre-flight check: nothing was evaluated)"),
            std::string::npos)
      << r.err;

  // Quadratic in speed from the design's two speeds: never identified.
  CampaignText quadratic;
  quadratic.speed_kmh = "[300, 350, 400]";
  quadratic.extra_argv = ", \"{speed_kmh}\"";
  work.write("quadratic.toml", quadratic.text() + "\n[surrogate]\nmodel = \"quadratic\"\n");
  const CliResult q = work.run({"run", "quadratic.toml"});
  EXPECT_EQ(q.exit_status, 1);
  EXPECT_NE(q.err.find("quadratic.toml: [design] the initial design (3 angle(s), evaluated at the "
                       "lowest and the highest speed): the [surrogate] settings cannot fit it: "
                       "a quadratic least-squares model over angle and speed needs "
                       "evaluations at three speeds or more"),
            std::string::npos)
      << q.err;
  EXPECT_EQ(starts(work), 0);
  EXPECT_FALSE(std::filesystem::exists(work.file(one_angle.store())));

  // A grid whose spacing is finer than the store's resolution of angles (5e-6 deg / 19).
  CampaignText narrow;
  work.write("narrow.toml",
             replaced(replaced(replaced(narrow.text(), "angle_deg = [-17.0, 17.0]",
                                        "angle_deg = [5, 5.000005]"),
                               "angles_deg = [-17, 0, 17]", "kind = \"grid\"\npoints = 20"),
                      "tolerance_deg = 0.05", "tolerance_deg = 1e-6"));
  const CliResult n = work.run({"run", "narrow.toml"});
  EXPECT_EQ(n.exit_status, 1);
  EXPECT_NE(n.err.find("narrow.toml: [design] the initial design (20 angle(s)): its angles 5 and "
                       "5.00000026"),
            std::string::npos)
      << n.err;
  EXPECT_NE(n.err.find("are one point (the store tells angles apart to 1e-6 deg)"),
            std::string::npos)
      << n.err;

  // Enough angles for a quadratic at one speed: the campaign runs.
  CampaignText three_angles;
  work.write("three.toml", three_angles.text() + "\n[surrogate]\nmodel = \"quadratic\"\n");
  EXPECT_EQ(work.run({"run", "three.toml"}).exit_status, 0);
}

// Every point would run one command: both directions the same uplift.
TEST(Preflight, ACommandNotToldTheDirectionIsRefused) {
  CliWorkspace work;
  work.write("truth.py", pipeline_script(""));
  CampaignText campaign;
  work.write("truth.toml", replaced(campaign.text(), "\"{direction}\", ", ""));
  const CliResult r = work.run({"run", "truth.toml"});
  EXPECT_EQ(r.exit_status, 1);
  EXPECT_NE(r.err.find("truth.toml: [evaluator] neither argv nor env passes {direction} to the "
                       "program"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(starts(work), 0);
  EXPECT_FALSE(std::filesystem::exists(work.file(campaign.store())));
}

// A store path naming a file that is no store (a typo naming the campaign file, say) is refused
// by run and import before the lock file would be made beside it; the file stays as it was.
TEST(Preflight, AStorePathNamingAnotherFileIsRefusedWithoutALockFile) {
  CliWorkspace work;
  work.write("truth.py", pipeline_script(""));
  work.write("notes.txt", "not a store\n");
  CampaignText campaign;
  work.write("truth.toml", replaced(campaign.text(), "store = \"" + campaign.store() + "\"",
                                    "store = \"notes.txt\""));
  work.write("rows.csv", "angle_deg,direction,speed_kmh,uplift_N\n0,downstream,350,10.5\n");
  const std::string refusal =
      "notes.txt: not a pantopt results store: the file is not an SQLite database";
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"run", "truth.toml"}, {"import", "--store", "notes.txt", "rows.csv"}}) {
    SCOPED_TRACE(args[0]);
    const CliResult r = work.run(args);
    EXPECT_EQ(r.exit_status, 1) << r.err;
    EXPECT_NE(r.err.find(refusal), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(work.file("notes.txt.lock")));
    EXPECT_EQ(read_text(work.file("notes.txt")), "not a store\n");
  }
  EXPECT_EQ(starts(work), 0);
}

TEST(Preflight, ASmokeTestStopsAfterOneFailedPoint) {
  CliWorkspace work;
  work.write("truth.py", pipeline_script("sys.exit('no licence for the solver')"));
  CampaignText campaign;
  work.write("truth.toml", replaced(campaign.text(), "kill_grace_s = 1\n",
                                    "kill_grace_s = 1\nsmoke_test = true\n"));
  const CliResult r = work.run({"run", "truth.toml"});
  EXPECT_EQ(r.exit_status, 1);
  EXPECT_NE(r.err.find("[evaluator] smoke_test: the first design point (angle -17 deg, downstream, "
                       "350 km/h) failed: exit code 1: no licence for the solver"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("pantopt run --retry-failed truth.toml"), std::string::npos) << r.err;
  EXPECT_EQ(starts(work), 1) << "the design went on after the smoke test failed";

  // Fixed: the retry evaluates the smoke point again and the campaign goes on to verify.
  work.write("truth.py", pipeline_script(""));
  const CliResult fixed = work.run({"run", "truth.toml", "--retry-failed", "--json"});
  ASSERT_EQ(fixed.exit_status, 0) << fixed.err;
  EXPECT_TRUE(nlohmann::json::parse(fixed.out).at("verified").get<bool>());
}

TEST(TerminalText, ControlCharactersFromPipelinesAndStoresAreEscaped) {
  CliWorkspace work;
  // A reason with an escape sequence and a bell: printed raw, it recolours the terminal.
  work.write("truth.py", pipeline_script("if angle == 0:\n"
                                         "    sys.stderr.write('bad \\x1b[31mred\\x07 end\\n')\n"
                                         "    sys.exit(3)\n"));
  CampaignText campaign;
  campaign.max_evaluations = 6;
  work.write("truth.toml", campaign.text());
  const CliResult r = work.run({"run", "truth.toml"});
  EXPECT_EQ(r.out.find('\x1b'), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("FAILED: exit code 3: bad \\x1b[31mred\\x07 end"), std::string::npos)
      << r.out;
  const CliResult status = work.run({"status", "--store", campaign.store()});
  EXPECT_EQ(status.out.find('\x1b'), std::string::npos) << status.out;
  EXPECT_NE(status.out.find("bad \\x1b[31mred\\x07 end"), std::string::npos) << status.out;

  // A campaign name with a newline is no longer imported (ImportCli); a store an earlier pantopt
  // wrote may hold one: it cannot forge a line of `status`.
  EXPECT_EQ(work.run({"import", "--store", "other.db", "--campaign", "evil\ncampaign 'forged'",
                      paper_table()})
                .exit_status,
            2);
  {
    ResultsStore store(work.file("other.db"));
    Evaluation row;
    row.point = {0.0, Direction::downstream, 350.0};
    row.status = EvaluationStatus::ok;
    row.uplift_N = 10.0;
    store.record_evaluation(
        store.ensure_campaign("evil\ncampaign 'forged'", "an earlier pantopt's import", ""),
        "import", row);
  }
  const CliResult listed = work.run({"status", "--store", "other.db"});
  EXPECT_NE(listed.out.find("campaign 'evil\\x0acampaign 'forged''"), std::string::npos)
      << listed.out;
}

}  // namespace
}  // namespace pantopt::test_support
