// `pantopt run` with a campaign file it cannot use: a mistake in the file is exit status 1 with
// file:line and a suggestion; a file that does not exist is a usage error, exit status 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "support/campaign_workspace.hpp"

namespace pantopt::test_support {
namespace {

TEST(CampaignFileErrors, UnknownKeyNamesFileLineAndTheNearestKey) {
  CliWorkspace work;
  std::string text = CampaignText().text();
  const std::string key = "tolerance_deg";
  const auto at = text.find(key);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, key.size(), "tolerence_deg");
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
  work.write("typo.toml", text);

  const CliResult r = work.run({"run", "typo.toml", "--json"});
  EXPECT_EQ(r.exit_status, 1) << r.err;
  EXPECT_NE(r.err.find("typo.toml:" + std::to_string(line) + ":"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("unknown key 'tolerence_deg' (did you mean 'tolerance_deg'?)"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_FALSE(std::filesystem::exists(work.file("truth.db"))) << "a refused file made a store";
}

TEST(CampaignFileErrors, MissingFileIsAUsageError) {
  CliWorkspace work;
  const CliResult r = work.run({"run", "absent.toml"});
  EXPECT_EQ(r.exit_status, 2) << r.err;
  EXPECT_NE(r.err.find("absent.toml"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace pantopt::test_support
