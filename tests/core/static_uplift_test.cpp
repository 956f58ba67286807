#include "pantopt/core/static_uplift.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "pantopt/core/error.hpp"

namespace pantopt {
namespace {

std::string error_of(const std::string& text) {
  try {
    StaticUplift::parse(text);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(StaticUplift, ConstantIsTheSameAtEverySpeed) {
  const StaticUplift s = StaticUplift::parse("80");
  EXPECT_TRUE(s.is_constant());
  EXPECT_TRUE(s.rows().empty());
  for (double v : {0.0, 200.0, 350.0, 500.0}) {
    EXPECT_DOUBLE_EQ(s.at(v), 80.0);
    EXPECT_FALSE(s.extrapolates(v));
  }
  EXPECT_EQ(s.describe(), "80 N");
  EXPECT_EQ(StaticUplift::parse("72.5").describe(), "72.5 N");
  EXPECT_DOUBLE_EQ(StaticUplift::parse("0").at(350.0), 0.0);  // zero is allowed
}

TEST(StaticUplift, TableInterpolatesBetweenRowsAndHoldsTheNearestRowOutside) {
  const StaticUplift s = StaticUplift::parse("200=70,350=80,400=76");
  EXPECT_FALSE(s.is_constant());
  ASSERT_EQ(s.rows().size(), 3u);
  EXPECT_EQ(s.describe(), "table over 200-400 km/h, 3 rows (200=70, 350=80, 400=76 N)");
  EXPECT_DOUBLE_EQ(s.at(200.0), 70.0);
  EXPECT_DOUBLE_EQ(s.at(350.0), 80.0);
  EXPECT_DOUBLE_EQ(s.at(400.0), 76.0);
  EXPECT_DOUBLE_EQ(s.at(275.0), 75.0);
  EXPECT_NEAR(s.at(300.0), 70.0 + 10.0 * 100.0 / 150.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.at(375.0), 78.0);
  EXPECT_FALSE(s.extrapolates(200.0));
  EXPECT_FALSE(s.extrapolates(300.0));
  EXPECT_FALSE(s.extrapolates(400.0));
  // Outside: held.
  EXPECT_DOUBLE_EQ(s.at(100.0), 70.0);
  EXPECT_TRUE(s.extrapolates(100.0));
  EXPECT_DOUBLE_EQ(s.at(450.0), 76.0);
  EXPECT_TRUE(s.extrapolates(450.0));

  const StaticUplift one = StaticUplift::table({{300.0, 75.0}});
  EXPECT_EQ(one.describe(), "table at 300 km/h, 1 row (300=75 N)");
  EXPECT_DOUBLE_EQ(one.at(350.0), 75.0);
  EXPECT_TRUE(one.extrapolates(350.0));
}

// The one rule: finite, from 0 to 1000 N, for constants and rows alike.
TEST(StaticUplift, ValuesMustBeFiniteAndNotNegative) {
  EXPECT_EQ(error_of("-5"), "static uplift -5 N must be a finite number from 0 to 1000 N");
  EXPECT_EQ(error_of("1e308"), "static uplift 1e+308 N must be a finite number from 0 to 1000 N");
  EXPECT_NO_THROW(StaticUplift::constant(kMaxStaticUpliftN));
  EXPECT_THROW(StaticUplift::constant(-0.1), Error);
  EXPECT_THROW(StaticUplift::constant(std::numeric_limits<double>::infinity()), Error);
  EXPECT_THROW(StaticUplift::constant(std::numeric_limits<double>::quiet_NaN()), Error);
  EXPECT_EQ(error_of("200=70,350=-1"),
            "static uplift '200=70,350=-1': row 2 (350 km/h, -1 N): the static uplift must be a "
            "finite number from 0 to 1000 N");
  try {
    StaticUplift::table({{200.0, 70.0}, {350.0, -1.0}});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "static uplift table: row 2 (350 km/h, -1 N): the static uplift must be a finite "
              "number from 0 to 1000 N");
  }
}

TEST(StaticUplift, BadTablesAndTextAreRejectedNamingTheText) {
  EXPECT_EQ(error_of("350=80,200=70"),
            "static uplift '350=80,200=70': row 2 (200 km/h, 70 N): speeds must be strictly "
            "ascending (the row before is at 350 km/h)");
  EXPECT_EQ(error_of("200=70,200=80"),
            "static uplift '200=70,200=80': row 2 (200 km/h, 80 N): speeds must be strictly "
            "ascending (the row before is at 200 km/h)");
  EXPECT_EQ(error_of("-1=70"),
            "static uplift '-1=70': row 1 (-1 km/h, 70 N): the speed must be a finite number >= 0");
  const std::string expected =
      "expected a number of N from 0 to 1000 (e.g. 80) or a table over speed SPEED=N,SPEED=N,... "
      "in km/h "
      "and N (e.g. 200=70,350=80)";
  EXPECT_EQ(error_of("heavy"), "static uplift 'heavy': 'heavy' is not a number; " + expected);
  EXPECT_EQ(error_of(""), "static uplift '': '' is not a number; " + expected);
  EXPECT_EQ(error_of("200=70,350"),
            "static uplift '200=70,350': row '350' is not SPEED=N; " + expected);
  EXPECT_EQ(error_of("200=70,350=x"),
            "static uplift '200=70,350=x': 'x' is not a number; " + expected);
  EXPECT_THROW(StaticUplift::table({}), Error);
}

}  // namespace
}  // namespace pantopt
