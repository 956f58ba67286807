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

TEST(ContactWindow, BadTextIsRejectedWithTheText) {
  for (const char* text : {"180:110", "abc", "110:", "110-180", "en50367-ac:x"}) {
    try {
      ContactWindow::parse(text);
      FAIL() << text;
    } catch (const Error& e) {
      EXPECT_FALSE(std::string(e.what()).empty());
    }
  }
}

}  // namespace pantopt
