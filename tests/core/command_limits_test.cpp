#include "pantopt/core/command_limits.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <string>

#include "pantopt/core/command_evaluator.hpp"
#include "pantopt/core/error.hpp"

namespace pantopt {
namespace {

std::string error_of_settings(const CommandSettings& settings) {
  try {
    CommandEvaluator evaluator(settings);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(CommandLimits, TheEvaluatorRefusesWhatTheCampaignFileRefuses) {
  CommandSettings settings;
  settings.argv = {"./pipeline.sh"};
  EXPECT_EQ(error_of_settings(settings), "(no error)");
  settings.result_file = "../victim.txt";
  EXPECT_EQ(error_of_settings(settings),
            "command evaluator: result_file must stay inside the run directory (no '..'), got "
            "'../victim.txt'");
  settings.result_file = "/tmp/victim.txt";
  EXPECT_EQ(error_of_settings(settings),
            "command evaluator: result_file must be a path inside the run directory (relative), "
            "got '/tmp/victim.txt'");
  settings.result_file = "result.json";
  settings.timeout_s = 1e10;  // its deadline would overflow the clock: every attempt timed out
  EXPECT_EQ(error_of_settings(settings),
            "command evaluator: timeout_s must be a number of seconds in (0, 1e+07], got 1e+10");
  settings.timeout_s = kMaxCommandSeconds;
  settings.kill_grace_s = 1e300;
  EXPECT_EQ(error_of_settings(settings),
            "command evaluator: kill_grace_s must be a number of seconds in [0, 1e+07], got "
            "1e+300");
}

TEST(CommandLimits, SecondsMustBeFinite) {
  EXPECT_THROW(check_command_seconds("timeout_s", std::nan(""), false), Error);
  EXPECT_THROW(check_command_seconds("timeout_s", -0.5, true), Error);
  EXPECT_NO_THROW(check_command_seconds("kill_grace_s", 0.0, true));
  EXPECT_THROW(check_command_seconds("timeout_s", 0.0, false), Error);
}

}  // namespace
}  // namespace pantopt
