// [surrogate] in a campaign file: the names it accepts are the surrogate layer's tables, and its
// nugget values follow the same rule as `pantopt fit --nugget` (tests/app/fit_cli_test.cpp):
// surrogate::validate().
#include <gtest/gtest.h>

#include "pantopt/core/error.hpp"
#include "pantopt/doe/campaign/campaign_spec.hpp"
#include "pantopt/doe/campaign_setup.hpp"
#include "pantopt/surrogate/surrogate_options.hpp"

namespace pantopt::doe {
namespace {

// Lines 1-12; [surrogate] starts on line 13.
const std::string kBase =
    "[campaign]\n"             // 1
    "name = \"s\"\n"           // 2
    "[problem]\n"              // 3
    "angle_deg = [-17, 17]\n"  // 4
    "speed_kmh = 350\n"        // 5
    "static_uplift_N = 80\n"   // 6
    "window_N = [110, 180]\n"  // 7
    "[evaluator]\n"            // 8
    "kind = \"model\"\n"       // 9
    "[refine]\n"               // 10
    "tolerance_deg = 0.02\n"   // 11
    "batch = 2\n"              // 12
    "[surrogate]\n";           // 13

CampaignSpec parsed(const std::string& surrogate_lines) {
  return parse_campaign_spec(kBase + surrogate_lines, "s.toml", "/studies");
}

std::string error_of(const std::string& surrogate_lines) {
  try {
    parsed(surrogate_lines);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(CampaignSpecSurrogate, EveryNameOfTheSurrogateTablesIsAccepted) {
  for (const std::string& name : surrogate::model_names())
    EXPECT_EQ(surrogate::to_string(parsed("model = \"" + name + "\"\n").surrogate.kind), name);
  for (const std::string& name : surrogate::kernel_setting_names())
    EXPECT_EQ(surrogate::kernel_setting(parsed("kernel = \"" + name + "\"\n").surrogate), name);
  for (const std::string& name : surrogate::trend_names())
    EXPECT_EQ(surrogate::to_string(parsed("trend = \"" + name + "\"\n").surrogate.trend), name);
  for (const std::string& name : surrogate::nugget_setting_names())
    EXPECT_EQ(surrogate::nugget_setting(parsed("nugget = \"" + name + "\"\n").surrogate), name);
}

TEST(CampaignSpecSurrogate, DefaultsAreTheSurrogateLayersUserDefaults) {
  const surrogate::SurrogateOptions options = parsed("").surrogate;
  const surrogate::SurrogateOptions defaults = surrogate::user_defaults();
  EXPECT_EQ(options.kind, defaults.kind);
  EXPECT_EQ(options.choose_kernel, defaults.choose_kernel);
  EXPECT_EQ(options.kernel, defaults.kernel);
  EXPECT_EQ(options.trend, defaults.trend);
  EXPECT_EQ(options.nugget, defaults.nugget);
  EXPECT_EQ(options.starts, defaults.starts);
}

// The same values as FitCli.NuggetValuesFollowTheSurrogateRule: 0 and positive numbers are fixed
// nuggets, negative ones are refused.
TEST(CampaignSpecSurrogate, NuggetValuesFollowTheSurrogateRule) {
  for (const std::string value : {"0", "0.0", "1e-6", "2.5"}) {
    SCOPED_TRACE(value);
    const CampaignSpec spec = parsed("nugget = " + value + "\n");
    EXPECT_EQ(spec.surrogate.nugget, surrogate::NuggetMode::fixed);
    EXPECT_EQ(spec.surrogate.nugget_value, std::stod(value));
  }
  EXPECT_EQ(error_of("nugget = -1\n"),
            "s.toml:14: [surrogate] the fixed nugget must be a finite number >= 0, got -1");
  EXPECT_EQ(error_of("nugget = -1e-9\n"),
            "s.toml:14: [surrogate] the fixed nugget must be a finite number >= 0, got -1e-09");
  EXPECT_EQ(error_of("nugget = inf\n"), "s.toml:14: [surrogate] nugget must be a finite number");
  EXPECT_EQ(error_of("nugget = true\n"),
            "s.toml:14: [surrogate] nugget must be \"none\", \"estimated\", \"auto\" or a number "
            "(a fixed nugget), got a boolean");
  EXPECT_EQ(error_of("nugget = \"1e-6\"\n"),
            "s.toml:14: [surrogate] nugget \"1e-6\" is not known (expected one of: none, "
            "estimated, auto)");
}

// campaign_problem() hands the file's settings on as they are (no copies field by field).
TEST(CampaignSpecSurrogate, TheCampaignProblemCarriesTheFilesSettings) {
  const CampaignSpec spec = parsed("kernel = \"gaussian\"\ntrend = \"linear\"\nnugget = 0\n");
  const CampaignProblem problem = campaign_problem(spec, 350.0);
  EXPECT_EQ(problem.surrogate.kernel, surrogate::KernelKind::gaussian);
  EXPECT_FALSE(problem.surrogate.choose_kernel);
  EXPECT_EQ(problem.surrogate.trend, surrogate::TrendKind::linear);
  EXPECT_EQ(problem.surrogate.nugget, surrogate::NuggetMode::fixed);
  EXPECT_EQ(problem.surrogate.nugget_value, 0.0);
  EXPECT_EQ(problem.refine.tolerance_deg, 0.02);
  EXPECT_EQ(problem.refine.batch, 2);
  EXPECT_EQ(problem.refine.max_evaluations, 30);
}

}  // namespace
}  // namespace pantopt::doe
