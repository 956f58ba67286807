// The built-in model against the paper's published numbers, and its calibration.
#include "pantopt/pantograph/calibration.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include "pantopt/core/error.hpp"
#include "pantopt/pantograph/aero_model_file.hpp"
#include "pantopt/pantograph/data_paths.hpp"
#include "support/temp_dir.hpp"

namespace pantopt::pantograph {
namespace {

const std::string kPaper = std::string(PANTOPT_DATA_DIR) + "/paper";
const std::string kCommitted = std::string(PANTOPT_DATA_DIR) + "/models/reduced-350.toml";

TEST(ModelCalibration, CommittedModelMeetsEveryPublishedBound) {
  const std::vector<CalibrationTarget> targets = published_calibration_targets(kPaper);
  const AeroModel model(load_aero_model_parameters(kCommitted));
  const std::vector<CalibrationResidual> residuals = model_residuals(model, targets);
  std::cout << format_residual_table(residuals);
  std::map<std::string, int> count;
  for (const CalibrationResidual& r : residuals) {
    ++count[r.target.quantity];
    const double bound = r.target.quantity == "baffle_lift_N" ? 5.0
                         : r.target.quantity.find("drag") != std::string::npos
                             ? 0.05 * std::abs(r.target.value)
                             : 3.0;
    EXPECT_LE(std::abs(r.residual()), bound)
        << r.target.point.describe() << " " << r.target.quantity;
    EXPECT_TRUE(r.pass());
  }
  EXPECT_EQ(count["uplift_N"], 10);  // Tables 3 and 5
  EXPECT_EQ(count["baffle_lift_N"], 8);
  EXPECT_EQ(count["strip_lift_N"], 1);  // Table 1, finest mesh
  EXPECT_EQ(count["panhead_lift_N"], 1);
  EXPECT_EQ(count["drag_N"], 2);  // Table 2
}

TEST(ModelCalibration, PublishedTargetsAreTheTablesNumbers) {
  const std::vector<CalibrationTarget> targets = published_calibration_targets(kPaper);
  ASSERT_EQ(targets.size(), 24u);
  auto find = [&](const std::string& quantity, Direction direction) {
    for (const CalibrationTarget& t : targets) {
      if (t.quantity == quantity && t.point.direction == direction && !t.point.angle_deg) return t;
    }
    throw Error("no target " + quantity);
  };
  EXPECT_DOUBLE_EQ(find("uplift_N", Direction::downstream).value, -27.10);
  EXPECT_DOUBLE_EQ(find("strip_lift_N", Direction::downstream).value, -17.76);  // mesh 4
  EXPECT_DOUBLE_EQ(find("panhead_lift_N", Direction::downstream).value, -11.02);
  const double q_Pa = 0.5 * 1.225 * std::pow(350.0 / 3.6, 2);
  EXPECT_NEAR(find("drag_N", Direction::downstream).value, 0.387 * q_Pa, 1e-9);
  EXPECT_NEAR(find("drag_N", Direction::upstream).tolerance, 0.05 * 0.372 * q_Pa, 1e-9);
}

TEST(ModelCalibration, RecalibratingReproducesTheCommittedParameters) {
  const AeroModelParameters committed = load_aero_model_parameters(kCommitted);
  const CalibrationResult fit =
      calibrate_aero_model(published_calibration_targets(kPaper), committed);
  std::cout << fit.solver_report << "\n";
  EXPECT_TRUE(fit.converged) << fit.solver_report;
  EXPECT_TRUE(fit.all_pass()) << format_residual_table(fit.residuals);
  EXPECT_TRUE(fit.held.empty());
  const auto expected = committed.pack();
  const auto got = fit.parameters.pack();
  for (int i = 0; i < AeroModelParameters::kCount; ++i) {
    EXPECT_NEAR(got[i], expected[i], 1e-5 * std::max(1e-2, std::abs(expected[i])))
        << AeroModelParameters::packed_name(i);
  }
}

TEST(ModelCalibration, RecoversAModelFromItsOwnEvaluations) {
  // Evaluations of a known parameter set, read back as targets (as from a store), refit.
  AeroModelParameters truth = load_aero_model_parameters(kCommitted);
  truth.panhead[index(Direction::upstream)].lift_area_m2 *= 0.5;
  truth.baffle[index(Direction::downstream)].offset_deg += 1.0;
  const AeroModel model(truth);
  std::vector<Evaluation> evaluations;
  for (Direction d : kDirections) {
    for (std::optional<double> angle :
         {std::optional<double>(), std::optional<double>(-10.0), std::optional<double>(0.0),
          std::optional<double>(6.0), std::optional<double>(15.0)}) {
      const AeroModelOutput out = model.evaluate({angle, d, 350.0});
      Evaluation e;
      e.point = {angle, d, 350.0};
      e.status = EvaluationStatus::ok;
      e.uplift_N = out.uplift_N;
      e.baffle_lift_N = out.baffle_lift_N;
      evaluations.push_back(e);
    }
  }
  const std::vector<CalibrationTarget> targets = calibration_targets_from_evaluations(evaluations);
  EXPECT_EQ(targets.size(), 18u);  // 10 uplifts, 8 baffle lifts
  const CalibrationResult fit =
      calibrate_aero_model(targets, load_aero_model_parameters(kCommitted));
  // No drag or strip targets: those values stay the template's.
  EXPECT_EQ(fit.held.size(), 5u);
  for (const CalibrationResidual& r : fit.residuals) EXPECT_NEAR(r.residual(), 0.0, 0.05);
}

TEST(ModelCalibration, NoTargetsIsAnError) {
  EXPECT_THROW(calibrate_aero_model({}, load_aero_model_parameters(kCommitted)), Error);
}

TEST(ModelCalibration, ResidualTableSaysPassOrFail) {
  const AeroModel model(load_aero_model_parameters(kCommitted));
  CalibrationTarget off = published_calibration_targets(kPaper).front();
  off.value += 10.0;
  const std::string table = format_residual_table(model_residuals(model, {off}));
  EXPECT_NE(table.find("FAIL"), std::string::npos) << table;
  EXPECT_NE(table.find("0 of 1 within"), std::string::npos) << table;
}

TEST(CalibrationTargets, UnknownQuantityListsTheKnownOnes) {
  try {
    calibration_tolerance("lift", 1.0);
    FAIL() << "expected pantopt::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("baffle_lift_N"), std::string::npos) << e.what();
  }
}

TEST(CalibrationTargets, NamesTheLineOfABadNumber) {
  const std::string dir = test_support::process_temp_dir().file("pantopt-model-paper");
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/uplift_350kmh.csv")
      << "# comment\ndirection,angle_deg,speed_kmh,uplift_N,baffle_lift_N\n"
         "downstream,4.75,350,48.89,76.35\nupstream,4.75,fast,49.15,1.89\n";
  try {
    published_calibration_targets(dir);
    FAIL() << "expected pantopt::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("uplift_350kmh.csv:4"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("fast"), std::string::npos) << e.what();
  }
}

TEST(CalibrationTargets, MissingTableIsAnErrorNamingIt) {
  try {
    published_calibration_targets(test_support::process_temp_dir().file("pantopt-model-nowhere"));
    FAIL() << "expected pantopt::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("uplift_350kmh.csv"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pantopt::pantograph
