// Statics: virtual work against the direct joint-reaction solve, and its invariants.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "pantograph/physics_fixtures.hpp"
#include "pantopt/core/error.hpp"
#include "pantopt/pantograph/statics.hpp"
#include "pantopt/pantograph/statics_equilibrium.hpp"
#include "pantopt/pantograph/statics_report.hpp"

namespace pantopt::pantograph {
namespace {

using test_support::generic_geometry_path;
using test_support::write_temp;

class Statics : public ::testing::Test {
 protected:
  Statics() : kinematics(load_geometry(generic_geometry_path())) {}
  const PantographGeometry& geometry() const { return kinematics.geometry(); }

  ComponentLoads random_loads(std::mt19937& random) const {
    std::uniform_real_distribution<double> force(-100.0, 100.0), moment(-40.0, 40.0);
    ComponentLoads loads;
    for (const auto& name : geometry().component_names())
      loads[name] = ComponentLoad{force(random), force(random), moment(random)};
    return loads;
  }

  Kinematics kinematics;
};

TEST_F(Statics, VerticalPanheadLoadTransmitsOneToOne) {
  const StaticsResult r = uplift_from_loads(kinematics, {{"panhead", {0.0, 10.0, 0.0}}});
  EXPECT_DOUBLE_EQ(r.uplift_N, 10.0);
  EXPECT_NEAR(r.equilibrium_uplift_N, 10.0, 1e-10);
  ASSERT_EQ(r.contributions.size(), 1u);
  EXPECT_EQ(r.contributions[0].name, "panhead");
  EXPECT_NEAR(r.height_m, 1.6, 1e-12);
  const StaticsResult baffles = uplift_from_loads(kinematics, {{"baffles", {0.0, -7.5, 0.0}}});
  EXPECT_DOUBLE_EQ(baffles.uplift_N, -7.5);
  EXPECT_NEAR(baffles.equilibrium_uplift_N, -7.5, 1e-10);
}

TEST_F(Statics, PanheadDragAndMomentGoToTheWire) {
  const StaticsResult r = uplift_from_loads(kinematics, {{"baffles", {55.0, 0.0, -12.0}}});
  EXPECT_EQ(r.uplift_N, 0.0);
  EXPECT_NEAR(r.equilibrium_uplift_N, 0.0, 1e-10);
}

TEST_F(Statics, ZeroLoadGivesZeroUplift) {
  ComponentLoads zero;
  for (const auto& name : geometry().component_names()) zero[name] = ComponentLoad{};
  const StaticsResult r = uplift_from_loads(kinematics, zero);
  EXPECT_EQ(r.uplift_N, 0.0);
  EXPECT_EQ(r.equilibrium_uplift_N, 0.0);
  EXPECT_EQ(r.contributions.size(), geometry().components.size());
  EXPECT_EQ(uplift_from_loads(kinematics, {}).uplift_N, 0.0);
}

TEST_F(Statics, LoadsOnTheBaseDoNotReachTheContact) {
  const StaticsResult r = uplift_from_loads(kinematics, {{"base", {300.0, -80.0, 25.0}}});
  EXPECT_EQ(r.uplift_N, 0.0);
  EXPECT_NEAR(r.equilibrium_uplift_N, 0.0, 1e-10);
}

TEST_F(Statics, VirtualWorkMatchesDirectEquilibriumOnRandomLoads) {
  std::mt19937 random(20240611);
  double worst = 0.0;
  const double lo = geometry().working_range_min_m, hi = geometry().working_range_max_m;
  for (int trial = 0; trial < 200; ++trial) {
    const double height = lo + (hi - lo) * (trial % 11) / 10.0;
    const StaticsResult r = uplift_from_loads(kinematics, random_loads(random), height);
    worst = std::max(
        worst, std::abs(r.uplift_N - r.equilibrium_uplift_N) / std::abs(r.equilibrium_uplift_N));
  }
  // Measured: 7e-14 at worst.
  EXPECT_LT(worst, 1e-8);
  RecordProperty("worst_relative_difference", std::to_string(worst));
}

TEST_F(Statics, EachFrameMemberAloneMatchesDirectEquilibrium) {
  const double a = kinematics.raising_angle_for_height(1.6);
  for (const auto& name : {"balance_arm", "upper_arm", "lower_arm", "upper_link", "lower_link"}) {
    for (const ComponentLoad& load : {ComponentLoad{10.0, 0.0, 0.0}, ComponentLoad{0.0, 10.0, 0.0},
                                      ComponentLoad{0.0, 0.0, 10.0}}) {
      const ComponentLoads loads{{name, load}};
      const double virtual_work = uplift_at_raising_angle(kinematics, loads, a).uplift_N;
      EXPECT_NEAR(virtual_work, uplift_by_equilibrium(kinematics, loads, a),
                  1e-8 * std::abs(virtual_work))
          << name;
    }
  }
}

TEST_F(Statics, FrameLiftIsTransmittedPartly) {
  // A lift on the upper arm's mid-span moves less than the contact does: part of it reaches the
  // strip. Measured: 10 N give 7.8 N.
  const double share = uplift_from_loads(kinematics, {{"upper_arm", {0.0, 10.0, 0.0}}}).uplift_N;
  EXPECT_GT(share, 0.0);
  EXPECT_LT(share, 10.0);
}

TEST_F(Statics, ShiftingALoadAlongItsBodyWithTheMatchingMomentChangesNothing) {
  const double a = kinematics.raising_angle_for_height(1.6);
  std::mt19937 random(7);
  const ComponentLoads loads = random_loads(random);
  const double before = uplift_at_raising_angle(kinematics, loads, a).uplift_N;
  PantographGeometry shifted = geometry();
  ComponentLoads matched = loads;
  for (ComponentSpec& c : shifted.components) {
    const Point2 moved{c.load_point.x_m + 0.37, c.load_point.z_m - 0.21};
    const Pose p1 = kinematics.motion(c.body, c.load_point, a).pose;
    const Pose p2 = kinematics.motion(c.body, moved, a).pose;
    ComponentLoad& l = matched[c.name];
    // Same force at p2 with My about p2: My + (p1 - p2) x F about +y.
    l.My_Nm += (p1.z_m - p2.z_m) * l.Fx_N - (p1.x_m - p2.x_m) * l.Fz_N;
    c.load_point = moved;
  }
  const Kinematics shifted_kinematics(shifted);
  const StaticsResult after = uplift_at_raising_angle(shifted_kinematics, matched, a);
  EXPECT_NEAR(after.uplift_N, before, 1e-12 * std::abs(before));
  EXPECT_NEAR(after.equilibrium_uplift_N, before, 1e-10 * std::abs(before));
}

TEST_F(Statics, UpliftIsLinearInTheLoads) {
  std::mt19937 random(11);
  const ComponentLoads a = random_loads(random), b = random_loads(random);
  ComponentLoads sum = a;
  for (auto& [name, load] : sum) {
    load.Fx_N += 2.0 * b.at(name).Fx_N;
    load.Fz_N += 2.0 * b.at(name).Fz_N;
    load.My_Nm += 2.0 * b.at(name).My_Nm;
  }
  const double ua = uplift_from_loads(kinematics, a).uplift_N;
  const double ub = uplift_from_loads(kinematics, b).uplift_N;
  EXPECT_NEAR(uplift_from_loads(kinematics, sum).uplift_N, ua + 2.0 * ub, 1e-10);
}

TEST_F(Statics, UnknownComponentIsAnErrorListingTheKnownOnes) {
  try {
    uplift_from_loads(kinematics, {{"pan_head", {0.0, 1.0, 0.0}}});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("unknown component 'pan_head' (did you mean 'panhead'?)"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("upper_arm, lower_arm, upper_link, lower_link, base"), std::string::npos)
        << message;
  }
}

TEST(StaticsReport, PanheadTenNewtonsPrintsTenNewtonsUplift) {
  const std::string loads = write_temp(
      "panhead-10N.json", R"({"components": {"panhead": {"Fx_N": 0, "Fz_N": 10, "My_Nm": 0}}})");
  const StaticsResult r = uplift_from_files(generic_geometry_path(), loads);
  const std::string text = statics_report_text(r);
  EXPECT_NE(text.find("uplift_N 10.000000 (direct equilibrium 10.000000)"), std::string::npos)
      << text;
  EXPECT_NE(text.find("panhead        panhead"), std::string::npos) << text;
  const std::string json = statics_report_json(r);
  EXPECT_NE(json.find("\"uplift_N\": 10.0"), std::string::npos) << json;
}

TEST(StaticsReport, LoadsFileErrorsNameTheFile) {
  const std::string loads = write_temp("bad-loads.json", R"({"panhed": {"Fz_N": 10}})");
  try {
    uplift_from_files(generic_geometry_path(), loads);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(loads + ": unknown component 'panhed'", 0), 0u)
        << e.what();
  }
}

}  // namespace
}  // namespace pantopt::pantograph
