// The built-in model's uplift curves: where they cross (the equalisation angle) and their shape.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "pantopt/pantograph/aero_model_file.hpp"
#include "pantopt/pantograph/data_paths.hpp"
#include "pantopt/pantograph/model_evaluator.hpp"

namespace pantopt::pantograph {
namespace {

constexpr double kStaticUplift_N = 80.0;  // the paper's airbag static uplift

double uplift_N(const Evaluator& model, double angle_deg, Direction direction,
                double speed_kmh = 350.0) {
  const Evaluation e = model.evaluate({angle_deg, direction, speed_kmh}, {});
  EXPECT_TRUE(e.ok()) << e.message;
  return *e.uplift_N;
}

double difference_N(const Evaluator& model, double angle_deg) {
  return uplift_N(model, angle_deg, Direction::downstream) -
         uplift_N(model, angle_deg, Direction::upstream);
}

TEST(ModelShape, EqualisationAngleAndContactForceMatchThePaper) {
  const auto model = make_model_evaluator("");
  double low = 0.0, high = 17.0;  // the paper's bracket (Table 3)
  ASSERT_LT(difference_N(*model, low), 0.0);
  ASSERT_GT(difference_N(*model, high), 0.0);
  while (high - low > 1e-9) {
    const double mid = 0.5 * (low + high);
    (difference_N(*model, mid) > 0.0 ? high : low) = mid;
  }
  const double angle_deg = 0.5 * (low + high);
  const double contact_down_N =
      kStaticUplift_N + uplift_N(*model, angle_deg, Direction::downstream);
  const double contact_up_N = kStaticUplift_N + uplift_N(*model, angle_deg, Direction::upstream);
  std::printf("equalisation angle %.4f deg, contact force %.3f N downstream, %.3f N upstream\n",
              angle_deg, contact_down_N, contact_up_N);
  EXPECT_NEAR(angle_deg, 4.75, 0.3);
  EXPECT_NEAR(contact_down_N, contact_up_N, 1e-6);
  EXPECT_GE(contact_down_N, 127.0);
  EXPECT_LE(contact_down_N, 131.0);
}

TEST(ModelShape, DownstreamRisesAndUpstreamFallsOverTheWholeRange) {
  const auto model = make_model_evaluator("");
  for (double angle = -30.0; angle < 30.0; angle += 0.25) {
    EXPECT_GT(uplift_N(*model, angle + 0.25, Direction::downstream),
              uplift_N(*model, angle, Direction::downstream))
        << angle;
    EXPECT_LE(uplift_N(*model, angle + 0.25, Direction::upstream),
              uplift_N(*model, angle, Direction::upstream))
        << angle;
  }
}

// Paper: downstream lift rises about linearly; upstream falls about linearly at small angles and
// flattens above about 12 deg.
TEST(ModelShape, UpstreamFlattensAbove12DegWhileDownstreamKeepsRising) {
  const auto model = make_model_evaluator("");
  auto slope = [&](Direction direction, double from, double to) {
    return (uplift_N(*model, to, direction) - uplift_N(*model, from, direction)) / (to - from);
  };
  const double up_small = slope(Direction::upstream, 0.0, 4.75);
  const double up_large = slope(Direction::upstream, 12.0, 17.0);
  const double down_small = slope(Direction::downstream, 0.0, 4.75);
  const double down_large = slope(Direction::downstream, 12.0, 17.0);
  std::printf("slopes N/deg: upstream %.3f (0-4.75) %.3f (12-17), downstream %.3f %.3f\n", up_small,
              up_large, down_small, down_large);
  EXPECT_LT(up_small, -5.0);
  EXPECT_LT(std::abs(up_large), 0.1 * std::abs(up_small));
  EXPECT_GT(down_large, 0.75 * down_small);
}

TEST(ModelShape, CurvesAreSmoothThroughTheStallBranchPoint) {
  // alpha_eff = 0 is where the stall switches sides: the slope must be continuous there.
  const auto model = make_model_evaluator("");
  const AeroModelParameters p = load_aero_model_parameters(default_model_parameters_path());
  for (Direction direction : kDirections) {
    const double angle = -flow_sign(direction) * p.baffle[index(direction)].offset_deg;
    const double h = 1e-4;
    const double left =
        (uplift_N(*model, angle, direction) - uplift_N(*model, angle - h, direction)) / h;
    const double right =
        (uplift_N(*model, angle + h, direction) - uplift_N(*model, angle, direction)) / h;
    EXPECT_NEAR(left, right, 1e-3 * std::abs(left)) << to_string(direction);
  }
}

}  // namespace
}  // namespace pantopt::pantograph
