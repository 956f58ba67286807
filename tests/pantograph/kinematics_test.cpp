// Loop-closure kinematics of the generic frame: closure, working height, head path, Jet rates.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "pantograph/physics_fixtures.hpp"
#include "pantopt/core/error.hpp"
#include "pantopt/pantograph/kinematics.hpp"

namespace pantopt::pantograph {
namespace {

using test_support::generic_geometry_path;
using test_support::kRadPerDeg;

class GenericFrame : public ::testing::Test {
 protected:
  GenericFrame() : kinematics(load_geometry(generic_geometry_path())) {}
  const PantographGeometry& geometry() const { return kinematics.geometry(); }
  Kinematics kinematics;
};

TEST_F(GenericFrame, LoopsCloseOverTheWholeRange) {
  const double lo = geometry().raising_angle_min_rad;
  const double hi = geometry().raising_angle_max_rad;
  double worst = 0.0;
  for (int i = 0; i <= 1000; ++i)
    worst = std::max(worst, kinematics.closure_residual_m(lo + (hi - lo) * i / 1000.0));
  EXPECT_LT(worst, 1e-10);
}

TEST_F(GenericFrame, ReachesTheWorkingHeight) {
  const double a = kinematics.raising_angle_for_height(1.6);
  EXPECT_NEAR(kinematics.contact_height_m(a), 1.6, 1e-12);
  // Measured: 13.5 deg. The statics runs there.
  EXPECT_NEAR(a / kRadPerDeg, 13.5, 0.5);
  EXPECT_NEAR(kinematics.contact(a).pose.z_m, 1.6, 1e-12);
  for (double h : {geometry().working_range_min_m, geometry().working_range_max_m})
    EXPECT_NEAR(kinematics.contact_height_m(kinematics.raising_angle_for_height(h)), h, 1e-12);
}

TEST_F(GenericFrame, HeightOutOfReachIsAnError) {
  try {
    kinematics.raising_angle_for_height(3.5);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("out of reach of geometry 'generic-1600'"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(GenericFrame, HeadPathIsNearVerticalAndPanheadSupportLevel) {
  double x_min = 1e9, x_max = -1e9, pitch_min = 1e9, pitch_max = -1e9;
  const double lo = geometry().working_range_min_m;
  const double hi = geometry().working_range_max_m;
  for (int i = 0; i <= 200; ++i) {
    const double a = kinematics.raising_angle_for_height(lo + (hi - lo) * i / 200.0);
    const double x = kinematics.contact(a).pose.x_m;
    const double pitch = kinematics.pose(Body::balance_arm, a).phi_rad;
    x_min = std::min(x_min, x);
    x_max = std::max(x_max, x);
    pitch_min = std::min(pitch_min, pitch);
    pitch_max = std::max(pitch_max, pitch);
  }
  // Measured: 5.2 mm of x travel, 0.14 deg of balance-arm pitch over 1.2-2.2 m.
  EXPECT_LT(x_max - x_min, geometry().head_x_drift_bound_m);
  EXPECT_LT((pitch_max - pitch_min) / kRadPerDeg, 0.2);
}

TEST_F(GenericFrame, JetRatesMatchCentralDifferences) {
  const double h = 1e-6;
  const Point2 off_axis{0.3, -0.05};
  for (double a_deg : {1.0, 8.0, 13.5, 20.0, 30.0}) {
    const double a = a_deg * kRadPerDeg;
    for (Body body : kBodies) {
      const PointMotion m = kinematics.motion(body, off_axis, a);
      const PointMotion plus = kinematics.motion(body, off_axis, a + h);
      const PointMotion minus = kinematics.motion(body, off_axis, a - h);
      const std::string where = to_string(body) + " at " + std::to_string(a_deg) + " deg";
      EXPECT_NEAR(m.rate.dx_m_per_rad, (plus.pose.x_m - minus.pose.x_m) / (2 * h), 1e-7) << where;
      EXPECT_NEAR(m.rate.dz_m_per_rad, (plus.pose.z_m - minus.pose.z_m) / (2 * h), 1e-7) << where;
      EXPECT_NEAR(m.rate.dphi_per_rad, (plus.pose.phi_rad - minus.pose.phi_rad) / (2 * h), 1e-7)
          << where;
      const PoseRate origin_rate = kinematics.pose_rate(body, a);
      const Pose p = kinematics.pose(body, a + h), q = kinematics.pose(body, a - h);
      EXPECT_NEAR(origin_rate.dz_m_per_rad, (p.z_m - q.z_m) / (2 * h), 1e-7) << where;
    }
  }
}

TEST_F(GenericFrame, PosesFollowTheConventions) {
  const double a = 10.0 * kRadPerDeg;
  // The lower arm turns up by a: about +y that is -a.
  EXPECT_NEAR(kinematics.pose(Body::lower_arm, a).phi_rad, -a, 1e-15);
  EXPECT_EQ(kinematics.pose(Body::panhead, a).phi_rad, 0.0);
  const PointMotion tip = kinematics.motion(Body::lower_arm, {geometry().lower_arm_length_m, 0}, a);
  EXPECT_NEAR(tip.pose.x_m, geometry().lower_arm_hinge.x_m + 1.65 * std::cos(a), 1e-15);
  EXPECT_NEAR(tip.rate.dz_m_per_rad, 1.65 * std::cos(a), 1e-15);
  // The knuckle is the upper arm's origin.
  EXPECT_NEAR(kinematics.pose(Body::upper_arm, a).z_m, tip.pose.z_m, 1e-15);
  // Raising the frame raises the contact.
  EXPECT_GT(kinematics.contact(a).rate.dz_m_per_rad, 0.0);
}

TEST_F(GenericFrame, LinkThatCannotCloseThrows) {
  // Measured: the generic push rod stops closing at about 36 deg.
  try {
    kinematics.pose(Body::upper_arm, 40.0 * kRadPerDeg);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("the lower link cannot close at raising angle 40 deg"),
              std::string::npos)
        << e.what();
  }
}

TEST(Kinematics, GeometryThatCannotCloseOverItsRangeIsRejected) {
  PantographGeometry g = load_geometry(generic_geometry_path());
  g.upper_link_length_m = 1.0;
  try {
    Kinematics k(g);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("generic-1600.toml: geometry 'generic-1600'"), std::string::npos)
        << message;
    EXPECT_NE(message.find("the upper link cannot close"), std::string::npos) << message;
  }
  g = load_geometry(generic_geometry_path());
  g.raising_angle_max_rad = 40.0 * kRadPerDeg;
  EXPECT_THROW(Kinematics{g}, Error);
}

}  // namespace
}  // namespace pantopt::pantograph
