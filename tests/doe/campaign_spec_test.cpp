#include "pantopt/doe/campaign/campaign_spec.hpp"

#include <gtest/gtest.h>

#include "pantopt/doe/campaign_setup.hpp"
#include "pantopt/pantograph/model_evaluator.hpp"
#include "support/scratch_dir.hpp"

namespace pantopt::doe {
namespace {

const char* kMinimal = R"(
[campaign]
name = "mini"

[problem]
angle_deg = [-10, 10]
speed_kmh = 300
static_uplift_N = 70
window_N = [100, 170]

[evaluator]
kind = "model"
)";

TEST(CampaignSpec, TheIssueExampleParsesAsWritten) {
  const std::string dir = PANTOPT_CAMPAIGN_TEST_DIR;
  const CampaignSpec spec = load_campaign_spec(dir + "/issue-example.toml");
  EXPECT_EQ(spec.name, "truth-paper");
  EXPECT_EQ(spec.campaign_dir, dir);
  EXPECT_EQ(spec.store_path, dir + "/truth-paper.db");
  EXPECT_EQ(spec.work_dir, dir + "/truth-paper.work");
  EXPECT_EQ(spec.problem.angle_min_deg, -17.0);
  EXPECT_EQ(spec.problem.angle_max_deg, 17.0);
  EXPECT_EQ(spec.problem.directions,
            (std::vector<Direction>{Direction::downstream, Direction::upstream}));
  EXPECT_EQ(spec.problem.speeds_kmh, std::vector<double>{350.0});
  EXPECT_EQ(spec.problem.static_uplift.at(350.0), 80.0);
  EXPECT_TRUE(spec.problem.static_uplift.is_constant());
  EXPECT_EQ(spec.problem.window.describe(), "fixed 110-180 N");
  ASSERT_EQ(spec.evaluator.kind, EvaluatorKind::command);
  const CommandSettings& command = spec.evaluator.command;
  ASSERT_EQ(command.argv.size(), 11u);
  EXPECT_EQ(command.argv[1], "{campaign_dir}/truth.py");
  EXPECT_EQ(command.argv[10], "{speed_kmh}");
  EXPECT_EQ(command.direction_names[index(Direction::downstream)], "down");
  EXPECT_EQ(command.direction_names[index(Direction::upstream)], "up");
  EXPECT_EQ(command.timeout_s, 600.0);
  EXPECT_EQ(command.retries, 0);
  EXPECT_EQ(command.campaign_dir, dir);
  EXPECT_EQ(spec.executor.max_parallel, 1);
  EXPECT_EQ(spec.design.kind, DesignKind::explicit_angles);
  EXPECT_EQ(spec.design.angles_deg, (std::vector<double>{-17.0, 0.0, 17.0}));
  EXPECT_EQ(spec.refine.tolerance_deg, 0.05);
  EXPECT_EQ(spec.refine.max_evaluations, 30);
  EXPECT_EQ(spec.refine.criterion, doe::RefineCriterion::expected_feasibility);
  EXPECT_NE(spec.text.find("truth-paper"), std::string::npos);
  EXPECT_EQ(spec.text_hash.size(), 16u);
}

TEST(CampaignSpec, ThePaperCampaignFileParses) {
  const CampaignSpec spec =
      load_campaign_spec(std::string(PANTOPT_DATA_DIR) + "/campaigns/paper-350.toml");
  EXPECT_EQ(spec.name, "paper-350");
  EXPECT_EQ(spec.evaluator.kind, EvaluatorKind::model);
  EXPECT_EQ(spec.evaluator.model_case, "paper");
  EXPECT_TRUE(spec.evaluator.model_parameters.empty());
  // The fingerprint is the built-in model's own, so stored results match what it evaluates.
  EXPECT_EQ(make_evaluator(spec.evaluator)->fingerprint(),
            pantograph::make_model_evaluator("")->fingerprint());
  EXPECT_EQ(make_evaluator(spec.evaluator)->fingerprint().rfind("model:", 0), 0u);
  EXPECT_EQ(spec.design.angles_deg, (std::vector<double>{-17.0, 0.0, 17.0}));
  EXPECT_EQ(spec.problem.speeds_kmh, std::vector<double>{350.0});
  EXPECT_EQ(spec.problem.static_uplift.at(350.0), 80.0);
  EXPECT_TRUE(spec.problem.static_uplift.is_constant());
  const WindowLimits limits = spec.problem.window.limits_at(350.0);
  EXPECT_EQ(limits.min_N, 110.0);
  EXPECT_EQ(limits.max_N, 180.0);
  EXPECT_EQ(spec.refine.tolerance_deg, 0.05);
  EXPECT_EQ(spec.refine.max_evaluations, 30);
  EXPECT_EQ(std::filesystem::path(spec.store_path).filename(), "paper-350.db");
}

TEST(CampaignSpec, DefaultsFillWhatTheFileLeavesOut) {
  const CampaignSpec spec = parse_campaign_spec(kMinimal, "mini.toml", "/studies/a");
  EXPECT_EQ(spec.campaign_dir, "/studies/a");
  EXPECT_EQ(spec.store_path, "/studies/a/mini.db");
  EXPECT_EQ(spec.work_dir, "/studies/a/mini.work");
  EXPECT_EQ(spec.problem.directions.size(), 2u);
  EXPECT_EQ(spec.evaluator.model_case, "paper");
  EXPECT_EQ(spec.executor.max_parallel, 1);
  EXPECT_EQ(spec.design.kind, DesignKind::grid);
  EXPECT_EQ(spec.design.points, 3);
  EXPECT_EQ(spec.refine.criterion, doe::RefineCriterion::expected_feasibility);
  EXPECT_EQ(spec.refine.tolerance_deg, 0.05);
  EXPECT_EQ(spec.refine.max_evaluations, 30);
  EXPECT_EQ(spec.refine.batch, 1);
  EXPECT_EQ(spec.surrogate.kind, surrogate::ModelKind::kriging);
  EXPECT_TRUE(spec.surrogate.choose_kernel);  // kernel "auto"
  EXPECT_EQ(spec.surrogate.trend, surrogate::TrendKind::constant);
  EXPECT_EQ(spec.surrogate.nugget, surrogate::NuggetMode::automatic);
}

TEST(CampaignSpec, TheDefaultBudgetIsThirtyPerSpeed) {
  std::string text = kMinimal;
  text.replace(text.find("speed_kmh = 300"), std::string("speed_kmh = 300").size(),
               "speed_kmh = [200, 300, 400]");
  EXPECT_EQ(parse_campaign_spec(text, "mini.toml", "/studies/a").refine.max_evaluations, 90);
  text += "[refine]\nmax_evaluations = 40\n";  // a budget given is the campaign's, all speeds
  EXPECT_EQ(parse_campaign_spec(text, "mini.toml", "/studies/a").refine.max_evaluations, 40);
}

TEST(CampaignSpec, ReadsEveryKey) {
  const char* text = R"(
[campaign]
name = "full"
store = "../results/full.sqlite"
work_dir = "runs"

[problem]
angle_deg = [-5.5, 12]
directions = ["knuckle-upstream", "down"]
speed_kmh = [250, 300.5, 350]
static_uplift_N = 75.5
window = "en50367-ac"
window_lower_N = 95
air_density_kg_m3 = 1.18

[evaluator]
kind = "command"
argv = ["pipeline", "--at={angle_deg}", "{direction}", "{speed_kmh}", "{run_dir}", "{point_id}"]
direction_names = { upstream = "U" }
timeout_s = 7200.5
kill_grace_s = 2
retries = 3
env = { OMP_NUM_THREADS = "4", CASE_DIR = "{campaign_dir}/case" }
result_file = "out/result.json"

[executor]
kind = "local"
max_parallel = 2

[design]
kind = "lhs"
points = 7
seed = 42

[refine]
criterion = "contour-improvement"
tolerance_deg = 0.1
max_evaluations = 12
batch = 3

[surrogate]
model = "quadratic"
kernel = "gaussian"
trend = "linear"
nugget = 1e-6
)";
  const CampaignSpec spec = parse_campaign_spec(text, "full.toml", "/s/b/");
  EXPECT_EQ(spec.campaign_dir, "/s/b");
  EXPECT_EQ(spec.store_path, "/s/results/full.sqlite");
  EXPECT_EQ(spec.work_dir, "/s/b/runs");
  EXPECT_EQ(spec.problem.angle_min_deg, -5.5);
  EXPECT_EQ(spec.problem.angle_max_deg, 12.0);
  EXPECT_EQ(spec.problem.directions,
            (std::vector<Direction>{Direction::upstream, Direction::downstream}));
  EXPECT_EQ(spec.problem.speeds_kmh, (std::vector<double>{250.0, 300.5, 350.0}));
  EXPECT_EQ(spec.problem.static_uplift.at(350.0), 75.5);
  EXPECT_TRUE(spec.problem.static_uplift.is_constant());
  EXPECT_EQ(spec.problem.window.kind(), ContactWindow::Kind::en50367_ac);
  EXPECT_EQ(spec.problem.window.limits_at(300.0).min_N, 95.0);
  EXPECT_EQ(spec.problem.air_density_kg_m3, 1.18);
  const CommandSettings& c = spec.evaluator.command;
  EXPECT_EQ(c.argv[1], "--at={angle_deg}");
  EXPECT_EQ(c.direction_names[0], "downstream");
  EXPECT_EQ(c.direction_names[1], "U");
  EXPECT_EQ(c.timeout_s, 7200.5);
  EXPECT_EQ(c.kill_grace_s, 2.0);
  EXPECT_EQ(c.retries, 3);
  EXPECT_EQ(c.env.at("OMP_NUM_THREADS"), "4");
  EXPECT_EQ(c.env.at("CASE_DIR"), "{campaign_dir}/case");
  EXPECT_EQ(c.result_file, "out/result.json");
  EXPECT_EQ(spec.executor.max_parallel, 2);
  EXPECT_EQ(spec.design.kind, DesignKind::lhs);
  EXPECT_EQ(spec.design.points, 7);
  EXPECT_EQ(spec.design.seed, 42u);
  EXPECT_EQ(spec.refine.criterion, doe::RefineCriterion::contour_improvement);
  EXPECT_EQ(spec.refine.tolerance_deg, 0.1);
  EXPECT_EQ(spec.refine.max_evaluations, 12);
  EXPECT_EQ(spec.refine.batch, 3);
  EXPECT_EQ(spec.surrogate.kind, surrogate::ModelKind::quadratic);
  EXPECT_FALSE(spec.surrogate.choose_kernel);
  EXPECT_EQ(spec.surrogate.kernel, surrogate::KernelKind::gaussian);
  EXPECT_EQ(spec.surrogate.trend, surrogate::TrendKind::linear);
  EXPECT_EQ(spec.surrogate.nugget, surrogate::NuggetMode::fixed);
  EXPECT_EQ(spec.surrogate.nugget_value, 1e-6);
}

