// Campaign-file values that would let a pipeline escape its run directory or overflow a clock,
// refused when the file is read, with the file, line, table and key.
#include <gtest/gtest.h>

#include "pantopt/core/error.hpp"
#include "pantopt/doe/campaign/campaign_spec.hpp"

namespace pantopt::doe {
namespace {

// [evaluator] starts at line 9; the line under test is line 11.
std::string command_campaign(const std::string& line) {
  return "[campaign]\n"                                    // 1
         "name = \"limits\"\n"                             // 2
         "[problem]\n"                                     // 3
         "angle_deg = [-17, 17]\n"                         // 4
         "speed_kmh = 350\n"                               // 5
         "static_uplift_N = 80\n"                          // 6
         "window_N = [110, 180]\n"                         // 7
         "\n"                                              // 8
         "[evaluator]\n"                                   // 9
         "kind = \"command\"\n"                            // 10
         + line + "\n" +                                   // 11
         "argv = [\"./pipeline.sh\", \"{angle_deg}\"]\n";  // 12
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

}  // namespace
}  // namespace pantopt::doe
