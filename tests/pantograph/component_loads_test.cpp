// Parsing the component loads an evaluation returns.
#include <gtest/gtest.h>

#include "pantopt/core/error.hpp"
#include "pantopt/pantograph/component_loads.hpp"

namespace pantopt::pantograph {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_component_loads_json(text, "run-7/result.json");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(ComponentLoads, ParsesWrappedAndBareObjects) {
  const ComponentLoads wrapped = parse_component_loads_json(
      R"({"uplift_N": 3, "components": {"upper_arm": {"Fx_N": 1.5, "Fz_N": -2, "My_Nm": 0.25}}})",
      "x");
  ASSERT_EQ(wrapped.size(), 1u);
  EXPECT_EQ(wrapped.at("upper_arm").Fx_N, 1.5);
  EXPECT_EQ(wrapped.at("upper_arm").Fz_N, -2.0);
  EXPECT_EQ(wrapped.at("upper_arm").My_Nm, 0.25);
  const ComponentLoads bare = parse_component_loads_json(R"({"panhead": {"Fz_N": 10}})", "x");
  EXPECT_EQ(bare.at("panhead").Fz_N, 10.0);
  EXPECT_EQ(bare.at("panhead").Fx_N, 0.0);
  EXPECT_EQ(bare.at("panhead").My_Nm, 0.0);
}

TEST(ComponentLoads, FaultsNameTheSourceAndField) {
  EXPECT_EQ(error_of(R"({"panhead": {"Fz": 10}})"),
            "run-7/result.json.panhead: unknown field 'Fz' (did you mean 'Fz_N'?)");
  EXPECT_EQ(error_of(R"({"components": {"panhead": {"Fz_N": "ten"}}})"),
            "run-7/result.json: components.panhead.Fz_N must be a number");
  EXPECT_NE(error_of(R"({"panhead": )").find("run-7/result.json: not valid JSON"),
            std::string::npos);
  EXPECT_NE(error_of("[1, 2]").find("must be a JSON object"), std::string::npos);
  EXPECT_NE(error_of(R"({"panhead": 3})").find("panhead must be an object"), std::string::npos);
}

// 1e400 is JSON but no double: it used to escape as nlohmann's out_of_range ("internal error");
// NaN and Infinity (Python's json writes them) were "not valid JSON".
TEST(ComponentLoads, NumbersADoubleCannotHoldAreNamedWithTheirField) {
  EXPECT_EQ(error_of(R"({"components": {"panhead": {"Fz_N": 1e400}}})"),
            "run-7/result.json: components.panhead.Fz_N is 1e400, beyond the range of a double "
            "(1.8e308)");
  EXPECT_EQ(error_of(R"({"panhead": {"Fx_N": 1, "My_Nm": -1e999}})"),
            "run-7/result.json.panhead.My_Nm is -1e999, beyond the range of a double (1.8e308)");
  EXPECT_EQ(error_of(R"({"panhead": {"Fz_N": NaN}})"),
            "run-7/result.json.panhead.Fz_N is NaN, not a finite number");
  EXPECT_EQ(error_of(R"({"panhead": {"Fz_N": -Infinity}})"),
            "run-7/result.json.panhead.Fz_N is -Infinity, not a finite number");
  // In a string it is text, as before.
  EXPECT_EQ(error_of(R"({"panhead": {"Fz_N": "1e400"}})"),
            "run-7/result.json.panhead.Fz_N must be a number");
  EXPECT_EQ(parse_component_loads_json(R"({"panhead": {"Fz_N": 1e300}})", "x").at("panhead").Fz_N,
            1e300);
}

TEST(ComponentLoads, MissingFileIsAnError) {
  EXPECT_THROW(read_component_loads_json("/nonexistent/loads.json"), Error);
}

}  // namespace
}  // namespace pantopt::pantograph