TEST(CampaignSpec, BatchDefaultsToOneWaveOfMaxParallelAndStoreToTheName) {
  std::string text = kMinimal;
  text += "[executor]\nmax_parallel = 4\n[surrogate]\nnugget = \"estimated\"\n";
  const CampaignSpec spec = parse_campaign_spec(text, "mini.toml", "/x");
  EXPECT_EQ(spec.refine.batch, 2);  // two angles, each in both directions: 4 evaluations
  EXPECT_EQ(spec.surrogate.nugget, surrogate::NuggetMode::estimated);
}

TEST(CampaignSpec, NamedWindowsAndOtherDesigns) {
  std::string text = kMinimal;
  text.replace(text.find("window_N = [100, 170]"), 21, "window = \"en50367-ac\"");
  text += "[design]\nkind = \"sobol\"\npoints = 8\n";
  const CampaignSpec spec = parse_campaign_spec(text, "mini.toml", "/x");
  EXPECT_EQ(spec.problem.window.describe(), "EN 50367 AC rule, lower 110 N");
  EXPECT_EQ(spec.design.kind, DesignKind::sobol);
  EXPECT_EQ(spec.design.points, 8);
}

TEST(CampaignSpec, AirDensityDefaultsToTheStandardAtmosphere) {
  const CampaignSpec spec = parse_campaign_spec(kMinimal, "mini.toml", "/x");
  EXPECT_EQ(spec.problem.air_density_kg_m3, 1.225);
  EXPECT_EQ(campaign_problem(spec, 300.0).air_density_kg_m3, 1.225);
}

