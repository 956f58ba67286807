// The surrogate layer's option vocabulary: every name in the tables parses and round-trips, and the
// one nugget rule (finite, >= 0) is applied by validate(), the setters and make_builder().
#include "pantopt/surrogate/surrogate_options.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "pantopt/core/error.hpp"
#include "pantopt/surrogate/builder.hpp"

namespace pantopt::surrogate {
namespace {

std::string error_of(void (*f)(SurrogateOptions&, const std::string&), const std::string& text) {
  SurrogateOptions options;
  try {
    f(options, text);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SurrogateOptions, EveryNameInTheTablesParsesAndRoundTrips) {
  ASSERT_FALSE(model_names().empty());
  for (const std::string& name : model_names()) EXPECT_EQ(to_string(parse_model_kind(name)), name);
  ASSERT_EQ(kernel_kinds().size(), kernel_names().size());
  for (std::size_t i = 0; i < kernel_names().size(); ++i) {
    EXPECT_EQ(to_string(parse_kernel_kind(kernel_names()[i])), kernel_names()[i]);
    EXPECT_EQ(parse_kernel_kind(kernel_names()[i]), kernel_kinds()[i]);
  }
  for (const std::string& name : trend_names()) EXPECT_EQ(to_string(parse_trend_kind(name)), name);
}

TEST(SurrogateOptions, EverySettingNameRoundTrips) {
  EXPECT_EQ(kernel_setting_names().size(), kernel_names().size() + 1);  // and "auto"
  for (const std::string& name : kernel_setting_names()) {
    SurrogateOptions options;
    set_kernel_setting(options, name);
    EXPECT_EQ(kernel_setting(options), name);
    EXPECT_EQ(options.choose_kernel, name == "auto");
  }
  for (const std::string& name : nugget_setting_names()) {
    SurrogateOptions options;
    set_nugget_setting(options, name);
    EXPECT_EQ(nugget_setting(options), name);
    EXPECT_EQ(to_string(options.nugget), name);
  }
  SurrogateOptions fixed;
  set_nugget_setting(fixed, "1e-06");
  EXPECT_EQ(fixed.nugget, NuggetMode::fixed);
  EXPECT_EQ(fixed.nugget_value, 1e-6);
  EXPECT_EQ(nugget_setting(fixed), "1e-06");
  EXPECT_EQ(to_string(fixed.nugget), "fixed");
}

TEST(SurrogateOptions, UserDefaultsAreWhatTheyWrite) {
  const SurrogateOptions defaults = user_defaults();
  EXPECT_EQ(to_string(defaults.kind), "kriging");
  EXPECT_EQ(kernel_setting(defaults), "auto");
  EXPECT_EQ(to_string(defaults.trend), "constant");
  EXPECT_EQ(nugget_setting(defaults), "auto");
}

TEST(SurrogateOptions, UnknownNamesListTheAcceptedOnes) {
  EXPECT_EQ(error_of(set_kernel_setting, "matern32"),
            "unknown kriging kernel 'matern32' (expected matern52, gaussian or auto)");
  EXPECT_EQ(error_of(set_nugget_setting, "some"),
            "unknown nugget setting 'some' (expected none, estimated, auto or a number (a fixed "
            "nugget))");
  try {
    parse_kernel_kind("auto");  // a setting, not a kernel
    FAIL() << "expected pantopt::Error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "unknown kriging kernel 'auto' (expected matern52 or gaussian)");
  }
}

TEST(SurrogateOptions, NamesText) {
  EXPECT_EQ(names_text({}), "");
  EXPECT_EQ(names_text({"a"}), "a");
  EXPECT_EQ(names_text({"a", "b"}), "a or b");
  EXPECT_EQ(names_text({"a", "b", "c"}), "a, b or c");
}

// The one nugget rule: a fixed nugget is a finite number >= 0; 0 is allowed (fixed at zero).
TEST(SurrogateOptions, TheFixedNuggetIsFiniteAndNotNegative) {
  for (double tau : {0.0, 1e-12, 1e-6, 0.5, 10.0}) {
    SCOPED_TRACE(tau);
    SurrogateOptions options;
    options.nugget = NuggetMode::fixed;
    options.nugget_value = tau;
    EXPECT_NO_THROW(validate(options));
    EXPECT_NO_THROW(make_builder(options));
  }
  for (double tau : {-1.0, -1e-12, std::numeric_limits<double>::infinity(), std::nan("")}) {
    SCOPED_TRACE(tau);
    SurrogateOptions options;
    options.nugget = NuggetMode::fixed;
    options.nugget_value = tau;
    EXPECT_THROW(validate(options), Error);
    EXPECT_THROW(make_builder(options), Error);
  }
  EXPECT_EQ(error_of(set_nugget_setting, "0"), "(no error)");
  EXPECT_EQ(error_of(set_nugget_setting, "-1"),
            "the fixed nugget must be a finite number >= 0, got -1");
  EXPECT_NE(error_of(set_nugget_setting, "inf").find("unknown nugget setting 'inf'"),
            std::string::npos);
  // Only the fixed mode has a value to check.
  SurrogateOptions none;
  none.nugget_value = -1.0;
  EXPECT_NO_THROW(validate(none));
}

TEST(SurrogateOptions, ARefusedNuggetLeavesTheOptionsAlone) {
  SurrogateOptions options = user_defaults();
  EXPECT_THROW(set_nugget_setting(options, "-2"), Error);
  EXPECT_EQ(options.nugget, NuggetMode::automatic);
  EXPECT_EQ(options.nugget_value, 0.0);
}

}  // namespace
}  // namespace pantopt::surrogate
