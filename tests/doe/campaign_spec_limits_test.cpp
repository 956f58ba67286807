// Campaign-file values that would let a pipeline escape its run directory or overflow a clock,
// refused when the file is read, with the file, line, table and key.
#include <gtest/gtest.h>

#include "pantopt/core/error.hpp"
#include "pantopt/doe/campaign/campaign_spec.hpp"

namespace pantopt::doe {
namespace {

// [evaluator] starts at line 9; the line under test is line 11.
std::string command_campaign(const std::string& line) {
  return "[campaign]\n"                                                     // 1
         "name = \"limits\"\n"                                              // 2
         "[problem]\n"                                                      // 3
         "angle_deg = [-17, 17]\n"                                          // 4
         "speed_kmh = 350\n"                                                // 5
         "static_uplift_N = 80\n"                                           // 6
         "window_N = [110, 180]\n"                                          // 7
         "\n"                                                               // 8
         "[evaluator]\n"                                                    // 9
         "kind = \"command\"\n"                                             // 10
         + line + "\n" +                                                    // 11
         "argv = [\"./pipeline.sh\", \"{angle_deg}\", \"{direction}\"]\n";  // 12
}

std::string error_of(const std::string& text) {
  try {
    parse_campaign_spec(text, "limits.toml", "/studies");
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(CampaignSpecLimits, AResultFileOutsideTheRunDirectoryIsRefused) {
  EXPECT_EQ(error_of(command_campaign("result_file = \"../../victim.txt\"")),
            "limits.toml:11: [evaluator] result_file must stay inside the run directory (no "
            "'..'), got '../../victim.txt'");
  EXPECT_EQ(error_of(command_campaign("result_file = \"out/../../x.json\"")),
            "limits.toml:11: [evaluator] result_file must stay inside the run directory (no "
            "'..'), got 'out/../../x.json'");
  EXPECT_EQ(error_of(command_campaign("result_file = \"/etc/passwd\"")),
            "limits.toml:11: [evaluator] result_file must be a path inside the run directory "
            "(relative), got '/etc/passwd'");
  EXPECT_EQ(error_of(command_campaign("result_file = \"\"")),
            "limits.toml:11: [evaluator] result_file must name a file");
  EXPECT_EQ(error_of(command_campaign("result_file = \"out/result.json\"")), "(no error)");
}

TEST(CampaignSpecLimits, TimesBeyondWhatTheClockHoldsAreRefused) {
  EXPECT_EQ(error_of(command_campaign("timeout_s = 1e10")),
            "limits.toml:11: [evaluator] timeout_s must be a number of seconds in (0, 1e+07], got "
            "1e+10");
  EXPECT_EQ(error_of(command_campaign("timeout_s = 0")),
            "limits.toml:11: [evaluator] timeout_s must be a number of seconds in (0, 1e+07], got "
            "0");
  EXPECT_EQ(error_of(command_campaign("kill_grace_s = -1")),
            "limits.toml:11: [evaluator] kill_grace_s must be a number of seconds in [0, 1e+07], "
            "got -1");
  EXPECT_EQ(error_of(command_campaign("timeout_s = 1e7")), "(no error)");
}

// The model campaign with one more table at the end: line 10 is its first key.
std::string model_campaign(const std::string& table) {
  return "[campaign]\n"             // 1
         "name = \"limits\"\n"      // 2
         "[problem]\n"              // 3
         "angle_deg = [-17, 17]\n"  // 4
         "speed_kmh = 350\n"        // 5
         "static_uplift_N = 80\n"   // 6
         "window_N = [110, 180]\n"  // 7
         "[evaluator]\n"            // 8
         "kind = \"model\"\n" +     // 9
         table;                     // 10...
}

TEST(CampaignSpecLimits, IntegersOutsideTheirRangeNameTheRange) {
  EXPECT_EQ(error_of(model_campaign("[executor]\nmax_parallel = 4294967297\n")),
            "limits.toml:11: [executor] max_parallel must be between 1 and 2147483647, got "
            "4294967297");
  EXPECT_EQ(error_of(model_campaign("[design]\nkind = \"grid\"\npoints = 2000000\n")),
            "limits.toml:12: [design] points must be between 2 and 10000, got 2000000");
  EXPECT_EQ(error_of(model_campaign("[refine]\nmax_evaluations = 1000000\n")),
            "limits.toml:11: [refine] max_evaluations must be between 0 and 100000, got 1000000");
  EXPECT_EQ(error_of(model_campaign("[refine]\nbatch = 0\n")),
            "limits.toml:11: [refine] batch must be between 1 and 1024, got 0");
  EXPECT_EQ(error_of(model_campaign("[design]\nkind = \"sobol\"\npoints = 10000\n")), "(no error)");
  // The default batch, half of max_parallel, stays inside the range an explicit one must keep.
  const auto batch_of = [](const std::string& executor) {
    return parse_campaign_spec(model_campaign(executor), "limits.toml", "/studies").refine.batch;
  };
  EXPECT_EQ(batch_of("[executor]\nmax_parallel = 10000\n"), 1024);
  EXPECT_EQ(batch_of("[executor]\nmax_parallel = 9\n"), 4);
  EXPECT_EQ(batch_of("[executor]\nmax_parallel = 1\n"), 1);
}

TEST(CampaignSpecLimits, ACampaignNameWithControlCharactersIsRefused) {
  std::string text = model_campaign("");
  const std::string escape = "name = \"limits\\u001b[31m\"";
  text.replace(text.find("name = \"limits\""), std::string("name = \"limits\"").size(), escape);
  EXPECT_EQ(error_of(text),
            "limits.toml:2: [campaign] name must not hold control characters (newlines, tabs, "
            "escapes)");
  text = model_campaign("");
  text.replace(text.find("name = \"limits\""), std::string("name = \"limits\"").size(),
               "name = \"two\\nlines\"");
  EXPECT_NE(error_of(text).find("control characters"), std::string::npos);
}

}  // namespace
}  // namespace pantopt::doe