// The noise over speed: force (constant in N) unless the file says coefficient; the problem at
// every speed carries it.
TEST(CampaignSpec, NoiseOverSpeedIsForceUnlessGiven) {
  const CampaignSpec plain = parse_campaign_spec(kMinimal, "mini.toml", "/x");
  EXPECT_EQ(plain.problem.noise_over_speed, SpeedNoise::force);
  EXPECT_EQ(campaign_problem(plain, 300.0).noise_over_speed, SpeedNoise::force);
  std::string text = kMinimal;
  text.replace(text.find("window_N = [100, 170]"), 21,
               "window_N = [100, 170]\nnoise_over_speed = \"coefficient\"");
  const CampaignSpec spec = parse_campaign_spec(text, "mini.toml", "/x");
  EXPECT_EQ(spec.problem.noise_over_speed, SpeedNoise::coefficient);
  EXPECT_EQ(campaign_problem(spec, 250.0).noise_over_speed, SpeedNoise::coefficient);
}

// A window table and a static-uplift table over speed, interpolated by campaign_problem() at each
// speed (the runner's problem there), the nearest row held outside the tables.
TEST(CampaignSpec, WindowAndStaticUpliftTablesOverSpeed) {
  std::string text = kMinimal;
  text.replace(text.find("window_N = [100, 170]"), 21,
               "window_table = [[200, 110, 160], [300, 110, 175],\n"
               "                [400, 110, 180]]\n"
               "air_density_kg_m3 = 1.1");
  text.replace(text.find("static_uplift_N = 70"), 20, "static_uplift_N = [[200, 70], [350, 80]]");
  text.replace(text.find("speed_kmh = 300"), 15, "speed_kmh = [250, 350, 420]");
  const CampaignSpec spec = parse_campaign_spec(text, "mini.toml", "/x");
  EXPECT_EQ(spec.problem.window.kind(), ContactWindow::Kind::table);
  EXPECT_EQ(spec.problem.window.describe(),
            "table over 200-400 km/h, 3 rows (200=110:160, 300=110:175, 400=110:180 N)");
  EXPECT_FALSE(spec.problem.static_uplift.is_constant());
  EXPECT_EQ(spec.problem.static_uplift.describe(),
            "table over 200-350 km/h, 2 rows (200=70, 350=80 N)");
  EXPECT_EQ(spec.problem.air_density_kg_m3, 1.1);

  const CampaignProblem at_250 = campaign_problem(spec, 250.0);
  EXPECT_DOUBLE_EQ(at_250.window.min_N, 110.0);
  EXPECT_DOUBLE_EQ(at_250.window.max_N, 167.5);  // halfway between 160 and 175
  EXPECT_FALSE(at_250.window.extrapolated);
  EXPECT_NEAR(at_250.static_uplift_N, 70.0 + 10.0 * 50.0 / 150.0, 1e-12);
  EXPECT_EQ(at_250.air_density_kg_m3, 1.1);
  const CampaignProblem at_350 = campaign_problem(spec, 350.0);
  EXPECT_DOUBLE_EQ(at_350.window.max_N, 177.5);
  EXPECT_DOUBLE_EQ(at_350.static_uplift_N, 80.0);
  const CampaignProblem at_420 = campaign_problem(spec, 420.0);  // beyond both tables: held
  EXPECT_DOUBLE_EQ(at_420.window.max_N, 180.0);
  EXPECT_TRUE(at_420.window.extrapolated);
  EXPECT_DOUBLE_EQ(at_420.static_uplift_N, 80.0);
}

