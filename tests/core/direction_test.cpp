#include "pantopt/core/direction.hpp"

#include <gtest/gtest.h>

#include "pantopt/core/design_point.hpp"
#include "pantopt/core/error.hpp"

namespace pantopt {

TEST(Direction, AcceptsTheSpellingsOfStudiesAndPrintsCanonicalNames) {
  for (const char* text : {"downstream", "knuckle-downstream", "Knuckle_Downstream", "down", "KD"})
    EXPECT_EQ(parse_direction(text), Direction::downstream) << text;
  for (const char* text : {"upstream", "knuckle-upstream", "UP", "u", "ku"})
    EXPECT_EQ(parse_direction(text), Direction::upstream) << text;
  EXPECT_EQ(to_string(Direction::downstream), "downstream");
  EXPECT_EQ(to_string(Direction::upstream), "upstream");
}

TEST(Direction, RejectsUnknownTextNamingIt) {
  try {
    parse_direction("sideways");
    FAIL() << "no exception";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'sideways'"), std::string::npos);
  }
}

TEST(DesignPoint, KeyIsCanonicalAndSeparatesNoBaffleFromZero) {
  DesignPoint a{4.75, Direction::upstream, 350.0};
  DesignPoint b{4.7500000001, Direction::upstream, 350.0000000001};
  EXPECT_EQ(a.key(), b.key());
  DesignPoint zero{0.0, Direction::upstream, 350.0};
  DesignPoint none{std::nullopt, Direction::upstream, 350.0};
  EXPECT_NE(zero.key(), none.key());
  DesignPoint negative_zero{-0.0, Direction::upstream, 350.0};
  EXPECT_EQ(zero.key(), negative_zero.key());
}

}  // namespace pantopt
