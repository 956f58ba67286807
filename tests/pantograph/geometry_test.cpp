// The geometry file: the generic estimate loads; faults are reported with file, line and key.
#include <gtest/gtest.h>

#include <algorithm>

#include "pantograph/physics_fixtures.hpp"
#include "pantopt/core/error.hpp"
#include "pantopt/pantograph/geometry.hpp"

namespace pantopt::pantograph {
namespace {

using test_support::generic_geometry_path;
using test_support::line_of;
using test_support::read_text;
using test_support::write_temp;

TEST(Geometry, GenericFrameNamesTheComponentsInFileOrder) {
  const PantographGeometry g = load_geometry(generic_geometry_path());
  EXPECT_EQ(g.name, "generic-1600");
  EXPECT_DOUBLE_EQ(g.working_height_m, 1.6);
  const std::vector<std::string> expected{"panhead",   "baffles",    "balance_arm", "upper_arm",
                                          "lower_arm", "upper_link", "lower_link",  "base"};
  EXPECT_EQ(g.component_names(), expected);
  EXPECT_EQ(g.component("baffles").body, Body::panhead);
  EXPECT_EQ(g.component("upper_link").body, Body::upper_link);
  EXPECT_EQ(g.lower_link_branch, Branch::right);
}

TEST(Geometry, DefaultPathIsTheGenericFrame) {
  EXPECT_EQ(load_geometry(default_geometry_path()).name, "generic-1600");
}

TEST(Geometry, UnknownComponentListsTheKnownOnes) {
  const PantographGeometry g = load_geometry(generic_geometry_path());
  try {
    g.component("bafles");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("did you mean 'baffles'"), std::string::npos) << message;
    EXPECT_NE(message.find("panhead, baffles, balance_arm"), std::string::npos) << message;
  }
}

// Replaces the first occurrence of `from` in the generic file by `to` and loads the result,
// expecting an error whose message holds every one of `parts`.
void expect_fault(const std::string& from, const std::string& to,
                  const std::vector<std::string>& parts) {
  std::string text = read_text(generic_geometry_path());
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  const std::string path = write_temp("bad-geometry.toml", text);
  try {
    load_geometry(path);
    FAIL() << "expected an error for " << to;
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(path + ":", 0), 0u) << message;
    for (const auto& part : parts) EXPECT_NE(message.find(part), std::string::npos) << message;
  }
}

TEST(Geometry, FaultsNameFileLineAndKey) {
  const std::string text = read_text(generic_geometry_path());
  const std::string upper_arm_line = std::to_string(line_of(text, "[upper_arm]"));
  const std::string lever_line = std::to_string(line_of(text, "lever_pin_m"));
  // A missing key is reported at its table's header.
  expect_fault("length_m = 1.850", "", {":" + upper_arm_line + ":", "upper_arm.length_m"});
  expect_fault("lever_pin_m = [-0.085, 0.228]", "lever_pin_m = [-0.085]",
               {":" + lever_line + ":", "upper_arm.lever_pin_m", "two numbers"});
  // An unknown key is reported at its own line.
  const std::string length_line = std::to_string(line_of(text, "length_m = 1.850"));
  expect_fault(
      "length_m = 1.850", "lenght_m = 1.850",
      {":" + length_line + ":", "unknown key 'upper_arm.lenght_m'", "did you mean 'length_m'"});
  expect_fault("length_m = 1.626", "length_m = -1.626", {"lower_link.length_m", "positive"});
  expect_fault("branch = \"right\"", "branch = \"up\"", {"lower_link.branch", "\"left\""});
  expect_fault("body = \"upper_arm\"", "body = \"upper_armm\"",
               {"components.upper_arm.body", "did you mean 'upper_arm'"});
  expect_fault("raising_angle_deg = [0.0, 32.0]", "raising_angle_deg = [32.0, 0.0]",
               {"range.raising_angle_deg", "min < max"});
  expect_fault("height_m = 1.600", "height_m = \"tall\"", {"working.height_m", "number"});
}

TEST(Geometry, FrameTubesHaveDiametersAndHingeToHingeLengths) {
  const PantographGeometry g = load_geometry(generic_geometry_path());
  EXPECT_DOUBLE_EQ(g.component("upper_arm").tube_diameter_m, 0.040);
  EXPECT_DOUBLE_EQ(g.component("lower_arm").tube_diameter_m, 0.120);
  EXPECT_EQ(g.component("balance_arm").tube_diameter_m, 0.0);  // a bracket, not a tube
  EXPECT_EQ(g.component("panhead").tube_diameter_m, 0.0);
  EXPECT_DOUBLE_EQ(g.body_length_m(Body::upper_link), g.upper_link_length_m);
  EXPECT_THROW(g.body_length_m(Body::panhead), Error);
}

TEST(Geometry, TubeDiameterFaultsAreNamed) {
  expect_fault("tube_diameter_m = 0.040", "tube_diameter_m = -0.04",
               {"components.upper_arm.tube_diameter_m", "positive"});
  expect_fault("load_point_m = [0.0, -0.090]",
               "load_point_m = [0.0, -0.090]\ntube_diameter_m = 0.1",
               {"components.panhead.tube_diameter_m", "only frame members"});
}

TEST(Geometry, SyntaxErrorNamesFileAndLine) {
  std::string text = read_text(generic_geometry_path());
  const std::string line = std::to_string(line_of(text, "[lower_arm]"));
  text.replace(text.find("[lower_arm]"), 11, "[lower_arm");
  const std::string path = write_temp("syntax-geometry.toml", text);
  try {
    load_geometry(path);
    FAIL() << "expected a parse error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ":" + line + ":", 0), 0u) << e.what();
  }
}

TEST(Geometry, MissingFileIsAnError) {
  EXPECT_THROW(load_geometry("/nonexistent/pantograph.toml"), Error);
}

TEST(Geometry, BodyNamesRoundTrip) {
  for (Body body : kBodies) EXPECT_EQ(parse_body(to_string(body)), body);
  EXPECT_THROW(parse_body("knuckle"), Error);
}

}  // namespace
}  // namespace pantopt::pantograph
