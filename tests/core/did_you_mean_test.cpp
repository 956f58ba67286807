#include "pantopt/core/did_you_mean.hpp"

#include <gtest/gtest.h>

namespace pantopt {
namespace {

TEST(EditDistance, CountsInsertionsDeletionsSubstitutionsAndSwaps) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("tolerence_deg", "tolerance_deg"), 1u);
  EXPECT_EQ(edit_distance("ab", "ba"), 1u);  // one swap, not two substitutions
  EXPECT_EQ(edit_distance("max_parralel", "max_parallel"), 2u);
  EXPECT_EQ(edit_distance("Kind", "kind"), 0u);  // case-insensitive
}

TEST(ClosestName, SuggestsOnlyLikelyTypos) {
  const std::vector<std::string> keys = {"criterion", "tolerance_deg", "max_evaluations", "batch"};
  EXPECT_EQ(closest_name("tolerence_deg", keys), "tolerance_deg");
  EXPECT_EQ(closest_name("max_evaluation", keys), "max_evaluations");
  EXPECT_EQ(closest_name("bacth", keys), "batch");
  EXPECT_EQ(closest_name("colour", keys), std::nullopt);
  EXPECT_EQ(closest_name("x", {"y"}), std::nullopt);  // replacing every letter is no typo
}

TEST(ClosestName, SuggestsANameWithTheUnitLeftOffOrAdded) {
  const std::vector<std::string> keys = {"speed_kmh", "static_uplift_N", "window", "window_N"};
  EXPECT_EQ(closest_name("speed", keys), "speed_kmh");
  EXPECT_EQ(closest_name("static_uplift", keys), "static_uplift_N");
  EXPECT_EQ(closest_name("window_limits_N", keys), "window");
  EXPECT_EQ(closest_name("sp", keys), std::nullopt);  // too short to say
}

TEST(NameHint, SaysDidYouMeanOrListsTheNames) {
  EXPECT_EQ(name_hint("comand", {"model", "command"}), " (did you mean 'command'?)");
  EXPECT_EQ(name_hint("zzzzzz", {"model", "command"}), " (expected one of: model, command)");
}

}  // namespace
}  // namespace pantopt