TEST(CampaignSpec, ModelParametersResolveAgainstTheFile) {
  std::string text = kMinimal;
  text.replace(text.find("kind = \"model\""), 14,
               "kind = \"model\"\nparameters = \"../models/reduced-350.toml\"");
  const CampaignSpec spec =
      parse_campaign_spec(text, "mini.toml", std::string(PANTOPT_DATA_DIR) + "/campaigns");
  EXPECT_EQ(spec.evaluator.model_parameters,
            std::string(PANTOPT_DATA_DIR) + "/models/reduced-350.toml");
  EXPECT_EQ(make_evaluator(spec.evaluator)->fingerprint(),
            pantograph::make_model_evaluator(spec.evaluator.model_parameters)->fingerprint());
}

TEST(CampaignSpec, RelativePathsFollowTheFileNotTheWorkingDirectory) {
  test_support::ScratchDir dir;
  const std::string file = dir.write("sub/study.toml", kMinimal);
  const CampaignSpec spec = load_campaign_spec(file);
  EXPECT_EQ(spec.campaign_dir, (dir.path() / "sub").string());
  EXPECT_EQ(spec.store_path, (dir.path() / "sub" / "mini.db").string());
}

TEST(CampaignSpec, FingerprintDependsOnWhatDecidesResultsOnly) {
  const std::string dir = PANTOPT_CAMPAIGN_TEST_DIR;
  CampaignSpec spec = load_campaign_spec(dir + "/issue-example.toml");
  const std::string base = make_evaluator(spec.evaluator)->fingerprint();
  EXPECT_EQ(base.rfind("command:", 0), 0u);
  spec.evaluator.command.timeout_s = 5;
  spec.evaluator.command.retries = 2;
  spec.evaluator.command.campaign_dir = "/elsewhere";
  EXPECT_EQ(make_evaluator(spec.evaluator)->fingerprint(), base);
  spec.evaluator.command.direction_names[1] = "upstream";
  EXPECT_NE(make_evaluator(spec.evaluator)->fingerprint(), base);
}

}  // namespace
}  // namespace pantopt::doe
