// The built-in model's physics: cylinder drag through the crisis, cross-flow tube loads, and the
// direction asymmetry coming out of the frame's geometry through the statics.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "pantopt/pantograph/aero_model.hpp"
#include "pantopt/pantograph/aero_model_file.hpp"
#include "pantopt/pantograph/frame_aero.hpp"

namespace pantopt::pantograph {
namespace {

const std::string kCommitted = std::string(PANTOPT_DATA_DIR) + "/models/reduced-350.toml";
const std::string kGeometry = std::string(PANTOPT_DATA_DIR) + "/pantographs/generic-1600.toml";

TEST(CylinderDrag, FallsSmoothlyAndMonotonelyThroughTheCrisis) {
  const CylinderDragCurve curve{1.2, 0.4, 3e5, 4.0};
  double previous = cylinder_drag_coefficient(1e3, curve);
  double steepest = 0.0;
  for (double log_re = 3.0; log_re <= 7.0; log_re += 0.01) {
    const double cd = cylinder_drag_coefficient(std::pow(10.0, log_re + 0.01), curve);
    EXPECT_LT(cd, previous) << log_re;
    steepest = std::max(steepest, (previous - cd) / 0.01);
    previous = cd;
  }
  EXPECT_NEAR(cylinder_drag_coefficient(1e3, curve), 1.2, 1e-6);
  EXPECT_NEAR(cylinder_drag_coefficient(1e8, curve), 0.4, 1e-6);
  EXPECT_NEAR(cylinder_drag_coefficient(3e5, curve), 0.8, 1e-12);
  // Smooth: the largest slope per decade is finite and that of the logistic (k ln10 / 4 x 0.8).
  EXPECT_NEAR(steepest, 0.8 * 4.0 * std::log(10.0) / 4.0, 0.02);
}

TEST(CylinderDrag, ReynoldsNumberOfAirAtSeaLevel) {
  EXPECT_NEAR(reynolds_number(97.22, 0.05), 1.225 * 97.22 * 0.05 / 1.789e-5, 1e-6);
}

TEST(FrameAero, TubesSpanTheirHingesWithTheStaticsLoadPointAtMidSpan) {
  const Kinematics k(load_geometry(kGeometry));
  const double a = k.raising_angle_for_height(1.6);
  const std::vector<FrameTube> tubes = frame_tubes(k, a);
  ASSERT_EQ(tubes.size(), 4u);  // lower/upper arm and link; the balance arm is no tube
  for (const FrameTube& t : tubes) {
    EXPECT_NEAR(std::hypot(t.axis_x, t.axis_z), 1.0, 1e-12);
    EXPECT_NEAR(t.midpoint_from_load_point.x_m, 0.0, 1e-12) << t.component;
    EXPECT_NEAR(t.midpoint_from_load_point.z_m, 0.0, 1e-12) << t.component;
    const Pose far_end = k.motion(t.body, {t.length_m, 0.0}, a).pose;
    const Pose origin = k.pose(t.body, a);
    EXPECT_NEAR(t.midpoint.x_m, 0.5 * (far_end.x_m + origin.x_m), 1e-12);
    EXPECT_NEAR(t.midpoint.z_m, 0.5 * (far_end.z_m + origin.z_m), 1e-12);
  }
}

TEST(FrameAero, CrossFlowLoadIsNormalToTheTubeAndReversesWithTheFlow) {
  FrameTube tube;
  tube.length_m = 2.0;
  tube.diameter_m = 0.05;
  tube.axis_x = std::cos(0.3);
  tube.axis_z = std::sin(0.3);
  const CylinderDragCurve curve;
  const TubeLoad ahead = tube_load(tube, 97.22, curve);
  const TubeLoad back = tube_load(tube, -97.22, curve);
  EXPECT_NEAR(ahead.load.Fx_N * tube.axis_x + ahead.load.Fz_N * tube.axis_z, 0.0, 1e-9);
  EXPECT_NEAR(ahead.normal_speed_m_s, 97.22 * std::sin(0.3), 1e-12);
  const double expected =
      0.5 * 1.225 * ahead.drag_coefficient * 0.05 * 2.0 * std::pow(97.22 * std::sin(0.3), 2);
  EXPECT_NEAR(std::hypot(ahead.load.Fx_N, ahead.load.Fz_N), expected, 1e-9);
  EXPECT_GT(ahead.load.Fx_N, 0.0);  // pushed downstream
  EXPECT_EQ(back.load.Fx_N, -ahead.load.Fx_N);
  EXPECT_EQ(back.load.Fz_N, -ahead.load.Fz_N);
  // Off its mid-span, the load point carries the moment of the offset.
  tube.midpoint_from_load_point = {0.4, 0.1};
  const TubeLoad shifted = tube_load(tube, 97.22, curve);
  EXPECT_NEAR(shifted.load.My_Nm, 0.1 * shifted.load.Fx_N - 0.4 * shifted.load.Fz_N, 1e-12);
}

TEST(AeroModel, FrameAsymmetryComesFromTheGeometryWithTheSameCoefficients) {
  const AeroModel model(load_aero_model_parameters(kCommitted));
  const AeroModelOutput down = model.evaluate({std::nullopt, Direction::downstream, 350.0});
  const AeroModelOutput up = model.evaluate({std::nullopt, Direction::upstream, 350.0});
  double largest_share = 0.0;
  for (std::size_t i = 0; i < down.statics.contributions.size(); ++i) {
    const ComponentContribution& d = down.statics.contributions[i];
    const ComponentContribution& u = up.statics.contributions[i];
    ASSERT_EQ(d.name, u.name);
    if (d.name == "panhead" || d.name == "base") continue;
    std::printf("%-11s uplift share %+7.2f N downstream, %+7.2f N upstream\n", d.name.c_str(),
                d.uplift_N, u.uplift_N);
    EXPECT_NEAR(u.uplift_N, -d.uplift_N, 1e-9) << d.name;  // flow reversed over the same frame
    largest_share = std::max(largest_share, std::abs(d.uplift_N));
  }
  // Each tube matters (tens of N), and the arms' lift moves the contact in opposite senses.
  EXPECT_GT(largest_share, 10.0);
  EXPECT_GT(std::abs(down.frame_uplift_N - up.frame_uplift_N), 1.0);
  EXPECT_NEAR(down.frame_uplift_N, -up.frame_uplift_N, 1e-9);
  // The base's drag reaches the roof only.
  EXPECT_GT(down.loads.at("base").Fx_N, 0.0);
  EXPECT_LT(up.loads.at("base").Fx_N, 0.0);
}

TEST(AeroModel, UpliftIsTheStaticsOfTheComponentLoads) {
  const AeroModel model(load_aero_model_parameters(kCommitted));
  const Kinematics k(load_geometry(kGeometry));
  for (Direction d : kDirections) {
    const AeroModelOutput out = model.evaluate({6.0, d, 320.0});
    const StaticsResult direct = uplift_from_loads(k, out.loads);
    EXPECT_NEAR(out.uplift_N, direct.uplift_N, 1e-9);
    EXPECT_NEAR(out.uplift_N, direct.equilibrium_uplift_N, 1e-6);
    EXPECT_NEAR(out.uplift_N, out.no_baffle_uplift_N + out.baffle_lift_N, 1e-9);  // 1:1
    EXPECT_NEAR(out.no_baffle_uplift_N, out.frame_uplift_N + out.strip_lift_N + out.panhead_lift_N,
                1e-9);
  }
}

TEST(AeroModel, TubesMakeTheUpliftDependOnReynoldsNotOnlyOnQ) {
  const AeroModel model(load_aero_model_parameters(kCommitted));
  for (Direction d : kDirections) {
    const AeroModelOutput fast = model.evaluate({std::nullopt, d, 400.0});
    const AeroModelOutput slow = model.evaluate({std::nullopt, d, 200.0});
    const double panhead_fast = fast.strip_lift_N + fast.panhead_lift_N;
    const double panhead_slow = slow.strip_lift_N + slow.panhead_lift_N;
    EXPECT_NEAR(panhead_slow, panhead_fast / 4.0, 1e-9);  // bluff head: q scaling
    // Tubes cross the crisis: their share does not scale with q.
    EXPECT_GT(std::abs(slow.frame_uplift_N - fast.frame_uplift_N / 4.0), 0.05)
        << slow.frame_uplift_N << " " << fast.frame_uplift_N;
  }
}

}  // namespace
}  // namespace pantopt::pantograph
