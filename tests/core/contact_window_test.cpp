#include "pantopt/core/contact_window.hpp"

#include <gtest/gtest.h>

#include "pantopt/core/error.hpp"

namespace pantopt {

TEST(ContactWindow, FixedWindowIsTheSameAtEverySpeed) {
  const ContactWindow w = ContactWindow::parse("110:180");
  for (double v : {100.0, 350.0, 400.0}) {
    EXPECT_DOUBLE_EQ(w.limits_at(v).min_N, 110.0);
    EXPECT_DOUBLE_EQ(w.limits_at(v).max_N, 180.0);
    EXPECT_FALSE(w.limits_at(v).extrapolated);
  }
}

TEST(ContactWindow, En50367RuleFollowsBothBranchesAndFlagsExtrapolation) {
  const ContactWindow w = ContactWindow::parse("en50367-ac:100");
  EXPECT_NEAR(w.limits_at(200.0).max_N, 0.00047 * 200 * 200 + 90.0, 1e-12);  // 108.8 N
  EXPECT_NEAR(w.limits_at(300.0).max_N, 0.00097 * 300 * 300 + 70.0, 1e-12);  // 157.3 N
  EXPECT_NEAR(w.limits_at(350.0).max_N, 188.825, 1e-9);
  EXPECT_DOUBLE_EQ(w.limits_at(300.0).min_N, 100.0);
  EXPECT_FALSE(w.limits_at(320.0).extrapolated);
  EXPECT_TRUE(w.limits_at(320.5).extrapolated);
  EXPECT_DOUBLE_EQ(ContactWindow::parse("en50367-ac").limits_at(300).min_N,
                   ContactWindow::kDefaultLowerN);
}

TEST(ContactWindow, TableInterpolatesBetweenRowsAndHoldsTheNearestRowOutside) {
  const ContactWindow w = ContactWindow::parse("200=110:160,300=100:175,400=110:180");
  EXPECT_EQ(w.kind(), ContactWindow::Kind::table);
  EXPECT_EQ(to_string(w.kind()), "table");
  ASSERT_EQ(w.rows().size(), 3u);
  EXPECT_EQ(w.describe(),
            "table over 200-400 km/h, 3 rows (200=110:160, 300=100:175, 400=110:180 N)");
  // On the rows: their limits, not extrapolated.
  for (const auto& row : w.rows()) {
    const WindowLimits l = w.limits_at(row.speed_kmh);
    EXPECT_DOUBLE_EQ(l.min_N, row.min_N);
    EXPECT_DOUBLE_EQ(l.max_N, row.max_N);
    EXPECT_FALSE(l.extrapolated);
  }
  // Linear between rows, both limits.
  EXPECT_DOUBLE_EQ(w.limits_at(250.0).min_N, 105.0);
  EXPECT_DOUBLE_EQ(w.limits_at(250.0).max_N, 167.5);
  EXPECT_NEAR(w.limits_at(320.0).min_N, 102.0, 1e-12);
  EXPECT_NEAR(w.limits_at(320.0).max_N, 176.0, 1e-12);
  EXPECT_FALSE(w.limits_at(320.0).extrapolated);
  // Outside: the nearest row held and flagged.
  const WindowLimits below = w.limits_at(120.0);
  EXPECT_DOUBLE_EQ(below.min_N, 110.0);
  EXPECT_DOUBLE_EQ(below.max_N, 160.0);
  EXPECT_TRUE(below.extrapolated);
  const WindowLimits above = w.limits_at(450.0);
  EXPECT_DOUBLE_EQ(above.min_N, 110.0);
  EXPECT_DOUBLE_EQ(above.max_N, 180.0);
  EXPECT_TRUE(above.extrapolated);

  // One row: that window at every speed, flagged away from its speed.
  const ContactWindow one = ContactWindow::table({{350.0, 110.0, 180.0}});
  EXPECT_EQ(one.describe(), "table at 350 km/h, 1 row (350=110:180 N)");
  EXPECT_DOUBLE_EQ(one.limits_at(300.0).max_N, 180.0);
  EXPECT_TRUE(one.limits_at(300.0).extrapolated);
  EXPECT_FALSE(one.limits_at(350.0).extrapolated);
}

TEST(ContactWindow, KindsHaveNames) {
  EXPECT_EQ(to_string(ContactWindow::parse("110:180").kind()), "fixed");
  EXPECT_EQ(to_string(ContactWindow::parse("en50367-ac").kind()), "en50367-ac");
  EXPECT_EQ(ContactWindow::parse("110:180").describe(), "fixed 110-180 N");
}

std::string error_of(const std::string& text) {
  try {
    ContactWindow::parse(text);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ContactWindow, BadTablesAreRejectedNamingTheTextAndTheRow) {
  EXPECT_EQ(error_of("300=110:160,200=110:170"),
            "contact window '300=110:160,200=110:170': row 2 (200 km/h, 110:170 N): speeds must "
            "be strictly ascending (the row before is at 300 km/h)");
  EXPECT_NE(error_of("200=110:160,200=110:170").find("speeds must be strictly ascending"),
            std::string::npos);
  EXPECT_EQ(error_of("200=110:160,300=170:170"),
            "contact window '200=110:160,300=170:170': row 2 (300 km/h, 170:170 N): the minimum "
            "must be below the maximum");
  EXPECT_EQ(error_of("-5=110:160"),
            "contact window '-5=110:160': row 1 (-5 km/h, 110:160 N): the speed must be a finite "
            "number >= 0");
  const std::string expected =
      "expected MIN:MAX in N (e.g. 110:180), en50367-ac[:LOWER] or a table over speed "
      "SPEED=MIN:MAX,SPEED=MIN:MAX,... in km/h and N (e.g. 200=110:160,400=110:180)";
  EXPECT_EQ(
      error_of("200=110:160,400=110"),
      "contact window '200=110:160,400=110': row '400=110' is not SPEED=MIN:MAX; " + expected);
  EXPECT_EQ(error_of("200=110:160,"),
            "contact window '200=110:160,': row '' is not SPEED=MIN:MAX; " + expected);
  EXPECT_EQ(error_of("fast=110:160"), "contact window 'fast=110:160': 'fast' is not a number");
  EXPECT_EQ(error_of("wide"), "contact window 'wide': " + expected);
  EXPECT_EQ(error_of("200=110:160"), "(no error)");
  EXPECT_THROW(ContactWindow::table({}), Error);
}

TEST(ContactWindow, BadTextIsRejectedWithTheText) {
  for (const char* text : {"180:110", "abc", "110:", "110-180", "en50367-ac:x",
                           "200=110:", "200=:180", "=110:180", "200=180:110"}) {
    try {
      ContactWindow::parse(text);
      FAIL() << text;
    } catch (const Error& e) {
      EXPECT_FALSE(std::string(e.what()).empty());
    }
  }
}

// Limits within +/-10000 N (near the largest double they left the solver no finite room).
TEST(ContactWindow, LimitsBeyondTenThousandNewtonsAreRejected) {
  EXPECT_EQ(error_of("-1e308:1e308"),
            "contact window -1e+308:1e+308 N: each limit must be a number within +/-10000 N");
  EXPECT_EQ(error_of("200=110:160,400=110:1e5"),
            "contact window '200=110:160,400=110:1e5': row 2 (400 km/h, 110:100000 N): each limit "
            "must be a number within +/-10000 N");
  EXPECT_EQ(error_of("en50367-ac:1e308"),
            "contact window en50367-ac: lower limit 1e+308 N must be a number from 0 to 10000");
  EXPECT_EQ(error_of("-10000:10000"), "(no error)");
}

}  // namespace pantopt
